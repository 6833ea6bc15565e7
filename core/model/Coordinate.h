#pragma once

#include <string>
#include <vector>

namespace reconsim {

enum class CoordinateKind { Rotational, Translational };

// A generalized coordinate: one degree of freedom of the model (section 3.2.2).
// Values are SI: radians for rotational coordinates, metres for translational ones.
struct Coordinate {
  std::string name;
  CoordinateKind kind = CoordinateKind::Rotational;
  double range_min = 0.0;
  double range_max = 0.0;
  double default_value = 0.0;
  bool clamped = true;  // values are held inside [range_min, range_max]
  bool locked = false;
  std::vector<std::string> keys;  // keys that animate it in the viewer (section 3.2.2)
  // The 1990 dialect names each range for the plot menus (`range -10 120 hip_flex`).
  // The later dialect has no place for it, so it is not written back.
  std::string range_label;

  double clamp(double value) const {
    if (!clamped) return value;
    return value < range_min ? range_min : (value > range_max ? range_max : value);
  }
};

}  // namespace reconsim
