#include "reconsim/io/TokenStream.h"

#include <charconv>
#include <cmath>

namespace reconsim {

TokenStream::TokenStream(std::vector<Token> tokens, std::string file_name)
    : tokens_(std::move(tokens)), file_name_(std::move(file_name)) {}

std::size_t TokenStream::count(const char* text) const {
  std::size_t n = 0;
  for (const Token& token : tokens_) n += token.text == text;
  return n;
}

SourceLocation TokenStream::where() const {
  if (!at_end()) return tokens_[position_].where;
  if (!tokens_.empty()) {
    SourceLocation last = tokens_.back().where;
    last.column = 0;
    return last;
  }
  return {file_name_, 0, 0};
}

void TokenStream::fail(const SourceLocation& where, const std::string& message) const {
  throw ParseError(where, message);
}

const Token& TokenStream::peek(const char* expected) const {
  if (at_end()) fail(where(), std::string("unexpected end of file, expected ") + expected);
  return tokens_[position_];
}

const Token& TokenStream::next(const char* expected) {
  const Token& token = peek(expected);
  ++position_;
  return token;
}

bool TokenStream::accept(const char* text) {
  if (!next_is(text)) return false;
  ++position_;
  return true;
}

void TokenStream::expect(const char* text) {
  if (at_end()) fail(where(), std::string("unexpected end of file, expected '") + text + "'");
  const Token& token = tokens_[position_];
  if (token.text != text) {
    fail(token.where, std::string("expected '") + text + "', found '" + token.text + "'");
  }
  ++position_;
}

bool TokenStream::parse_number(const std::string& text, double& value) {
  if (text.empty()) return false;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (*begin == '+') ++begin;  // from_chars does not take a leading '+'
  // from_chars would read "inf" and "nan"; files must hold finite numbers only.
  const auto result = std::from_chars(begin, end, value, std::chars_format::general);
  return result.ec == std::errc() && result.ptr == end && std::isfinite(value);
}

double TokenStream::next_number(const char* expected) {
  const Token& token = peek(expected);
  double value = 0.0;
  if (!parse_number(token.text, value)) {
    std::string message = std::string("expected ") + expected + ", found '" + token.text + "'";
    double probe = 0.0;
    const auto r = std::from_chars(token.text.data(), token.text.data() + token.text.size(),
                                   probe, std::chars_format::general);
    if (r.ec == std::errc() && r.ptr == token.text.data() + token.text.size()) {
      message = std::string(expected) + " is not a finite number: '" + token.text + "'";
    } else if (r.ec == std::errc::result_out_of_range) {
      message = std::string(expected) + " is out of range: '" + token.text + "'";
    }
    fail(token.where, message);
  }
  ++position_;
  return value;
}

int TokenStream::next_count(const char* expected, int max_value) {
  const Token& token = peek(expected);
  int value = 0;
  const char* end = token.text.data() + token.text.size();
  const auto result = std::from_chars(token.text.data(), end, value);
  if (result.ec != std::errc() || result.ptr != end || value < 0 || value > max_value) {
    fail(token.where, std::string("expected ") + expected + " (a whole number from 0 to " +
                          std::to_string(max_value) + "), found '" + token.text + "'");
  }
  ++position_;
  return value;
}

std::pair<double, double> TokenStream::next_pair(const char* expected) {
  const Token& open = peek(expected);
  if (open.text != "(") {
    fail(open.where, std::string("expected ") + expected + " as '(a, b)', found '" + open.text + "'");
  }
  ++position_;
  // A pair cut short ("(1, 2" and then the next line) is reported at its '(', not at
  // whatever the next line holds.
  const auto check_continues = [&](const char* punctuation) {
    if (at_end() || same_line(open)) return;
    const Token& t = tokens_[position_];
    double number;
    if (punctuation ? t.text == punctuation : parse_number(t.text, number)) return;
    fail(open.where, std::string(expected) + " is not closed: expected " +
                         (punctuation ? std::string("'") + punctuation + "'" : "a number") +
                         " on its line, found '" + t.text + "' on line " +
                         std::to_string(t.where.line));
  };
  check_continues(nullptr);
  const double a = next_number("a number");
  check_continues(",");
  expect(",");
  check_continues(nullptr);
  const double b = next_number("a number");
  check_continues(")");
  expect(")");
  return {a, b};
}

bool TokenStream::same_line(const Token& a) const {
  if (at_end()) return false;
  const Token& b = tokens_[position_];
  return b.where.line == a.where.line && b.where.file == a.where.file;
}

std::string TokenStream::rest_of_line(const Token& first) {
  std::string text;
  // Punctuation is tokenized apart; glue it back so "(right)" stays "(right)".
  std::string previous;
  while (same_line(first)) {
    const std::string& piece = tokens_[position_++].text;
    const bool glue = previous == "(" || piece == ")" || piece == ",";
    if (!text.empty() && !glue) text += ' ';
    text += piece;
    previous = piece;
  }
  return text;
}

}  // namespace reconsim
