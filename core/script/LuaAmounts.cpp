#include "reconsim/script/LuaAmounts.h"

#include <lauxlib.h>
#include <lua.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "reconsim/io/NumberFormat.h"
#include "reconsim/model/Units.h"

namespace reconsim::lua {

namespace {

// Divided, not multiplied (by 0.01): 1.5 / 100 is the double nearest 0.015, the
// same as the number 0.015 in a script, so "1.5 cm" and 0.015 make the same model.
struct LengthUnit {
  const char* name;
  double divisor;
};
const LengthUnit kLengthUnits[] = {{"m", 1.0}, {"cm", 100.0}, {"mm", 1000.0}};

std::string trim(const std::string& text) {
  std::size_t begin = 0, end = text.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(text[begin]))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(text[end - 1]))) --end;
  return text.substr(begin, end - begin);
}

std::string unit_list(AmountKind kind) {
  return kind == AmountKind::Length ? "m, cm or mm" : "deg or rad";
}

std::string shortest(double value) { return format_number(value); }

}  // namespace

std::optional<double> parse_amount(const std::string& text, AmountKind kind,
                                   std::string& error) {
  const std::string trimmed = trim(text);
  // The number: strtod reads it; what follows (after optional spaces) is the unit.
  const char* begin = trimmed.c_str();
  char* after = nullptr;
  const double value = std::strtod(begin, &after);
  const std::string example = kind == AmountKind::Length ? "\"1.5 cm\"" : "\"20 deg\"";
  if (after == begin) {
    error = "'" + text + "' is not an amount such as " + example;
    return std::nullopt;
  }
  const std::string number_text(begin, static_cast<std::size_t>(after - begin));
  // strtod also reads "inf", "nan" and hexadecimal: none of them is an amount.
  if (!std::isfinite(value) || number_text.find_first_of("xXnN") != std::string::npos) {
    error = "'" + text + "' is not a finite amount";
    return std::nullopt;
  }
  const std::string unit = trim(after);
  if (unit.empty()) {
    error = "'" + text + "' has no unit (write it as " + example + ", or give a number)";
    return std::nullopt;
  }
  if (kind == AmountKind::Length) {
    for (const LengthUnit& u : kLengthUnits) {
      if (unit == u.name) return value / u.divisor;
    }
  } else {
    // Degrees convert as a bare number of degrees does, so "20 deg" and 20 agree.
    if (unit == "deg") return degrees_to_radians(value);
    if (unit == "rad") return value;
  }
  error = "'" + text + "': unknown unit '" + unit + "' (use " + unit_list(kind) + ")";
  return std::nullopt;
}

Amount amount_at(lua_State* L, int index, AmountKind kind, const char* what) {
  index = lua_absindex(L, index);
  // A number, but not a numeric string: "1.5" without its unit says nothing new.
  if (lua_type(L, index) == LUA_TNUMBER) {
    const double number = lua_tonumber(L, index);
    return {kind == AmountKind::Length ? number : degrees_to_radians(number), false, number};
  }
  if (lua_type(L, index) == LUA_TSTRING) {
    std::string error;
    const auto value = parse_amount(lua_tostring(L, index), kind, error);
    if (!value) luaL_error(L, "%s: %s", what, error.c_str());
    return {*value, true, 0.0};
  }
  const char* unit = kind == AmountKind::Length ? "metres" : "degrees";
  const char* example = kind == AmountKind::Length ? "\"1.5 cm\"" : "\"20 deg\"";
  luaL_error(L, "%s: expected a number (%s) or an amount with its unit such as %s, got %s", what,
             unit, example, luaL_typename(L, index));
  return {};
}

void warn(lua_State* L, const std::string& message) {
  luaL_where(L, 1);  // "file:line: " of the calling script line, or "" if unknown
  const std::string where = lua_tostring(L, -1);
  lua_pop(L, 1);
  lua_writestringerror("%s\n", (where + "warning: " + message).c_str());
}

void warn_if_implausible_length_change(lua_State* L, const Amount& amount, double reference,
                                       const std::string& what,
                                       const std::string& reference_name) {
  if (amount.had_unit || !(reference > 0) || std::abs(amount.value) <= 0.5 * reference) return;
  const double size = std::abs(amount.value);
  const char* likely = size >= 10 ? "mm" : "cm";
  std::ostringstream message;
  message << what << ": " << shortest(amount.value) << " m is more than half of "
          << reference_name << " (" << shortest(reference) << " m); amounts are in metres. "
          << "If you meant " << shortest(amount.value) << " " << likely << ", write \""
          << shortest(amount.value) << " " << likely << "\"";
  warn(L, message.str());
}

