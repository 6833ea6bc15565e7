#include "reconsim/model/Wrap.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace reconsim {

namespace {

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

}  // namespace

const char* to_string(WrapShape shape) {
  switch (shape) {
    case WrapShape::Sphere: return "sphere";
    case WrapShape::Cylinder: return "cylinder";
    case WrapShape::Ellipsoid: return "ellipsoid";
    case WrapShape::Torus: return "torus";
  }
  return "sphere";
}

const char* to_string(WrapMethod method) {
  switch (method) {
    case WrapMethod::Hybrid: return "hybrid";
    case WrapMethod::Midpoint: return "midpoint";
    case WrapMethod::Axial: return "axial";
  }
  return "hybrid";
}

std::string to_string(WrapQuadrant quadrant) {
  if (!quadrant.constrained()) return "all";
  const char axis[] = {'x', 'y', 'z'};
  return std::string(quadrant.sign < 0 ? "-" : "") + axis[quadrant.axis];
}

bool parse_wrap_shape(const std::string& text, WrapShape& out) {
  const std::string t = lower(text);
  const std::pair<const char*, WrapShape> names[] = {{"sphere", WrapShape::Sphere},
                                                     {"cylinder", WrapShape::Cylinder},
                                                     {"ellipsoid", WrapShape::Ellipsoid},
                                                     {"torus", WrapShape::Torus}};
  for (const auto& [name, shape] : names) {
    if (t == name) {
      out = shape;
      return true;
    }
  }
  return false;
}

bool parse_wrap_method(const std::string& text, WrapMethod& out) {
  const std::string t = lower(text);
  if (t == "hybrid") out = WrapMethod::Hybrid;
  else if (t == "midpoint") out = WrapMethod::Midpoint;
  else if (t == "axial") out = WrapMethod::Axial;
  else return false;
  return true;
}

bool parse_wrap_quadrant(const std::string& text, WrapQuadrant& out) {
  const std::string t = lower(text);
  if (t == "all" || t == "none" || t == "full" || t == "unassigned") {
    out = WrapQuadrant{};
    return true;
  }
  std::string axis = t;
  int sign = 1;
  if (!axis.empty() && (axis[0] == '+' || axis[0] == '-')) {
    sign = axis[0] == '-' ? -1 : 1;
    axis.erase(0, 1);
  }
  if (axis.size() != 1 || axis[0] < 'x' || axis[0] > 'z') return false;
  out = WrapQuadrant{axis[0] - 'x', sign};
  return true;
}

std::string wrap_object_problem(const WrapObject& o) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  switch (o.shape) {
    case WrapShape::Sphere:
      if (!positive(o.radius)) return "a sphere's radius must be > 0";
      break;
    case WrapShape::Cylinder:
      if (!positive(o.radius)) return "a cylinder's radius must be > 0";
      if (!positive(o.length)) return "a cylinder's length must be > 0";
      break;
    case WrapShape::Ellipsoid:
      for (int i = 0; i < 3; ++i) {
        if (!positive(o.dimensions[i])) return "each of an ellipsoid's three dimensions must be > 0";
      }
      break;
    case WrapShape::Torus:
      if (!positive(o.inner_radius) || !positive(o.outer_radius)) {
        return "a torus's inner and outer radii must be > 0";
      }
      if (!(o.inner_radius < o.outer_radius)) {
        return "a torus's inner (tube) radius must be smaller than its outer (ring) radius";
      }
      break;
  }
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(o.translation[i]) || !std::isfinite(o.xyz_body_rotation[i])) {
      return "translation and rotation must be finite numbers";
    }
  }
  return "";
}

}  // namespace reconsim
