// How muscles are colored: by group, or by a quantity of the pose mapped onto a
// color scale (no VTK here).
#pragma once

#include <string>

#include "reconsim/model/Model.h"
#include "reconsim/model/State.h"

namespace reconsim::render {

struct Rgb {
  double r = 0.0, g = 0.0, b = 0.0;
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
};

enum class ColorMode { Group, Force, Activation, FiberLength };

// "group", "force", "activation", "fiber_length"; std::invalid_argument otherwise.
ColorMode parse_color_mode(const std::string& name);

// A fixed color per muscle group index (cycled past the palette's twelve), chosen
// to be told apart from each other and from the bone color.
Rgb group_color(int group);

// Blue (0) through light gray (0.5) to red (1), clamped: Moreland's cool-warm
// scale, which stays readable for the color-blind and in gray print.
Rgb cool_warm(double t);

// The color of a muscle at an evaluated state:
//   Group        group_color of its first group (gray when it has none);
//   Force        cool_warm(tendon force / max force): 0 blue, 1 red;
//   Activation   cool_warm(activation);
//   FiberLength  normalized fiber length 0.5 blue, 1 (optimal) light gray, 1.5 red;
//                a slack muscle (its tendon carries no force) dark gray.
// A muscle cut by a tenotomy is kCutColor in every mode.
Rgb muscle_color(ColorMode mode, const Model& model, const State& state, int muscle);

// The color of a highlighted muscle or point.
inline constexpr Rgb kHighlightColor{1.0, 0.85, 0.0};
// Slack muscles under FiberLength.
inline constexpr Rgb kSlackColor{0.28, 0.28, 0.28};
// Muscles cut by a tenotomy: they keep their path but carry no force.
inline constexpr Rgb kCutColor{0.12, 0.12, 0.12};
// Bone surfaces (ivory).
inline constexpr Rgb kBoneColor{0.89, 0.86, 0.79};

}  // namespace reconsim::render
