#include "reconsim/io/Expression.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace reconsim {

namespace {

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
bool is_ident_start(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
}
bool is_ident_char(char c) {
  return is_ident_start(c) || is_digit(c);
}
bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

// How an error message shows the character it stumbled on.
std::string describe_char(char c) {
  const auto byte = static_cast<unsigned char>(c);
  if (byte > 0x20 && byte < 0x7F) return std::string("'") + c + "'";
  char text[16];
  std::snprintf(text, sizeof text, "byte 0x%02X", static_cast<unsigned>(byte));
  return text;
}

// Recursive descent over `text`, one function per precedence level. `live` is false
// inside the unevaluated operand of a short-circuiting && or ||: that operand is still
// parsed (syntax errors are errors), but its semantic errors (division by zero, unknown
// identifiers, overflow) are not, as in C.
class Parser {
 public:
  Parser(std::string_view text, const SourceLocation& where, const ExpressionOptions& options)
      : text_(text), where_(where), options_(options) {}

  double parse() {
    skip_space();
    if (at_end()) fail(0, "empty expression");
    const double value = parse_or(true);
    skip_space();
    if (!at_end()) fail(pos_, "unexpected " + describe_char(text_[pos_]) + " after expression");
    return value;
  }

 private:
  double parse_or(bool live) {
    double value = parse_and(live);
    while (accept("||")) {
      const bool left = value != 0;
      const double right = parse_and(live && !left);
      value = (left || right != 0) ? 1 : 0;
    }
    return value;
  }

  double parse_and(bool live) {
    double value = parse_equality(live);
    while (accept("&&")) {
      const bool left = value != 0;
      const double right = parse_equality(live && left);
      value = (left && right != 0) ? 1 : 0;
    }
    return value;
  }

  double parse_equality(bool live) {
    double value = parse_relation(live);
    for (;;) {
      if (accept("==")) {
        value = value == parse_relation(live) ? 1 : 0;
      } else if (accept("!=")) {
        value = value != parse_relation(live) ? 1 : 0;
      } else {
        return value;
      }
    }
  }

  double parse_relation(bool live) {
    double value = parse_sum(live);
    for (;;) {
      // The two-character operators first, so "<=" is not read as "<" then "=".
      if (accept("<=")) {
        value = value <= parse_sum(live) ? 1 : 0;
      } else if (accept(">=")) {
        value = value >= parse_sum(live) ? 1 : 0;
      } else if (accept("<")) {
        value = value < parse_sum(live) ? 1 : 0;
      } else if (accept(">")) {
        value = value > parse_sum(live) ? 1 : 0;
      } else {
        return value;
      }
    }
  }

  double parse_sum(bool live) {
    double value = parse_product(live);
    for (;;) {
      skip_space();
      const std::size_t op = pos_;  // where an error in this operation is reported
      if (accept("+")) {
        value = checked(value + parse_product(live), op, live);
      } else if (accept("-")) {
        value = checked(value - parse_product(live), op, live);
      } else {
        return value;
      }
    }
  }

  double parse_product(bool live) {
    double value = parse_unary(live);
    for (;;) {
      skip_space();
      const std::size_t op = pos_;  // where an error in this operation is reported
      if (accept("*")) {
        value = checked(value * parse_unary(live), op, live);
      } else if (accept("/")) {
        const double divisor = parse_unary(live);
        if (divisor == 0) {
          if (live) fail(op, "division by zero");
          value = 0;
        } else {
          value = checked(value / divisor, op, live);
        }
      } else if (accept("%")) {
        const double divisor = parse_unary(live);
        if (divisor == 0) {
          if (live) fail(op, "modulo by zero");
          value = 0;
        } else {
          value = checked(std::fmod(value, divisor), op, live);
        }
      } else {
        return value;
      }
    }
  }

  double parse_unary(bool live) {
    const DepthGuard guard(*this);
    skip_space();
    // "!=" cannot start an operand, so a '!' here is always logical not.
    if (accept("+")) return parse_unary(live);
    if (accept("-")) return -parse_unary(live);
    if (accept("!")) return parse_unary(live) == 0 ? 1 : 0;
    return parse_primary(live);
  }

  double parse_primary(bool live) {
    skip_space();
    if (at_end()) fail(pos_, "expected a number, identifier or '(' but found end of expression");
    const char c = text_[pos_];
    if (c == '(') {
      const std::size_t open = pos_++;
      const double value = parse_or(live);
      skip_space();
      if (at_end()) fail(open, "missing ')' for this '('");
      if (!accept(")")) fail(pos_, "expected ')' but found " + describe_char(text_[pos_]));
      return value;
    }
    if (is_digit(c) || (c == '.' && pos_ + 1 < text_.size() && is_digit(text_[pos_ + 1]))) {
      return parse_number();
    }
    if (is_ident_start(c)) return parse_identifier(live);
    fail(pos_, "expected a number, identifier or '(' but found " + describe_char(c));
  }

