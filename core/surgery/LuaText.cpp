#include "reconsim/surgery/LuaText.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "reconsim/model/Units.h"

namespace reconsim {

std::string lua_quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (byte < 0x20 || byte == 0x7f) {
      // Three decimal digits always, so that a digit after the escape stays apart.
      char escape[5];
      std::snprintf(escape, sizeof escape, "\\%03u", static_cast<unsigned>(byte));
      out += escape;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

namespace {

// `e_text` as printf's "%.*e" writes it, in the form %g would choose but with every
// digit kept: fixed notation for exponents -5..16 ("4000", "0.0001"), else "1e-07".
std::string friendly(const char* e_text) {
  std::string s = e_text;
  std::string sign;
  if (s[0] == '-') {
    sign = "-";
    s.erase(0, 1);
  }
  const std::size_t e = s.find('e');
  const int exponent = std::atoi(s.c_str() + e + 1);
  std::string digits;
  for (std::size_t i = 0; i < e; ++i) {
    if (s[i] != '.') digits += s[i];
  }
  while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
  if (exponent >= -5 && exponent <= 16) {
    if (exponent < 0) return sign + "0." + std::string(-exponent - 1, '0') + digits;
    const std::size_t integer = static_cast<std::size_t>(exponent) + 1;
    if (digits.size() <= integer) return sign + digits + std::string(integer - digits.size(), '0');
    return sign + digits.substr(0, integer) + "." + digits.substr(integer);
  }
  char exp_text[16];
  std::snprintf(exp_text, sizeof exp_text, "e%c%02d", exponent < 0 ? '-' : '+', std::abs(exponent));
  std::string mantissa = digits.substr(0, 1);
  if (digits.size() > 1) mantissa += "." + digits.substr(1);
  return sign + mantissa + exp_text;
}

// The shortest decimal text of one of `candidates` that `accept` takes.
template <class Accept>
std::string shortest(const std::vector<double>& candidates, Accept accept) {
  char buffer[48];
  for (int precision = 1; precision <= 17; ++precision) {
    for (double c : candidates) {
      std::snprintf(buffer, sizeof buffer, "%.*e", precision - 1, c);
      if (accept(std::strtod(buffer, nullptr))) return friendly(buffer);
    }
  }
  return {};
}

}  // namespace

std::string lua_number(double value) {
  if (std::isnan(value)) return "(0/0)";
  if (std::isinf(value)) return value > 0 ? "math.huge" : "-math.huge";
  if (value == 0.0) return std::signbit(value) ? "-0.0" : "0";
  return shortest({value}, [&](double read) { return read == value; });
}

std::string lua_degrees(double radians) {
  if (!std::isfinite(radians) || radians == 0.0) return lua_number(radians);
  const double exact = radians_to_degrees(radians);
  // Candidates: the conversion and a few doubles either side of it.
  std::vector<double> candidates{exact};
  double below = exact;
  double above = exact;
  for (int k = 0; k < 4; ++k) {
    below = std::nextafter(below, -HUGE_VAL);
    above = std::nextafter(above, HUGE_VAL);
    candidates.push_back(below);
    candidates.push_back(above);
  }
  std::string text =
      shortest(candidates, [&](double read) { return degrees_to_radians(read) == radians; });
  if (text.empty()) {
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.16e", exact);
    text = friendly(buffer);
  }
  return text;
}

}  // namespace reconsim

