#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "reconsim/io/Preprocessor.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> texts(const std::vector<Token>& tokens) {
  std::vector<std::string> result;
  for (const Token& token : tokens) result.push_back(token.text);
  return result;
}

std::vector<std::string> tokenize(const std::string& text, PreprocessorOptions options = {}) {
  return texts(Preprocessor(std::move(options)).tokenize_string(text, "test.jnt"));
}

// The ParseError `action` raises (failing the test when it raises none).
ParseError error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const ParseError& error) {
    return error;
  }
  ADD_FAILURE() << "no ParseError";
  return ParseError({}, "none");
}

ParseError error_of(const std::string& text, PreprocessorOptions options = {}) {
  return error_of([&] { Preprocessor(options).tokenize_string(text, "test.jnt"); });
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

void expect_at(const Token& token, const std::string& text, int line, int column,
               const std::string& file = "test.jnt") {
  EXPECT_EQ(token.text, text);
  EXPECT_EQ(token.where.file, file) << token.text;
  EXPECT_EQ(token.where.line, line) << token.text;
  EXPECT_EQ(token.where.column, column) << token.text;
}

// A fresh folder under the system's temporary directory, removed afterwards.
class TempDir {
 public:
  TempDir() {
    std::random_device random;
    path_ = fs::temp_directory_path() /
            ("reconsim_pre_" + std::to_string(random()) + "_" + std::to_string(random()));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // Writes `text` to `name` (folders created) and returns the file's path.
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path file = path_ / name;
    fs::create_directories(file.parent_path());
    std::ofstream out(file, std::ios::binary);
    out << text;
    return file.string();
  }
  std::string path(const std::string& name) const { return (path_ / name).string(); }
  const fs::path& root() const { return path_; }

 private:
  fs::path path_;
};

using Strings = std::vector<std::string>;

// ---------------------------------------------------------------------------------------
// Tokenizing

TEST(Preprocessor, SplitsOnWhiteSpaceAndParenthesesAndCommas) {
  EXPECT_EQ(tokenize("tx 1 constant 0.0\n"), (Strings{"tx", "1", "constant", "0.0"}));
  EXPECT_EQ(tokenize("(-2.09,-0.0032)"), (Strings{"(", "-2.09", ",", "-0.0032", ")"}));
  EXPECT_EQ(tokenize("r1 f5(q4)"), (Strings{"r1", "f5", "(", "q4", ")"}));
  EXPECT_EQ(tokenize("filenames: a.asc tendon_stress@max_force"),
            (Strings{"filenames:", "a.asc", "tendon_stress@max_force"}));
  EXPECT_EQ(tokenize("\ta\f\vb\r c  "), (Strings{"a", "b", "c"}));
  EXPECT_TRUE(tokenize("").empty());
  EXPECT_TRUE(tokenize("\n\n   \n").empty());
}

TEST(Preprocessor, TokensCarryFileLineAndColumn) {
  const auto tokens =
      Preprocessor().tokenize_string("beginjoint (a,b)\n\n  name\tknee\nlast", "test.jnt");
  ASSERT_EQ(tokens.size(), 9u);
  expect_at(tokens[0], "beginjoint", 1, 1);
  expect_at(tokens[1], "(", 1, 12);
  expect_at(tokens[2], "a", 1, 13);
  expect_at(tokens[3], ",", 1, 14);
  expect_at(tokens[4], "b", 1, 15);
  expect_at(tokens[5], ")", 1, 16);
  expect_at(tokens[6], "name", 3, 3);
  expect_at(tokens[7], "knee", 3, 8);
  expect_at(tokens[8], "last", 4, 1);  // no newline at the end of the text
}

TEST(Preprocessor, CrlfLineEndings) {
  const auto tokens =
      Preprocessor().tokenize_string("#define KNEE q4\r\nranges 1 KNEE\r\n\r\nend\r\n", "test.jnt");
  ASSERT_EQ(tokens.size(), 4u);
  expect_at(tokens[2], "q4", 2, 10);
  expect_at(tokens[3], "end", 4, 1);
  EXPECT_EQ(Preprocessor().tokenize_string("#define X 1\r\n", "t").size(), 0u);
  Preprocessor pre;
  pre.tokenize_string("#define X 1 \\\r\n + 2\r\n", "t");
  EXPECT_EQ(pre.macros().at("X"), "1  + 2");  // no '\r' left in the body
}

TEST(Preprocessor, Utf8ByteOrderMarkIsSkipped) {
  const auto tokens = Preprocessor().tokenize_string("\xEF\xBB\xBFname x", "test.jnt");
  ASSERT_EQ(tokens.size(), 2u);
  expect_at(tokens[0], "name", 1, 1);
}

// ---------------------------------------------------------------------------------------
// Comments

TEST(Preprocessor, LineComments) {
  EXPECT_EQ(tokenize("a // b c\nd"), (Strings{"a", "d"}));
  EXPECT_EQ(tokenize("a//b"), (Strings{"a"}));
  // A "/*" inside a // comment starts nothing, so "e" is read.
  EXPECT_EQ(tokenize("a // b /* c\ne */"), (Strings{"a", "e", "*/"}));
}

TEST(Preprocessor, BlockComments) {
  EXPECT_EQ(tokenize("a /* b */ c"), (Strings{"a", "c"}));
  EXPECT_EQ(tokenize("a/**/b"), (Strings{"a", "b"}));        // a comment separates like a space
  EXPECT_EQ(tokenize("a /*/ b */ c"), (Strings{"a", "c"}));  // "/*/" does not close itself
  EXPECT_EQ(tokenize("a /* // */ b"), (Strings{"a", "b"}));
  EXPECT_EQ(tokenize("a /* b ** / */ c"), (Strings{"a", "c"}));
}

TEST(Preprocessor, LinesStayRightAfterAMultiLineComment) {
  const auto tokens = Preprocessor().tokenize_string(
      "one /* starts here\n   still a comment\n ends */ two\nthree\n/*\n\n*/\n  four", "test.jnt");
  ASSERT_EQ(tokens.size(), 4u);
  expect_at(tokens[0], "one", 1, 1);
  expect_at(tokens[1], "two", 3, 10);
  expect_at(tokens[2], "three", 4, 1);
  expect_at(tokens[3], "four", 8, 3);
}

TEST(Preprocessor, CommentsInsideStringsAreText) {
  EXPECT_EQ(tokenize("name \"a//b\" c"), (Strings{"name", "\"a//b\"", "c"}));
  EXPECT_EQ(tokenize("name \"/*\" c */"), (Strings{"name", "\"/*\"", "c", "*/"}));
}

TEST(Preprocessor, UnterminatedBlockCommentIsAnErrorAtItsStart) {
  const ParseError error = error_of("a\n  b /* never\nclosed\n\n");
  EXPECT_EQ(error.where().file, "test.jnt");
  EXPECT_EQ(error.where().line, 2);
  EXPECT_EQ(error.where().column, 5);
  EXPECT_TRUE(contains(error.message(), "unterminated /* comment"));
  EXPECT_STREQ(error.what(), "test.jnt:2:5: error: unterminated /* comment");
}

// ---------------------------------------------------------------------------------------
// Line continuation

TEST(Preprocessor, BackslashContinuesALine) {
  Preprocessor pre;
  const auto tokens = pre.tokenize_string(
      "#define SUM 1 + \\\n  2\nvalue {SUM}\n#define \\\n  WORD w\nWORD\nlast", "test.jnt");
  EXPECT_EQ(pre.macros().at("SUM"), "1 +   2");
  EXPECT_EQ(pre.macros().at("WORD"), "w");
  ASSERT_EQ(tokens.size(), 4u);
  expect_at(tokens[0], "value", 3, 1);
  expect_at(tokens[1], "3", 3, 7);
  expect_at(tokens[2], "w", 6, 1);
  expect_at(tokens[3], "last", 7, 1);
}

TEST(Preprocessor, ContinuedOrdinaryLineKeepsPhysicalPositions) {
  const auto tokens = Preprocessor().tokenize_string("a \\\n  b\nc", "test.jnt");
  ASSERT_EQ(tokens.size(), 3u);
  expect_at(tokens[0], "a", 1, 1);
  expect_at(tokens[1], "b", 2, 3);
  expect_at(tokens[2], "c", 3, 1);
}

TEST(Preprocessor, BackslashEndingALineCommentSwallowsTheNextLineAsInC) {
  // Lines are joined before comments are removed (C translation phases 2 and 3).
  EXPECT_EQ(tokenize("a // comment \\\nb\nc"), (Strings{"a", "c"}));
}

// ---------------------------------------------------------------------------------------
// Macros

TEST(Preprocessor, AppendixADefineOfACoordinateName) {
  Preprocessor pre;
  const auto tokens =
      pre.tokenize_string("#define KNEEang q4\nranges 1 KNEEang (-3.0, -1.46)\n", "test.jnt");
  EXPECT_EQ(texts(tokens), (Strings{"ranges", "1", "q4", "(", "-3.0", ",", "-1.46", ")"}));
  expect_at(tokens[2], "q4", 2, 10);  // located at the macro's name
  expect_at(tokens[3], "(", 2, 18);   // the source after it keeps its exact column
  EXPECT_EQ(pre.macros().at("KNEEang"), "q4");
}

TEST(Preprocessor, BraceArithmeticOfAMacroBody) {
  Preprocessor pre;
  const auto tokens = pre.tokenize_string(
      "#define BODY_MASS 70.0\n"
      "#define PELVIS_MASS {0.1117 * BODY_MASS}\n"
      "mass PELVIS_MASS\n",
      "test.jnt");
  ASSERT_EQ(tokens.size(), 2u);
  EXPECT_EQ(std::stod(tokens[1].text), 0.1117 * 70.0);  // shortest round-trip form
  expect_at(tokens[1], tokens[1].text, 3, 6);
  EXPECT_EQ(pre.macros().at("PELVIS_MASS"), "{0.1117 * BODY_MASS}");
}

TEST(Preprocessor, ExpansionInsideParentheses) {
  const auto tokens =
      Preprocessor().tokenize_string("#define PELVIS 1\nbeginjoint (PELVIS,FEMUR)", "test.jnt");
  EXPECT_EQ(texts(tokens), (Strings{"beginjoint", "(", "1", ",", "FEMUR", ")"}));
  expect_at(tokens[2], "1", 2, 13);
  expect_at(tokens[3], ",", 2, 19);
}

TEST(Preprocessor, NumbersAreNeverExpanded) {
  const std::string defines = "#define e 7\n#define E 7\n#define x 7\n#define F 7\n#define e5 7\n";
  EXPECT_EQ(tokenize(defines + "1e5 2e-3 0x1F 1.5E+2 .5e5 3e5x"),
            (Strings{"1e5", "2e-3", "0x1F", "1.5E+2", ".5e5", "3e5x"}));
  // Identifiers around them still are.
  EXPECT_EQ(tokenize(defines + "e x(1e5,E) -e"),
            (Strings{"7", "7", "(", "1e5", ",", "7", ")", "-7"}));
}

TEST(Preprocessor, IdentifiersAreWholeWords) {
  EXPECT_EQ(tokenize("#define q 4\nq q4 aq q_ q"), (Strings{"4", "q4", "aq", "q_", "4"}));
}

TEST(Preprocessor, StringsAreNotExpanded) {
  EXPECT_EQ(tokenize("#define A 1\n\"A\" A"), (Strings{"\"A\"", "1"}));
}

TEST(Preprocessor, ExpansionIsRescannedAtUse) {
  // B is defined after A, as cpp allows: bodies are expanded when used.
  EXPECT_EQ(tokenize("#define A B + B\n#define B C\n#define C 5\nA"), (Strings{"5", "+", "5"}));
}

TEST(Preprocessor, RedefinitionLastWinsAndUndef) {
  Preprocessor pre;
  EXPECT_EQ(texts(pre.tokenize_string("#define A 1\nA\n#define A 2\nA\n#undef A\nA\n#undef NONE",
                                      "test.jnt")),
            (Strings{"1", "2", "A"}));
  EXPECT_EQ(pre.macros().count("A"), 0u);
}

TEST(Preprocessor, EmptyMacroBody) {
  Preprocessor pre;
  EXPECT_EQ(texts(pre.tokenize_string("#define NOTHING\na NOTHING b", "test.jnt")),
            (Strings{"a", "b"}));
  EXPECT_EQ(pre.macros().at("NOTHING"), "");
}

TEST(Preprocessor, DefineCommentIsNotPartOfTheBody) {
  Preprocessor pre;
  pre.tokenize_string("#define A 1 // one\n#define B 2 /* two\n three */ 3\n", "test.jnt");
  EXPECT_EQ(pre.macros().at("A"), "1");
  EXPECT_EQ(pre.macros().at("B"), "2   3");  // the comment became a space
}

TEST(Preprocessor, RecursiveMacroIsAnError) {
  const ParseError error = error_of("#define A B\n#define B A\nx\n  y A\n");
  EXPECT_EQ(error.where().file, "test.jnt");
  EXPECT_EQ(error.where().line, 4);
  EXPECT_EQ(error.where().column, 5);
  EXPECT_EQ(error.message(), "recursive macro definition of A");

  EXPECT_EQ(error_of("#define SELF 1 + SELF\nSELF").message(),
            "recursive macro definition of SELF");
  // Defining one is fine; only using it fails.
  EXPECT_NO_THROW(Preprocessor().tokenize_string("#define A A\n", "test.jnt"));
}

TEST(Preprocessor, DeepMacroChainIsAnErrorNotAStackOverflow) {
  std::string text;
  for (int i = 0; i < 1000; ++i) {
    text += "#define M" + std::to_string(i) + " M" + std::to_string(i + 1) + "\n";
  }
  text += "M0\n";
  const ParseError error = error_of(text);
  EXPECT_TRUE(contains(error.message(), "nested too deeply")) << error.message();
  EXPECT_EQ(error.where().line, 1001);

  std::string chain;
  for (int i = 0; i < 100; ++i) {
    chain += "#define M" + std::to_string(i) + " M" + std::to_string(i + 1) + "\n";
  }
  EXPECT_EQ(tokenize(chain + "#define M100 end\nM0"), (Strings{"end"}));
}

TEST(Preprocessor, ExponentialMacroIsBoundedByTheLineLimit) {
  std::string text;
  for (int i = 0; i < 64; ++i) {
    text += "#define M" + std::to_string(i) + " M" + std::to_string(i + 1) + " M" +
            std::to_string(i + 1) + "\n";
  }
  text += "M0\n";
  PreprocessorOptions options;
  options.max_line_length = 1 << 14;  // the default limit works the same, only slower
  const ParseError error = error_of(text, options);
  EXPECT_TRUE(contains(error.message(), "line too long after macro expansion")) << error.message();
  EXPECT_EQ(error.where().line, 65);
}

TEST(Preprocessor, FunctionLikeMacroIsAnError) {
  const ParseError error = error_of("\n#define F(x) x\n");
  EXPECT_EQ(error.where().line, 2);
  EXPECT_EQ(error.where().column, 9);
  EXPECT_TRUE(contains(error.message(), "function-like macros are not supported"));
  // With a space it is an object-like macro whose body starts with '('.
  Preprocessor pre;
  pre.tokenize_string("#define G (x)\n", "test.jnt");
  EXPECT_EQ(pre.macros().at("G"), "(x)");
}

TEST(Preprocessor, MalformedDefines) {
  EXPECT_TRUE(contains(error_of("#define\n").message(), "#define needs a macro name"));
  EXPECT_TRUE(contains(error_of("#define 1A x\n").message(), "macro names must be identifiers"));
  EXPECT_TRUE(contains(error_of("#define defined 1\n").message(), "'defined' cannot be"));
  EXPECT_TRUE(contains(error_of("#undef\n").message(), "#undef needs a macro name"));
}

TEST(Preprocessor, PredefinedMacrosAndMacrosAfterProcessing) {
  PreprocessorOptions options;
  options.predefined = {{"SIDE", "r"}, {"MASS", "75"}};
  Preprocessor pre(options);
  EXPECT_EQ(texts(pre.tokenize_string("SIDE {MASS * 2}\n#define EXTRA 1\n", "test.jnt")),
            (Strings{"r", "150"}));
  EXPECT_EQ(pre.macros().size(), 3u);
  EXPECT_EQ(pre.macros().at("EXTRA"), "1");
  // Each call starts again from the predefined macros alone.
  EXPECT_EQ(texts(pre.tokenize_string("EXTRA SIDE", "other.jnt")), (Strings{"EXTRA", "r"}));
  EXPECT_EQ(pre.macros().size(), 2u);

  options.predefined = {{"1bad", "x"}};
  EXPECT_TRUE(contains(error_of("a", options).message(), "predefined macro name '1bad'"));
}

// ---------------------------------------------------------------------------------------
// {} arithmetic

TEST(Preprocessor, BraceArithmetic) {
  EXPECT_EQ(tokenize("{1 + 2} {10/4} {-0.5*2} {2*(3+4)} {1e-3*2} {0*-1}"),
            (Strings{"3", "2.5", "-1", "14", "0.002", "0"}));
  EXPECT_EQ(tokenize("{ {1+2} * 2 }"), (Strings{"6"}));
  EXPECT_EQ(tokenize("#define N 3\n({N},{N*N})"), (Strings{"(", "3", ",", "9", ")"}));
  EXPECT_EQ(tokenize("{0.1 + 0.2}"), (Strings{"0.30000000000000004"}));  // round trip
  const auto tokens = Preprocessor().tokenize_string("x  {1+1} y", "test.jnt");
  expect_at(tokens[1], "2", 1, 4);
  expect_at(tokens[2], "y", 1, 10);
}

TEST(Preprocessor, BraceErrors) {
  ParseError error = error_of("a\nb {1 + 2\n");
  EXPECT_EQ(error.message(), "unmatched '{'");
  EXPECT_EQ(error.where().line, 2);
  EXPECT_EQ(error.where().column, 3);

  error = error_of("a\n  1 + 2}\n");
  EXPECT_EQ(error.message(), "unmatched '}'");
  EXPECT_EQ(error.where().line, 2);
  EXPECT_EQ(error.where().column, 8);

  error = error_of("\nmass {0.1117 * BODY_MASS}\n");
  EXPECT_EQ(error.message(), "unknown identifier 'BODY_MASS'");
  EXPECT_EQ(error.where().line, 2);
  EXPECT_EQ(error.where().column, 16);

  error = error_of("#define ZERO 0\nv {1 / ZERO}");
  EXPECT_EQ(error.message(), "division by zero");
  EXPECT_EQ(error.where().line, 2);
  EXPECT_EQ(error.where().column, 6);

  EXPECT_EQ(error_of("{}").message(), "empty expression");
  EXPECT_TRUE(contains(error_of("{1e308 * 1e308}").message(), "non-finite"));
  EXPECT_TRUE(contains(error_of("{1 2}").message(), "after expression"));
}

// ---------------------------------------------------------------------------------------
// Conditionals

TEST(Preprocessor, IfdefIfndefElseEndif) {
  EXPECT_EQ(tokenize("#define RIGHT\n#ifdef RIGHT\nr\n#else\nl\n#endif\nend"),
            (Strings{"r", "end"}));
  EXPECT_EQ(tokenize("#ifdef RIGHT\nr\n#else\nl\n#endif"), (Strings{"l"}));
  EXPECT_EQ(tokenize("#ifndef RIGHT\nnot\n#endif"), (Strings{"not"}));
  EXPECT_EQ(tokenize("#define RIGHT\n#ifndef RIGHT\nnot\n#endif"), Strings{});
}

TEST(Preprocessor, IfElifElse) {
  const std::string text =
      "#if MODE == 1\none\n#elif MODE == 2\ntwo\n#elif defined(MODE)\nother\n#else\nnone\n#endif";
  EXPECT_EQ(tokenize("#define MODE 1\n" + text), (Strings{"one"}));
  EXPECT_EQ(tokenize("#define MODE 2\n" + text), (Strings{"two"}));
  EXPECT_EQ(tokenize("#define MODE 3\n" + text), (Strings{"other"}));
  EXPECT_EQ(tokenize(text), (Strings{"none"}));
  EXPECT_EQ(tokenize("#if 0.5\nhalf\n#endif\n#if UNDEFINED_NAME\nno\n#endif"), (Strings{"half"}));
  EXPECT_EQ(tokenize("#define A\n#if defined A && !defined(B)\nyes\n#endif"), (Strings{"yes"}));
}

TEST(Preprocessor, DefinedOperandIsNotExpanded) {
  EXPECT_EQ(tokenize("#define A B\n#if defined(A) && defined A\nyes\n#endif"), (Strings{"yes"}));
}

TEST(Preprocessor, NestedConditionals) {
  const std::string text =
      "#ifdef OUTER\n"
      "  #ifdef INNER\n both\n  #else\n outer\n  #endif\n"
      "#else\n"
      "  #ifdef INNER\n inner\n  #else\n neither\n  #endif\n"
      "#endif\n";
  EXPECT_EQ(tokenize("#define OUTER\n#define INNER\n" + text), (Strings{"both"}));
  EXPECT_EQ(tokenize("#define OUTER\n" + text), (Strings{"outer"}));
  EXPECT_EQ(tokenize("#define INNER\n" + text), (Strings{"inner"}));
  EXPECT_EQ(tokenize(text), (Strings{"neither"}));
}

TEST(Preprocessor, SkippedBranchesAreNotInterpreted) {
  // Unknown directives, #error, bad expressions and bad braces in skipped lines do nothing.
  EXPECT_EQ(tokenize("#if 0\n#foo\n#error no\n{ 1 +\n#include \"missing.jnt\"\n"
                     "#define X(y) y\n#if 1/0\n#endif\n#endif\nok"),
            (Strings{"ok"}));
  // A later #elif is not evaluated once a branch was taken.
  EXPECT_EQ(tokenize("#if 1\nyes\n#elif 1/0\nno\n#else\nno\n#endif"), (Strings{"yes"}));
  // Defines in a skipped branch do not happen.
  Preprocessor pre;
  pre.tokenize_string("#ifdef NO\n#define A 1\n#endif\n", "test.jnt");
  EXPECT_EQ(pre.macros().count("A"), 0u);
}

TEST(Preprocessor, ExtraTextAfterConditionalDirectivesIsIgnoredAsByCpp) {
  EXPECT_EQ(tokenize("#define A\n#ifdef A junk\na\n#else junk\nb\n#endif A\n"), (Strings{"a"}));
}

TEST(Preprocessor, ConditionalStructureErrors) {
  struct Case {
    const char* text;
    int line;
    const char* message;
  };
  const Case cases[] = {
      {"a\n#else\n", 2, "#else without #if"},
      {"a\n\n#elif 1\n", 3, "#elif without #if"},
      {"#endif\n", 1, "#endif without #if"},
      {"#if 1\n#else\n#else\n#endif\n", 3, "#else after #else"},
      {"#if 0\n#else\n#elif 1\n#endif\n", 3, "#elif after #else"},
      {"#if 0\n#if 1\n#else\n#else\n#endif\n#endif\n", 4, "#else after #else"},
  };
  for (const Case& c : cases) {
    const ParseError error = error_of(c.text);
    EXPECT_EQ(error.where().file, "test.jnt") << c.text;
    EXPECT_EQ(error.where().line, c.line) << c.text;
    EXPECT_TRUE(contains(error.message(), c.message)) << c.text << " -> " << error.message();
  }
}

TEST(Preprocessor, UnterminatedIfIsAnErrorAtTheIfLine) {
  ParseError error = error_of("a\n  #if 1\nb\n#ifdef X\n#endif\nc\n\n");
  EXPECT_EQ(error.where().line, 2);
  EXPECT_EQ(error.where().column, 3);
  EXPECT_TRUE(contains(error.message(), "unterminated #if")) << error.message();

  error = error_of("#ifndef A\n#ifdef B\n#endif\n#ifdef C\n");
  EXPECT_EQ(error.where().line, 4);  // the innermost one left open
  EXPECT_TRUE(contains(error.message(), "unterminated #ifdef")) << error.message();
}

TEST(Preprocessor, ConditionExpressionErrors) {
  ParseError error = error_of("\n#if 1 / 0\n#endif\n");
  EXPECT_EQ(error.message(), "#if: division by zero");
  EXPECT_EQ(error.where().line, 2);
  EXPECT_EQ(error.where().column, 7);

  error = error_of("#if\n#endif\n");
  EXPECT_EQ(error.message(), "#if: empty expression");
  EXPECT_EQ(error.where().line, 1);

  error = error_of("#if 0\n#elif 1 +\n#endif\n");
  EXPECT_TRUE(contains(error.message(), "#elif: expected a number")) << error.message();
  EXPECT_EQ(error.where().line, 2);

  EXPECT_TRUE(contains(error_of("#if 1 2\n#endif").message(), "after expression"));
  EXPECT_TRUE(contains(error_of("#ifdef\n#endif").message(), "#ifdef needs a macro name"));
  EXPECT_TRUE(contains(error_of("#ifndef 3\n#endif").message(), "must be identifiers"));
}

// ---------------------------------------------------------------------------------------
// Other directives

TEST(Preprocessor, ErrorDirective) {
  const ParseError error = error_of("a\n#error model needs SIDE defined  \n");
  EXPECT_EQ(error.where().line, 2);
  EXPECT_EQ(error.message(), "#error model needs SIDE defined");
  EXPECT_EQ(error_of("#error").message(), "#error");
}

TEST(Preprocessor, PragmaAndNullDirectiveAreIgnored) {
  EXPECT_EQ(tokenize("#pragma once\n#\n  #  \na"), (Strings{"a"}));
}

TEST(Preprocessor, UnknownDirectiveIsAnError) {
  ParseError error = error_of("a\n #foo bar\n");
  EXPECT_EQ(error.message(), "unknown directive #foo");
  EXPECT_EQ(error.where().line, 2);
  EXPECT_EQ(error.where().column, 2);
  EXPECT_EQ(error_of("#line 5\n").message(), "unknown directive #line");
  EXPECT_EQ(error_of("#123\n").message(), "unknown directive #123");
}

TEST(Preprocessor, SpacesAfterTheHashAndCommentsBeforeIt) {
  EXPECT_EQ(tokenize("#  define A 1\n/* c */ # define B 2\nA B"), (Strings{"1", "2"}));
}

// ---------------------------------------------------------------------------------------
// #include

TEST(Preprocessor, IncludeRelativeToTheIncludingFile) {
  TempDir dir;
  const std::string sub = dir.write("models/parts/sub.jnt", "#define SUB_MASS 2\nsub\n  part\n");
  const std::string main =
      dir.write("models/main.jnt", "first\n#include \"parts/sub.jnt\"\nSUB_MASS\n");
  Preprocessor pre;
  const auto tokens = pre.tokenize_file(main);
  ASSERT_EQ(tokens.size(), 4u);
  expect_at(tokens[0], "first", 1, 1, main);
  expect_at(tokens[1], "sub", 2, 1, sub);
  expect_at(tokens[2], "part", 3, 3, sub);
  expect_at(tokens[3], "2", 3, 1, main);
  EXPECT_EQ(pre.macros().at("SUB_MASS"), "2");
}

TEST(Preprocessor, AngleIncludeSearchesIncludePathsAfterTheFolder) {
  TempDir dir;
  dir.write("lib/common.jnt", "from_lib\n");
  dir.write("lib2/common.jnt", "from_lib2\n");
  dir.write("lib2/only2.jnt", "only2\n");
  const std::string main = dir.write(
      "m/main.jnt", "#include <common.jnt>\n#include \"only2.jnt\"\n#include <near.jnt>\n");
  dir.write("m/near.jnt", "near\n");
  PreprocessorOptions options;
  options.include_paths = {dir.path("lib"), dir.path("lib2")};
  EXPECT_EQ(texts(Preprocessor(options).tokenize_file(main)),
            (Strings{"from_lib", "only2", "near"}));
}

TEST(Preprocessor, IncludeFromAStringResolvesAgainstItsFileName) {
  TempDir dir;
  const std::string sub = dir.write("sub.msl", "beginmuscle x\n");
  const auto tokens =
      Preprocessor().tokenize_string("\n#include \"sub.msl\"\n", dir.path("virtual.msl"));
  ASSERT_EQ(tokens.size(), 2u);
  expect_at(tokens[1], "x", 1, 13, sub);
}

TEST(Preprocessor, IncludeNotFoundNamesTheFile) {
  TempDir dir;
  const std::string main = dir.write("main.jnt", "a\n#include \"nowhere.jnt\"\n");
  const ParseError error = error_of([&] { Preprocessor().tokenize_file(main); });
  EXPECT_EQ(error.where().file, main);
  EXPECT_EQ(error.where().line, 2);
  EXPECT_TRUE(contains(error.message(), "cannot find include file \"nowhere.jnt\""))
      << error.message();
}

TEST(Preprocessor, MalformedInclude) {
  EXPECT_TRUE(contains(error_of("#include nothing\n").message(), "#include expects"));
  EXPECT_TRUE(contains(error_of("#include \"open\n").message(), "#include expects"));
  EXPECT_TRUE(contains(error_of("#include <>\n").message(), "#include expects"));
}

TEST(Preprocessor, IncludeCycleIsAnError) {
  TempDir dir;
  const std::string self = dir.write("self.jnt", "#include \"self.jnt\"\n");
  ParseError error = error_of([&] { Preprocessor().tokenize_file(self); });
  EXPECT_EQ(error.where().file, self);
  EXPECT_EQ(error.where().line, 1);
  EXPECT_TRUE(contains(error.message(), "recursive #include of")) << error.message();
  EXPECT_TRUE(contains(error.message(), "self.jnt"));

  const std::string a = dir.write("a.jnt", "a\n#include \"b.jnt\"\n");
  const std::string b = dir.write("b.jnt", "b\n\n#include \"./a.jnt\"\n");
  error = error_of([&] { Preprocessor().tokenize_file(a); });
  EXPECT_EQ(error.where().file, b);
  EXPECT_EQ(error.where().line, 3);
  EXPECT_TRUE(contains(error.message(), "recursive #include of")) << error.message();
  EXPECT_TRUE(contains(error.message(), "a.jnt"));
}

TEST(Preprocessor, IncludingTheSameFileTwiceIsNotACycle) {
  TempDir dir;
  dir.write("part.jnt", "p\n");
  const std::string main = dir.write("main.jnt", "#include \"part.jnt\"\n#include \"part.jnt\"\n");
  EXPECT_EQ(texts(Preprocessor().tokenize_file(main)), (Strings{"p", "p"}));
}

TEST(Preprocessor, IncludeDepthLimit) {
  TempDir dir;
  for (int i = 0; i < 5; ++i) {
    dir.write("f" + std::to_string(i) + ".jnt",
              "#include \"f" + std::to_string(i + 1) + ".jnt\"\nf" + std::to_string(i) + "\n");
  }
  dir.write("f5.jnt", "f5\n");
  PreprocessorOptions options;
  options.max_include_depth = 5;
  EXPECT_EQ(Preprocessor(options).tokenize_file(dir.path("f0.jnt")).size(), 6u);
  options.max_include_depth = 4;
  const ParseError error =
      error_of([&] { Preprocessor(options).tokenize_file(dir.path("f0.jnt")); });
  EXPECT_EQ(error.where().file, dir.path("f4.jnt"));
  EXPECT_TRUE(contains(error.message(), "#include nested too deeply (limit 4)")) << error.message();
}

TEST(Preprocessor, ErrorsInsideAnIncludedFileNameThatFile) {
  TempDir dir;
  const std::string sub = dir.write("sub.jnt", "ok\n#ifdef X\n");
  const std::string main = dir.write("main.jnt", "#include \"sub.jnt\"\n#endif\n");
  // Conditionals do not span files: sub's #ifdef is unterminated at its own end.
  const ParseError error = error_of([&] { Preprocessor().tokenize_file(main); });
  EXPECT_EQ(error.where().file, sub);
  EXPECT_EQ(error.where().line, 2);
  EXPECT_TRUE(contains(error.message(), "unterminated #ifdef"));
}

// ---------------------------------------------------------------------------------------
// Robustness

TEST(Preprocessor, FileThatCannotBeOpened) {
  TempDir dir;
  const std::string missing = dir.path("missing.jnt");
  ParseError error = error_of([&] { Preprocessor().tokenize_file(missing); });
  EXPECT_EQ(error.where().file, missing);
  EXPECT_EQ(error.where().line, 0);
  EXPECT_EQ(error.message(), "cannot open: No such file or directory");

  error = error_of([&] { Preprocessor().tokenize_file(dir.root().string()); });
  EXPECT_EQ(error.message(), "cannot open: Is a directory");
}

TEST(Preprocessor, BinaryDataIsAnError) {
  ParseError error = error_of(std::string("a\nb\nc d\0e\n", 10));
  EXPECT_EQ(error.message(), "binary data in a text file");
  EXPECT_EQ(error.where().file, "test.jnt");
  EXPECT_EQ(error.where().line, 3);
  EXPECT_EQ(error.where().column, 4);
  EXPECT_EQ(error_of("x\x7F").message(), "binary data in a text file");
  EXPECT_EQ(error_of("\x01\x02").where().line, 1);
  // Binary bytes count even in comments and skipped branches.
  EXPECT_EQ(error_of("/* \x1B */").message(), "binary data in a text file");
  EXPECT_EQ(error_of("#if 0\n\x05\n#endif").where().line, 2);
  // Non-ASCII text (UTF-8) is not binary.
  EXPECT_EQ(tokenize("name f\xC3\xA9mur"), (Strings{"name", "f\xC3\xA9mur"}));
}

TEST(Preprocessor, BinaryFileIsAnError) {
  TempDir dir;
  std::string junk;
  std::mt19937 random(42);
  for (int i = 0; i < 100000; ++i) junk.push_back(static_cast<char>(random() & 0xFF));
  const std::string path = dir.write("junk.jnt", junk);
  const ParseError error = error_of([&] { Preprocessor().tokenize_file(path); });
  EXPECT_EQ(error.where().file, path);
  EXPECT_TRUE(contains(error.message(), "binary data") || contains(error.message(), "too long"))
      << error.message();
}

TEST(Preprocessor, LongLineOverTheOptionLimit) {
  PreprocessorOptions options;
  options.max_line_length = 10;
  EXPECT_EQ(tokenize("0123456789\r\n0123456789", options).size(), 2u);
  const ParseError error = error_of("ok\n0123456789A\n", options);
  EXPECT_EQ(error.where().line, 2);
  EXPECT_EQ(error.message(), "line too long (11 bytes; limit 10)");
  EXPECT_TRUE(contains(error_of("a \\\nbcdefghijk", options).message(),
                       "too long after joining continued lines"));
}

TEST(Preprocessor, HundredMegabyteLine) {
  TempDir dir;
  const std::string path = dir.path("huge.jnt");
  constexpr std::size_t kSize = 100u << 20;
  {
    std::ofstream out(path, std::ios::binary);
    out << "first line\n";
    const std::string block(1 << 20, 'x');
    for (std::size_t written = 0; written < kSize; written += block.size()) out << block;
    out << "\nlast\n";
  }
  const auto start = std::chrono::steady_clock::now();
  const ParseError error = error_of([&] { Preprocessor().tokenize_file(path); });
  const auto seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(error.where().file, path);
  EXPECT_EQ(error.where().line, 2);
  EXPECT_EQ(error.message(), "line too long (104857600 bytes; limit 1048576)");
  EXPECT_LT(seconds, 30.0);  // one streaming pass; generous for sanitizer builds
  std::error_code ignored;
  fs::remove(path, ignored);
}

// Random mixtures of the syntax that matters: every outcome must be tokens or a
// ParseError (the sanitizer build checks there is no UB on the way).
TEST(Preprocessor, RandomInputGivesTokensOrParseErrorOnly) {
  const char* pieces[] = {"#if ",        "#ifdef A", "#elif ",     "#else", "#endif", "#define A ",
                          "#define B A", "#undef A", "defined(A)", "{",     "}",      "(",
                          ")",           ",",        "/*",         "*/",    "//",     "\\",
                          "\n",          "\r\n",     " ",          "1e5",   ".5",     "1/0",
                          "A",           "B",        "\"",         "#",     "+",      "-",
                          "*",           "!",        "&&",         "||",    "<=",     "%"};
  std::mt19937 random(1990);
  int errors = 0;
  for (int round = 0; round < 3000; ++round) {
    std::string text;
    const int count = static_cast<int>(random() % 30);
    for (int i = 0; i < count; ++i) text += pieces[random() % std::size(pieces)];
    try {
      Preprocessor().tokenize_string(text, "fuzz.jnt");
    } catch (const ParseError& error) {
      ++errors;
      EXPECT_EQ(error.where().file, "fuzz.jnt");
      EXPECT_GE(error.where().line, 1) << text;
    }
  }
  EXPECT_GT(errors, 0);
}

TEST(Preprocessor, TokenizeFileOfARealisticJointFile) {
  TempDir dir;
  const std::string path = dir.write("knee.jnt",
                                     "/* Appendix A style */\n"
                                     "#define KNEEang q4\n"
                                     "beginjoint (femur,tibia)\n"
                                     "tx 1 f5(KNEEang)   // translation\n"
                                     "ranges 1 KNEEang (-3.0, -1.46)\n"
                                     "endjoint\n");
  const auto tokens = Preprocessor().tokenize_file(path);
  EXPECT_EQ(texts(tokens), (Strings{"beginjoint", "(", "femur", ",", "tibia",   ")", "tx", "1",
                                    "f5",         "(", "q4",    ")", "ranges",  "1", "q4", "(",
                                    "-3.0",       ",", "-1.46", ")", "endjoint"}));
  expect_at(tokens[10], "q4", 4, 9, path);
  expect_at(tokens[11], ")", 4, 16, path);
  expect_at(tokens[20], "endjoint", 6, 1, path);
}

}  // namespace
}  // namespace reconsim
