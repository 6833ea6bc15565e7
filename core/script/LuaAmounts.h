// Amounts in script arguments: a number in the function's own unit (metres for
// lengths, degrees for an osteotomy's angle, as docs/lua-api.md and the glossary
// say), or a string with its unit written out where that reads better:
//   m:lengthen_tendon("SOL", "1.5 cm")    rotate = {axis = ..., angle = "0.35 rad"}
// and a warning for a bare number that is implausible in the expected unit, which
// is nearly always a unit mix-up (m:lengthen_tendon("SEMIMEM", 1.5) meant 1.5 cm,
// not a tendon 1.5 m longer).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "reconsim/model/Model.h"

struct lua_State;

namespace reconsim::lua {

enum class AmountKind { Length, Angle };

// "VALUE UNIT" (the space optional) in SI: metres for lengths (units m, cm, mm),
// radians for angles (units deg, rad). Returns nullopt with `error` set for text
// that is not a number and a known unit of that kind.
std::optional<double> parse_amount(const std::string& text, AmountKind kind, std::string& error);

struct Amount {
  double value = 0.0;     // in metres (Length) or radians (Angle)
  bool had_unit = false;  // written as a string with its unit
  double given = 0.0;     // the bare number as written (metres or degrees), if no unit
};

// The amount at stack index `index`: a number (metres for a length, degrees for an
// angle, the units the API documents) or a unit string. Raises a Lua error naming
// `what` for anything else.
Amount amount_at(lua_State* L, int index, AmountKind kind, const char* what);

// Prints "file:line: warning: MESSAGE" to the script's error stream (the position
// of the script line that called the function), as the other script warnings do.
void warn(lua_State* L, const std::string& message);

// A length change (metres, written as a bare number) over half of `reference` (the
// tendon slack or optimal fiber length it changes) warns, naming the likely unit.
void warn_if_implausible_length_change(lua_State* L, const Amount& amount, double reference,
                                       const std::string& what, const std::string& reference_name);

// A displacement (metres, a bare number) longer than a bone is wide (10 cm) warns.
void warn_if_implausible_displacement(lua_State* L, const Amount& amount, const std::string& what);

// An angle written in degrees that is a round fraction of pi (0.785398 = pi/4) was
// almost certainly meant in radians: it warns. A small plain value such as 0.35 is
// a plausible angle in either unit, so it does not.
void warn_if_angle_looks_like_radians(lua_State* L, const Amount& amount, const std::string& what);

// The call sites' one-liners.

// Argument `arg`: a change of `muscle`'s `parameter` (tendon slack or optimal fiber
// length) in metres or with a length unit, warned about when implausible. `function`
// names the Lua function in messages ("lengthen_tendon").
double length_change_argument(lua_State* L, int arg, const Model& model,
                              const std::string& muscle, MuscleParameter parameter,
                              const char* function);

// table[key] as a displacement {x, y, z}, each a number (metres) or a length with its
// unit; `fallback` when absent. Warns about an implausible component.
Eigen::Vector3d displacement_field(lua_State* L, int table, const char* key,
                                   const Eigen::Vector3d& fallback, const char* what);

// table[key] as an angle in degrees or with its unit ("0.35 rad"), returned in
// radians; an error naming `what` when absent. Warns when it looks like radians.
double angle_field_radians(lua_State* L, int table, const char* key, const char* what);

}  // namespace reconsim::lua