void warn_if_implausible_displacement(lua_State* L, const Amount& amount,
                                      const std::string& what) {
  if (amount.had_unit || std::abs(amount.value) <= 0.1) return;
  const char* likely = std::abs(amount.value) >= 10 ? "mm" : "cm";
  warn(L, what + ": " + shortest(amount.value) +
              " m is longer than any osteotomy displacement; amounts are in metres. If you "
              "meant " + shortest(amount.value) + " " + likely + ", write \"" +
              shortest(amount.value) + " " + likely + "\"");
}

void warn_if_angle_looks_like_radians(lua_State* L, const Amount& amount,
                                      const std::string& what) {
  if (amount.had_unit || amount.given == 0.0) return;
  const double pi = 3.14159265358979323846;
  const double size = std::abs(amount.given);
  // pi/12 .. 2 pi in steps of pi/12 (15 degrees), and pi/8, pi/5 ...: the radians a
  // person types from a formula. A round number of degrees is never one of them.
  for (const int denominator : {1, 2, 3, 4, 5, 6, 8, 9, 10, 12, 18, 36}) {
    for (int numerator = 1; numerator <= 2 * denominator; ++numerator) {
      const double radians = numerator * pi / denominator;
      if (std::abs(size - radians) <= 5e-4 * radians && std::abs(size - std::round(size)) > 1e-6) {
        std::ostringstream message;
        message << what << ": " << shortest(amount.given) << " looks like radians ("
                << (numerator == 1 ? "" : std::to_string(numerator)) << "pi"
                << (denominator == 1 ? "" : "/" + std::to_string(denominator))
                << "), but this angle is in degrees. If you meant radians, write \""
                << shortest(amount.given) << " rad\"";
        warn(L, message.str());
        return;
      }
    }
  }
}

double length_change_argument(lua_State* L, int arg, const Model& model,
                              const std::string& muscle, MuscleParameter parameter,
                              const char* function) {
  const Amount amount = amount_at(L, arg, AmountKind::Length, function);
  const int m = model.find_muscle(muscle);
  if (m >= 0) {  // an unknown muscle is the operation's error to report
    const bool tendon = parameter == MuscleParameter::TendonSlackLength;
    warn_if_implausible_length_change(
        L, amount, model.parameter(m, parameter), function,
        muscle + (tendon ? "'s tendon slack length" : "'s optimal fiber length"));
  }
  return amount.value;
}

Eigen::Vector3d displacement_field(lua_State* L, int table, const char* key,
                                   const Eigen::Vector3d& fallback, const char* what) {
  table = lua_absindex(L, table);
  const int type = lua_getfield(L, table, key);
  Eigen::Vector3d v = fallback;
  if (type != LUA_TNIL) {
    const std::string where = std::string(what) + ": " + key;
    if (type != LUA_TTABLE || luaL_len(L, -1) != 3) {
      luaL_error(L, "%s must be a table of 3 lengths {x, y, z} (metres, or such as \"5 mm\")",
                 where.c_str());
    }
    for (int i = 0; i < 3; ++i) {
      lua_geti(L, -1, i + 1);
      const Amount amount = amount_at(L, -1, AmountKind::Length, where.c_str());
      lua_pop(L, 1);
      warn_if_implausible_displacement(L, amount, where);
      v[i] = amount.value;
    }
  }
  lua_pop(L, 1);
  return v;
}

double angle_field_radians(lua_State* L, int table, const char* key, const char* what) {
  table = lua_absindex(L, table);
  if (lua_getfield(L, table, key) == LUA_TNIL) {
    luaL_error(L, "%s needs %s = DEGREES (or an angle such as \"20 deg\", \"0.35 rad\")", what,
               key);
  }
  const std::string where = std::string(what) + ": " + key;
  const Amount amount = amount_at(L, -1, AmountKind::Angle, where.c_str());
  lua_pop(L, 1);
  warn_if_angle_looks_like_radians(L, amount, where);
  return amount.value;
}

}  // namespace reconsim::lua
