// Points along one shape's arc for drawing (wrap_arc_points dispatches here), in
// the wrap frame, r1 first and r2 last. Internal to core/model/wrap.
#pragma once

#include <Eigen/Core>

#include "reconsim/model/wrap/WrapShapes.h"

namespace reconsim::wrap {

// The helix round the axis, the long way when the solution went the long way.
void cylinder_arc_points(const WrapSolution& solution, int count, Eigen::Vector3d* out);

}  // namespace reconsim::wrap
