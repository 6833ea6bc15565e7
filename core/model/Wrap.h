// Wrap surfaces: a muscle's path passes over a sphere, cylinder, ellipsoid or torus
// fixed in a segment instead of through the bone (SIMM's wrap objects, which OpenSim
// inherited as WrapObject and PathWrap). The description only; the geometry is in
// core/model/wrap/ and the wrapped path in WrapPath.h. See docs/wrapping.md.
#pragma once

#include <Eigen/Core>
#include <string>

namespace reconsim {

enum class WrapShape { Sphere, Cylinder, Ellipsoid, Torus };

// How the wrapping plane through an ellipsoid is chosen (SIMM's and OpenSim's
// "hybrid", "midpoint" and "axial"); the other shapes ignore it.
enum class WrapMethod { Hybrid, Midpoint, Axial };

// The side of the wrap frame a path must pass on: `axis` 0, 1 or 2 (x, y, z) with
// `sign` +1 or -1, or sign 0 for no constraint (SIMM's "none"/"full", OpenSim's "all").
struct WrapQuadrant {
  int axis = 0;
  int sign = 0;
  bool constrained() const { return sign != 0; }
  bool operator==(const WrapQuadrant& o) const {
    return sign == o.sign && (sign == 0 || axis == o.axis);
  }
};

// A wrap surface on a segment. Its own frame is placed in the segment's by
// `translation` and the body-fixed rotation x, then y, then z (radians), so that a
// segment point p has wrap-frame coordinates R^T (p - translation) with
// R = Rx(a) Ry(b) Rz(c). Each shape is centred at the origin of that frame.
struct WrapObject {
  std::string name;
  WrapShape shape = WrapShape::Sphere;
  int segment = -1;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d xyz_body_rotation = Eigen::Vector3d::Zero();  // radians

  // Sizes, metres, each > 0 for the shapes that use them:
  double radius = 0.05;  // sphere and cylinder
  double length = 1.0;   // cylinder, along its axis (the frame's z), centred
  Eigen::Vector3d dimensions = Eigen::Vector3d::Constant(0.05);  // ellipsoid semi-axes x, y, z
  double inner_radius = 0.01;  // torus: the tube's radius
  double outer_radius = 0.05;  // torus: the ring's (centre circle's) radius, in z = 0

  WrapQuadrant quadrant;
  bool active = true;  // an inactive object is skipped by every path
  // The ellipsoid method a muscle's wrap uses when it names none (SIMM's
  // `wrapmethod`; OpenSim has no object-level method and reads hybrid).
  WrapMethod method = WrapMethod::Hybrid;
  bool visible = true;  // drawn (display only)

  bool operator==(const WrapObject& o) const {
    return name == o.name && shape == o.shape && segment == o.segment &&
           translation == o.translation && xyz_body_rotation == o.xyz_body_rotation &&
           radius == o.radius && length == o.length && dimensions == o.dimensions &&
           inner_radius == o.inner_radius && outer_radius == o.outer_radius &&
           quadrant == o.quadrant && active == o.active && method == o.method &&
           visible == o.visible;
  }
};

// A muscle's use of a wrap object, in the muscle's ordered list of wraps. `first`
// and `last` are 1-based indices into Muscle::points (counting points that are not
// active at the pose), as OpenSim's PathWrap range and SIMM's `range a b` are; a value
// below 1 means the first or the last point. The wrap may only act between them.
struct MuscleWrap {
  int object = -1;  // index into Model::wrap_objects
  WrapMethod method = WrapMethod::Hybrid;
  int first = -1;
  int last = -1;
  bool operator==(const MuscleWrap& o) const {
    return object == o.object && method == o.method && first == o.first && last == o.last;
  }
};

const char* to_string(WrapShape);     // "sphere", "cylinder", "ellipsoid", "torus"
const char* to_string(WrapMethod);    // "hybrid", "midpoint", "axial"
std::string to_string(WrapQuadrant);  // "all", "x", "-x", ... (OpenSim's spelling)
// Parse case-insensitively; false for a name that is not one. Quadrants accept
// OpenSim's and SIMM's spellings: all, none, full, unassigned, x, +x, -x, ...
bool parse_wrap_shape(const std::string& text, WrapShape& out);
bool parse_wrap_method(const std::string& text, WrapMethod& out);
bool parse_wrap_quadrant(const std::string& text, WrapQuadrant& out);

// What is wrong with an object's sizes (every size its shape uses must be finite
// and > 0; a torus's tube must be thinner than its ring), or "" when nothing is.
// Readers and operations refuse such objects with this message.
std::string wrap_object_problem(const WrapObject& object);

}  // namespace reconsim
