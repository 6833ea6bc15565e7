// What the shapes' own files give WrapShapes.cpp beyond the public functions: the
// cylinder without derivatives, and the points along an arc for drawing (in the wrap
// frame, r1 first and r2 last). Internal to core/model/wrap.
#pragma once

#include <Eigen/Core>

#include "reconsim/model/wrap/WrapShapes.h"

namespace reconsim::wrap {

// The cylinder's solution without its derivative pass (wrap_segment_value).
WrapSolution cylinder_value(const WrapObject& object, const Eigen::Vector3d& p1,
                            const Eigen::Vector3d& p2, CylinderTangents tangents);

// The helix round the axis, the long way when the solution went the long way.
void cylinder_arc_points(const WrapSolution& solution, int count, Eigen::Vector3d* out);

}  // namespace reconsim::wrap
