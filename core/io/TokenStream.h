// Reading SIMM files token by token, with every error pointing at a token.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "reconsim/io/ParseError.h"
#include "reconsim/io/Preprocessor.h"

namespace reconsim {

class TokenStream {
 public:
  TokenStream(std::vector<Token> tokens, std::string file_name);

  bool at_end() const { return position_ >= tokens_.size(); }
  // How many tokens are `text`: lets readers reserve room for what a file defines.
  std::size_t count(const char* text) const;
  // The next token; at the end of the input an error saying what was expected.
  const Token& peek(const char* expected) const;
  bool next_is(const char* text) const { return !at_end() && tokens_[position_].text == text; }
  // The returned reference stays valid for the stream's lifetime.
  const Token& next(const char* expected);
  // Consumes the next token if it is `text`.
  bool accept(const char* text);
  void expect(const char* text);

  // A finite number ("-0.0707", ".5", "1e-3"); NaN, infinity and junk are errors.
  double next_number(const char* expected);
  int next_count(const char* expected, int max_value);
  // "( x , y )": a function point or a range.
  std::pair<double, double> next_pair(const char* expected);
  // The tokens left on the line of `first` (same file and line), joined by spaces.
  std::string rest_of_line(const Token& first);
  bool same_line(const Token& a) const;  // whether the next token is on a's line

  SourceLocation where() const;  // of the next token, or the end of the input
  [[noreturn]] void fail(const SourceLocation& where, const std::string& message) const;
  [[noreturn]] void fail_at_next(const std::string& message) const { fail(where(), message); }

  static bool parse_number(const std::string& text, double& value);

 private:
  std::vector<Token> tokens_;
  std::string file_name_;
  std::size_t position_ = 0;
};

}  // namespace reconsim
