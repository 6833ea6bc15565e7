// The geometry of one wrap surface against one straight segment of a path, with
// OpenSim 4.6's semantics (WrapCylinder, WrapSphere, WrapEllipsoid, WrapTorus
// wrapLine): everything here is in the wrap object's own frame, where the shape is
// centred at the origin. Pure functions: no model, no state, no allocation.
// docs/wrapping.md says what each shape computes and where ReconSim differs.
#pragma once

#include <Eigen/Core>

#include "reconsim/model/Wrap.h"

namespace reconsim::wrap {

// What a shape says about a segment P1-P2 (OpenSim's WrapAction).
enum class WrapCode {
  NoWrap,     // the segment passes clear of the surface (or the quadrant forbids it)
  Inside,     // an end point is inside the surface: the segment never wraps
  Wrapped,    // a candidate: among several, the segment whose length grows least wins
  Mandatory,  // taken at once: the first such segment of the wrap's range wins
};

// How a cylinder's tangent points are found. OpenSim 4.4 and later use its
// construction as it is when a path has exactly one wrap (not the shortest path);
// with two or more it adjusts the tangent points towards the geodesic, which
// ReconSim computes exactly (except for arcs under 4 mm, which OpenSim leaves).
enum class CylinderTangents { Construction, Geodesic };

// The wrapped segment P1 -> r1 -> (arc on the surface) -> r2 -> P2, and the exact
// derivatives of r1, r2 and the arc with respect to the six inputs
// (P1.x, P1.y, P1.z, P2.x, P2.y, P2.z), so that moment arms need no finite
// differences. Only meaningful for Wrapped and Mandatory.
struct WrapSolution {
  WrapCode code = WrapCode::NoWrap;
  Eigen::Vector3d r1 = Eigen::Vector3d::Zero();  // first tangent point (nearer P1)
  Eigen::Vector3d r2 = Eigen::Vector3d::Zero();  // second tangent point (nearer P2)
  double arc = 0.0;                              // length on the surface, r1 to r2
  Eigen::Matrix<double, 3, 6> dr1 = Eigen::Matrix<double, 3, 6>::Zero();
  Eigen::Matrix<double, 3, 6> dr2 = Eigen::Matrix<double, 3, 6>::Zero();
  Eigen::Matrix<double, 1, 6> darc = Eigen::Matrix<double, 1, 6>::Zero();
  // Whether the wrapped length |P1 - r1| + arc + |r2 - P2| is stationary in the
  // tangent points (a geodesic): then its gradient is just the two tangent lines'
  // directions and dr1, dr2 need not enter a moment arm.
  bool stationary = false;
  // Where the arc is a sum of chords (the ellipsoid), their number: a change of it
  // between two poses is a (tiny) step in the length. 0 otherwise.
  int pieces = 0;
  bool far_side = false;  // wrapped the long way round (a constrained quadrant)

  bool wraps() const { return code == WrapCode::Wrapped || code == WrapCode::Mandatory; }
  // |P1 - r1| + arc + |r2 - P2|: what replaces |P1 - P2| in the path's length.
  double wrapped_length(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) const {
    return (p1 - r1).norm() + arc + (r2 - p2).norm();
  }
};

// One shape each (the object's shape must match), and the dispatch on its shape.
WrapSolution wrap_cylinder(const WrapObject& object, const Eigen::Vector3d& p1,
                           const Eigen::Vector3d& p2, CylinderTangents tangents);
WrapSolution wrap_sphere(const WrapObject& object, const Eigen::Vector3d& p1,
                         const Eigen::Vector3d& p2);
WrapSolution wrap_ellipsoid(const WrapObject& object, WrapMethod method, const Eigen::Vector3d& p1,
                            const Eigen::Vector3d& p2);
WrapSolution wrap_torus(const WrapObject& object, const Eigen::Vector3d& p1,
                        const Eigen::Vector3d& p2, CylinderTangents tangents);
WrapSolution wrap_segment(const WrapObject& object, WrapMethod method, const Eigen::Vector3d& p1,
                          const Eigen::Vector3d& p2, CylinderTangents tangents);
// The same where only the tangent points and the arc are wanted (an iteration's
// intermediate steps): dr1, dr2 and darc may be left zero, which spares the cylinder
// its derivative pass. The values are those of wrap_segment, bit for bit.
WrapSolution wrap_segment_value(const WrapObject& object, WrapMethod method,
                                const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                CylinderTangents tangents);

// Points along a solution's arc for drawing, r1 first and r2 last (count >= 2), in
// the wrap frame, on the surface: the helix, great circle, or plane section.
// `p1`, `p2` and `method` must be those the solution was made from.
void wrap_arc_points(const WrapObject& object, WrapMethod method, const Eigen::Vector3d& p1,
                     const Eigen::Vector3d& p2, const WrapSolution& solution, int count,
                     Eigen::Vector3d* out);

// The wrap frame in its segment's: x_segment = rotation * x_wrap + translation.
Eigen::Matrix3d wrap_rotation(const WrapObject& object);

}  // namespace reconsim::wrap
