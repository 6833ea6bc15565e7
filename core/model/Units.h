// Units for users, the only place they are defined. Inside, everything is SI:
// metres, newtons, radians. Users read and type degrees for angles everywhere;
// lengths are metres on the command line and in Lua, millimetres in the GUI's
// editors. The CLI, the Lua API, the host and the plugins all convert here, so
// that a value typed in one of them means the same in the others.
#pragma once

#include "reconsim/model/Coordinate.h"

namespace reconsim {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegreesPerRadian = 180.0 / kPi;
// The GUI's editors show path points, joint translations and fiber lengths in mm.
constexpr double kMillimetresPerMetre = 1000.0;

constexpr double degrees_to_radians(double degrees) { return degrees / kDegreesPerRadian; }
constexpr double radians_to_degrees(double radians) { return radians * kDegreesPerRadian; }

// A coordinate's value as users type and read it on the command line, in Lua and in
// the plot maker: degrees for a rotational coordinate, metres for a translational one.
//
// User units per SI unit (180/pi or 1): the factor a writer of the shortest decimal
// needs (format_scaled in core/io), so that -30 degrees reads back as -30.
constexpr double coordinate_units_per_si(const Coordinate& c) {
  return c.kind == CoordinateKind::Rotational ? kDegreesPerRadian : 1.0;
}
constexpr double coordinate_from_user(const Coordinate& c, double value) {
  return c.kind == CoordinateKind::Rotational ? degrees_to_radians(value) : value;
}
constexpr double coordinate_to_user(const Coordinate& c, double si) {
  return c.kind == CoordinateKind::Rotational ? radians_to_degrees(si) : si;
}
constexpr const char* coordinate_unit(const Coordinate& c) {
  return c.kind == CoordinateKind::Rotational ? "deg" : "m";
}

}  // namespace reconsim
