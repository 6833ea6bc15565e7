// Unit conversions used at the edges of the program (files, CLI, GUI, Lua).
// Inside, everything is SI: metres, newtons, radians.
#pragma once

namespace reconsim {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegreesPerRadian = 180.0 / kPi;

constexpr double degrees_to_radians(double degrees) { return degrees / kDegreesPerRadian; }
constexpr double radians_to_degrees(double radians) { return radians * kDegreesPerRadian; }

}  // namespace reconsim
