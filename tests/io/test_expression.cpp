#include <gtest/gtest.h>

#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "reconsim/io/Expression.h"

namespace reconsim {
namespace {

const SourceLocation kWhere{"expr.jnt", 7, 10};

double eval(std::string_view text, const ExpressionOptions& options = {}) {
  return evaluate_expression(text, kWhere, options);
}

// The ParseError `text` raises (failing the test when it raises none).
ParseError error_of(std::string_view text, const ExpressionOptions& options = {}) {
  try {
    evaluate_expression(text, kWhere, options);
  } catch (const ParseError& error) {
    return error;
  }
  ADD_FAILURE() << "no error for: " << text;
  return ParseError({}, "none");
}

ExpressionOptions with_lookup() {
  ExpressionOptions options;
  options.lookup = [](std::string_view name) -> std::optional<double> {
    if (name == "BODY_MASS") return 70.0;
    if (name == "q4") return -0.5;
    return std::nullopt;
  };
  return options;
}

ExpressionOptions for_if() {
  ExpressionOptions options;
  options.unknown_identifiers_are_zero = true;
  options.is_defined = [](std::string_view name) { return name == "RIGHT" || name == "LEFT"; };
  return options;
}

TEST(Expression, Numbers) {
  EXPECT_DOUBLE_EQ(eval("2"), 2);
  EXPECT_DOUBLE_EQ(eval(".5"), 0.5);
  EXPECT_DOUBLE_EQ(eval("1."), 1.0);
  EXPECT_DOUBLE_EQ(eval("1e-3"), 0.001);
  EXPECT_DOUBLE_EQ(eval("2.5E+2"), 250);
  EXPECT_DOUBLE_EQ(eval("  0.1117  "), 0.1117);
}

TEST(Expression, PrecedenceAndAssociativity) {
  EXPECT_DOUBLE_EQ(eval("1 + 2 * 3"), 7);
  EXPECT_DOUBLE_EQ(eval("(1 + 2) * 3"), 9);
  EXPECT_DOUBLE_EQ(eval("10 - 4 - 3"), 3);
  EXPECT_DOUBLE_EQ(eval("24 / 4 / 3"), 2);
  EXPECT_DOUBLE_EQ(eval("7 % 4"), 3);
  EXPECT_DOUBLE_EQ(eval("7.5 % 2"), 1.5);
  EXPECT_DOUBLE_EQ(eval("-2 * -3"), 6);
  EXPECT_DOUBLE_EQ(eval("+-+2"), -2);
  EXPECT_DOUBLE_EQ(eval("1 + 2 < 4"), 1);    // + binds tighter than <
  EXPECT_DOUBLE_EQ(eval("1 < 2 == 1"), 1);   // < binds tighter than ==
  EXPECT_DOUBLE_EQ(eval("1 || 0 && 0"), 1);  // && binds tighter than ||
}

TEST(Expression, ComparisonsAndLogic) {
  EXPECT_EQ(eval("1 < 2"), 1);
  EXPECT_EQ(eval("2 < 1"), 0);
  EXPECT_EQ(eval("2 > 1"), 1);
  EXPECT_EQ(eval("2 <= 2"), 1);
  EXPECT_EQ(eval("3 >= 4"), 0);
  EXPECT_EQ(eval("3 == 3.0"), 1);
  EXPECT_EQ(eval("3 != 3"), 0);
  EXPECT_EQ(eval("!0"), 1);
  EXPECT_EQ(eval("!5"), 0);
  EXPECT_EQ(eval("!!5"), 1);
  EXPECT_EQ(eval("2 && 3"), 1);
  EXPECT_EQ(eval("0 || 0"), 0);
}

TEST(Expression, ShortCircuitSkipsErrorsInTheUnevaluatedOperand) {
  EXPECT_EQ(eval("0 && 1 / 0"), 0);
  EXPECT_EQ(eval("1 || 1 % 0"), 1);
  EXPECT_EQ(eval("0 && UNKNOWN"), 0);
  // Syntax errors count even there.
  EXPECT_NE(error_of("0 && (1").message().find("missing ')'"), std::string::npos);
}

TEST(Expression, IdentifiersThroughTheLookup) {
  EXPECT_DOUBLE_EQ(eval("0.1117 * BODY_MASS", with_lookup()), 0.1117 * 70);
  EXPECT_DOUBLE_EQ(eval("-q4", with_lookup()), 0.5);
}

TEST(Expression, UnknownIdentifierIsAnErrorOrZero) {
  const ParseError error = error_of("1 + BODY_MAS", with_lookup());
  EXPECT_EQ(error.message(), "unknown identifier 'BODY_MAS'");
  EXPECT_EQ(error.where().file, "expr.jnt");
  EXPECT_EQ(error.where().line, 7);
  EXPECT_EQ(error.where().column, 14);  // 10 + offset 4

  EXPECT_EQ(eval("UNKNOWN + 1", for_if()), 1);
  EXPECT_EQ(eval("UNKNOWN", for_if()), 0);
}

TEST(Expression, NoLookupMeansEveryIdentifierIsUnknown) {
  EXPECT_NE(error_of("x").message().find("unknown identifier 'x'"), std::string::npos);
}

TEST(Expression, Defined) {
  EXPECT_EQ(eval("defined(RIGHT)", for_if()), 1);
  EXPECT_EQ(eval("defined RIGHT", for_if()), 1);
  EXPECT_EQ(eval("defined ( LEFT ) && !defined MIDDLE", for_if()), 1);
  EXPECT_EQ(eval("defined(MIDDLE)", for_if()), 0);
  EXPECT_NE(error_of("defined(RIGHT", for_if()).message().find("expected ')'"), std::string::npos);
  EXPECT_NE(error_of("defined 3", for_if()).message().find("macro name after 'defined'"),
            std::string::npos);
  // Without an is_defined callback `defined` is an ordinary (here unknown) identifier.
  EXPECT_NE(error_of("defined").message().find("unknown identifier 'defined'"), std::string::npos);
}

TEST(Expression, DivisionAndModuloByZero) {
  ParseError error = error_of("1 / (2 - 2)");
  EXPECT_EQ(error.message(), "division by zero");
  EXPECT_EQ(error.where().line, 7);
  EXPECT_EQ(error.where().column, 12);  // the '/'
  EXPECT_EQ(error_of("5 % 0").message(), "modulo by zero");
}

TEST(Expression, NonFiniteResults) {
  EXPECT_NE(error_of("1e308 * 10").message().find("non-finite"), std::string::npos);
  EXPECT_NE(error_of("-1e308 - 1e308").message().find("non-finite"), std::string::npos);
  EXPECT_NE(error_of("1e999").message().find("out of range"), std::string::npos);
  ExpressionOptions options;
  options.lookup = [](std::string_view) -> std::optional<double> {
    return std::numeric_limits<double>::infinity();
  };
  EXPECT_NE(error_of("x", options).message().find("non-finite"), std::string::npos);
}

TEST(Expression, TrailingJunk) {
  ParseError error = error_of("1 + 2 3");
  EXPECT_NE(error.message().find("unexpected '3' after expression"), std::string::npos);
  EXPECT_EQ(error.where().column, 16);
  EXPECT_NE(error_of("2)").message().find("unexpected ')'"), std::string::npos);
  EXPECT_NE(error_of("1 & 2").message().find("unexpected '&'"), std::string::npos);
}

TEST(Expression, MalformedNumbers) {
  EXPECT_NE(error_of("1.2.3").message().find("invalid number '1.2.3'"), std::string::npos);
  EXPECT_NE(error_of("0x1F").message().find("invalid number '0x1F'"), std::string::npos);
  EXPECT_NE(error_of("1e").message().find("invalid number '1e'"), std::string::npos);
  EXPECT_NE(error_of("3m").message().find("invalid number '3m'"), std::string::npos);
}

TEST(Expression, SyntaxErrors) {
  EXPECT_EQ(error_of("").message(), "empty expression");
  EXPECT_EQ(error_of("   ").message(), "empty expression");
  EXPECT_NE(error_of("1 +").message().find("found end of expression"), std::string::npos);
  EXPECT_NE(error_of("* 2").message().find("found '*'"), std::string::npos);
  EXPECT_NE(error_of("(1 + 2").message().find("missing ')'"), std::string::npos);
  EXPECT_NE(error_of("(1 2)").message().find("expected ')' but found '2'"), std::string::npos);
  EXPECT_NE(error_of("1 + @").message().find("'@'"), std::string::npos);
  EXPECT_NE(error_of(std::string_view("1 +\x01", 4)).message().find("byte 0x01"),
            std::string::npos);
}

TEST(Expression, NestingLimit) {
  const std::string ok = std::string(150, '(') + "1" + std::string(150, ')');
  EXPECT_EQ(eval(ok), 1);
  const std::string deep = std::string(100000, '(') + "1" + std::string(100000, ')');
  EXPECT_NE(error_of(deep).message().find("nested too deeply (limit 200)"), std::string::npos);
  EXPECT_NE(error_of(std::string(100000, '-') + "1").message().find("nested too deeply"),
            std::string::npos);
  ExpressionOptions shallow;
  shallow.max_depth = 3;
  EXPECT_EQ(evaluate_expression("((1))", kWhere, shallow), 1);
  EXPECT_THROW(evaluate_expression("(((1)))", kWhere, shallow), ParseError);
}

TEST(Expression, UnknownColumnStaysUnknown) {
  try {
    evaluate_expression("1/0", {"f", 3, 0});
    FAIL() << "no error";
  } catch (const ParseError& error) {
    EXPECT_EQ(error.where().line, 3);
    EXPECT_EQ(error.where().column, 0);
    EXPECT_STREQ(error.what(), "f:3: error: division by zero");
  }
}

}  // namespace
}  // namespace reconsim
