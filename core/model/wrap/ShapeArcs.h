// The drawn arc of each of the sphere, ellipsoid and torus, for wrap_arc_points'
// dispatch (WrapShapes.h): `count` >= 2 points from r1 to r2 on the surface, in the
// wrap frame. `p1`, `p2` and `method` are those the solution was made from.
#pragma once

#include <Eigen/Core>

#include "reconsim/model/wrap/WrapShapes.h"

namespace reconsim::wrap {

// The great circle in the plane of P1, P2 and the centre, the short way or, for a
// far-side wrap, the long way round.
void sphere_arc_points(const WrapObject& object, const Eigen::Vector3d& p1,
                       const Eigen::Vector3d& p2, const WrapSolution& solution, int count,
                       Eigen::Vector3d* out);
// The section of the ellipsoid by the wrapping plane, swept from r1 to r2 by rays
// from the point where the plane meets the coordinate axis most normal to it (the
// rays OpenSim's chords are built on).
void ellipsoid_arc_points(const WrapObject& object, WrapMethod method, const Eigen::Vector3d& p1,
                          const Eigen::Vector3d& p2, const WrapSolution& solution, int count,
                          Eigen::Vector3d* out);
// The helix on the inner cylinder that stands in for the tube where the line
// passes nearest the ring.
void torus_arc_points(const WrapObject& object, const Eigen::Vector3d& p1,
                      const Eigen::Vector3d& p2, const WrapSolution& solution, int count,
                      Eigen::Vector3d* out);

}  // namespace reconsim::wrap
