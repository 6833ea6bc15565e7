// The preprocessor and tokenizer of SIMM joint (.jnt) and muscle (.msl) files.
//
// SIMM passed its files through a modified GNU cpp and split the output on white
// space. This does the same in one pass, keeping every token's file, line and column:
//   1. physical lines are read (LF or CRLF); binary bytes and over-long lines are errors;
//   2. a backslash at the end of a line joins the next one (before comments, as in C);
//   3. comments (/* */ and //) become one space; outside double-quoted strings;
//   4. directives: #define (object-like), #undef, #ifdef, #ifndef, #if, #elif, #else,
//      #endif, #include "f" / <f>, #error, #pragma (ignored);
//   5. on other lines, macros are expanded (not inside numbers such as 1e5 or strings),
//      then every `{ expr }` is replaced by its value (see io/Expression.h);
//   6. the line is split on white space, and `(`, `)`, `,` are tokens of their own.
// A token produced by a macro is located at the macro's name on the source line.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "reconsim/io/ParseError.h"

namespace reconsim {

struct Token {
  std::string text;
  SourceLocation where;
};

struct PreprocessorOptions {
  // Searched, in order, after the including file's folder.
  std::vector<std::string> include_paths;
  // Object-like macros defined before each file (name, replacement).
  std::vector<std::pair<std::string, std::string>> predefined;
  // A longer physical line is an error at that line; so is a longer line after joining
  // continued lines or expanding macros (which bounds the cost of exponential macros).
  std::size_t max_line_length = 1 << 20;
  // How many #include levels may nest below the file being tokenized.
  int max_include_depth = 32;
};

class Preprocessor {
 public:
  explicit Preprocessor(PreprocessorOptions options = {});

  // Both throw ParseError on any problem; nothing else is thrown except std::bad_alloc.
  // Each call starts from the predefined macros alone.
  std::vector<Token> tokenize_file(const std::string& path);
  // `file_name` names the text's location in tokens and errors; its folder is where
  // the text's #include "..." are looked for first.
  std::vector<Token> tokenize_string(const std::string& text, const std::string& file_name);

  // The macros defined after processing (name -> replacement text).
  const std::map<std::string, std::string, std::less<>>& macros() const { return macros_; }

 private:
  PreprocessorOptions options_;
  std::map<std::string, std::string, std::less<>> macros_;
};

}  // namespace reconsim
