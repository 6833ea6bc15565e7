// A small evaluator of the double-valued expressions SIMM files contain: the
// conditions of `#if` / `#elif` and the `{ ... }` arithmetic of ordinary lines.
//
// Grammar (C precedence, loosest first; all values are doubles, truth is "not 0",
// comparisons and logical operators yield 1 or 0):
//   or       := and ( "||" and )*
//   and      := equality ( "&&" equality )*
//   equality := relation ( ( "==" | "!=" ) relation )*
//   relation := sum ( ( "<" | ">" | "<=" | ">=" ) sum )*
//   sum      := product ( ( "+" | "-" ) product )*
//   product  := unary ( ( "*" | "/" | "%" ) unary )*
//   unary    := ( "+" | "-" | "!" ) unary | primary
//   primary  := number | identifier | "defined" ( "(" NAME ")" | NAME ) | "(" or ")"
// Numbers use C's decimal floating syntax (`2`, `.5`, `1.`, `1e-3`). `&&` and `||`
// short-circuit as in C: `0 && 1/0` is 0, not an error.
#pragma once

#include <functional>
#include <optional>
#include <string_view>

#include "reconsim/io/ParseError.h"

namespace reconsim {

struct ExpressionOptions {
  // The value of an identifier, or nullopt when it is unknown. Empty: none is known.
  std::function<std::optional<double>(std::string_view)> lookup;
  // Whether a macro is defined, for `defined(NAME)` and `defined NAME`. Empty: `defined`
  // is an ordinary identifier.
  std::function<bool(std::string_view)> is_defined;
  // true (`#if`): an unknown identifier is 0, as in C. false (`{}` arithmetic): it is an
  // error, since it is almost always a misspelt macro.
  bool unknown_identifiers_are_zero = false;
  // Limit of nested parentheses and unary operators, so hostile input cannot overflow
  // the stack of the recursive-descent parser.
  int max_depth = 200;
};

// Evaluates `text`. `where` is the location of text's first character: errors
// (syntax, unknown identifier, division or modulo by zero, a non-finite value,
// trailing junk, too deep nesting) are ParseErrors at where's file and line, and at
// where.column plus the offset of the culprit when where.column is known (> 0).
double evaluate_expression(std::string_view text, const SourceLocation& where,
                           const ExpressionOptions& options = {});

}  // namespace reconsim