  // C decimal floating syntax: digits [. digits] [e [+-] digits], or .digits [...].
  // Whatever follows it must not continue a word, so "1.2.3", "0x1F" and "3m" are errors
  // instead of being read as 1.2, 0 or 3.
  double parse_number() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && is_digit(text_[pos_])) ++pos_;
    if (pos_ < text_.size() && text_[pos_] == '.') {
      ++pos_;
      while (pos_ < text_.size() && is_digit(text_[pos_])) ++pos_;
    }
    bool valid = true;
    if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      ++pos_;
      if (pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-')) ++pos_;
      if (pos_ >= text_.size() || !is_digit(text_[pos_])) valid = false;
      while (pos_ < text_.size() && is_digit(text_[pos_])) ++pos_;
    }
    const std::size_t end = pos_;
    // Extend over the rest of the word so the message shows all of it.
    while (pos_ < text_.size() && (is_ident_char(text_[pos_]) || text_[pos_] == '.')) {
      valid = false;
      ++pos_;
    }
    const std::string_view lexeme = text_.substr(start, pos_ - start);
    if (!valid) fail(start, "invalid number '" + std::string(lexeme) + "'");

    double value = 0;
    const char* first = text_.data() + start;
    const auto result = std::from_chars(first, text_.data() + end, value);
    if (result.ec != std::errc() || result.ptr != text_.data() + end || !std::isfinite(value)) {
      fail(start, "number out of range '" + std::string(lexeme) + "'");
    }
    return value;
  }

  double parse_identifier(bool live) {
    const std::size_t start = pos_;
    const std::string_view name = read_identifier();
    if (name == "defined" && options_.is_defined) return parse_defined(start);

    std::optional<double> value;
    if (options_.lookup) value = options_.lookup(name);
    if (value) {
      if (!std::isfinite(*value) && live) {
        fail(start, "identifier '" + std::string(name) + "' has a non-finite value");
      }
      return *value;
    }
    if (!options_.unknown_identifiers_are_zero && live) {
      fail(start, "unknown identifier '" + std::string(name) + "'");
    }
    return 0;
  }

  // `defined NAME` or `defined ( NAME )`; `defined` itself was read, starting at `start`.
  double parse_defined(std::size_t start) {
    skip_space();
    const bool parenthesized = accept("(");
    skip_space();
    if (at_end() || !is_ident_start(text_[pos_]))
      fail(start, "expected a macro name after 'defined'");
    const bool value = options_.is_defined(read_identifier());
    if (parenthesized) {
      skip_space();
      if (!accept(")")) fail(start, "expected ')' after 'defined ( NAME'");
    }
    return value ? 1 : 0;
  }

  std::string_view read_identifier() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && is_ident_char(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }

  double checked(double value, std::size_t op, bool live) {
    if (!std::isfinite(value)) {
      if (live) fail(op, "non-finite result (overflow)");
      return 0;
    }
    return value;
  }

  // Skips white space, then consumes `op` if it comes next.
  bool accept(std::string_view op) {
    skip_space();
    if (text_.substr(pos_, op.size()) != op) return false;
    pos_ += op.size();
    return true;
  }

  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
  }
  bool at_end() const { return pos_ >= text_.size(); }

  [[noreturn]] void fail(std::size_t offset, const std::string& message) const {
    SourceLocation where = where_;
    if (where.column > 0) {
      const std::size_t column = static_cast<std::size_t>(where.column) + offset;
      constexpr auto int_max = static_cast<std::size_t>(std::numeric_limits<int>::max());
      where.column = column > int_max ? 0 : static_cast<int>(column);
    }
    throw ParseError(where, message);
  }

  // Counts the nesting of parse_unary (every parenthesis and unary operator passes
  // through it), failing before the recursion gets deep enough to hurt.
  class DepthGuard {
   public:
    explicit DepthGuard(Parser& parser) : parser_(parser) {
      if (++parser_.depth_ > parser_.options_.max_depth) {
        parser_.fail(parser_.pos_, "expression nested too deeply (limit " +
                                       std::to_string(parser_.options_.max_depth) + ")");
      }
    }
    ~DepthGuard() { --parser_.depth_; }
    DepthGuard(const DepthGuard&) = delete;
    DepthGuard& operator=(const DepthGuard&) = delete;

   private:
    Parser& parser_;
  };

  std::string_view text_;
  const SourceLocation& where_;
  const ExpressionOptions& options_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

double evaluate_expression(std::string_view text, const SourceLocation& where,
                           const ExpressionOptions& options) {
  return Parser(text, where, options).parse();
}

}  // namespace reconsim
