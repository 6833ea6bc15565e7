#include "reconsim/render/ColorModes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace reconsim::render {

ColorMode parse_color_mode(const std::string& name) {
  if (name == "group") return ColorMode::Group;
  if (name == "force") return ColorMode::Force;
  if (name == "activation") return ColorMode::Activation;
  if (name == "fiber_length") return ColorMode::FiberLength;
  throw std::invalid_argument("unknown color mode '" + name +
                              "' (expected group, force, activation or fiber_length)");
}

Rgb group_color(int group) {
  // Tableau-like hues; no ivory or yellow (bone and highlight colors).
  static const Rgb palette[] = {
      {0.84, 0.15, 0.16}, {0.12, 0.47, 0.71}, {0.17, 0.63, 0.17}, {0.58, 0.40, 0.74},
      {1.00, 0.50, 0.05}, {0.09, 0.75, 0.81}, {0.89, 0.47, 0.76}, {0.55, 0.34, 0.29},
      {0.00, 0.35, 0.25}, {0.40, 0.20, 0.60}, {0.65, 0.00, 0.35}, {0.30, 0.30, 0.85},
  };
  constexpr int count = sizeof palette / sizeof palette[0];
  if (group < 0) return {0.5, 0.5, 0.5};
  return palette[group % count];
}

Rgb cool_warm(double t) {
  // Key colors of Moreland's diverging map (2009), linearly interpolated.
  static const Rgb keys[] = {
      {0.230, 0.299, 0.754}, {0.552, 0.690, 0.996}, {0.865, 0.865, 0.865},
      {0.958, 0.604, 0.482}, {0.706, 0.016, 0.150},
  };
  if (!std::isfinite(t)) t = 0.0;
  t = std::clamp(t, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  const Rgb& a = keys[i];
  const Rgb& b = keys[i + 1];
  return {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f};
}

Rgb muscle_color(ColorMode mode, const Model& model, const State& state, int muscle) {
  if (model.muscles[muscle].tenotomized) return kCutColor;
  const bool evaluated = static_cast<std::size_t>(muscle) < state.muscles.size();
  switch (mode) {
    case ColorMode::Group: {
      const Muscle& m = model.muscles[muscle];
      return group_color(m.groups.empty() ? -1 : model.find_group(m.groups.front()));
    }
    case ColorMode::Force: {
      const double max_force = model.parameter(muscle, MuscleParameter::MaxForce);
      const double force = evaluated ? state.muscles[muscle].tendon_force : 0.0;
      return cool_warm(max_force > 0.0 ? force / max_force : 0.0);
    }
    case ColorMode::Activation:
      return cool_warm(model.parameter(muscle, MuscleParameter::Activation));
    case ColorMode::FiberLength: {
      if (!evaluated || state.muscles[muscle].slack) return kSlackColor;
      return cool_warm(state.muscles[muscle].normalized_fiber_length - 0.5);
    }
  }
  return {0.5, 0.5, 0.5};
}

}  // namespace reconsim::render
