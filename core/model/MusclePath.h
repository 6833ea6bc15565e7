// Muscle paths at a pose (section 3.2.4, equation 6).
#pragma once

#include <Eigen/Core>

#include "model/Model.h"
#include "model/State.h"

namespace reconsim {

// Whether a path point is part of the path at the state's coordinate values:
// every one of its ranges must hold (bounds inclusive).
bool is_point_active(const PathPoint& point, const State& state);

// A path point in the root segment's frame.
Eigen::Vector3d point_in_root(const PathPoint& point, const State& state);

// Muscle-tendon length: the summed lengths of the lines joining the active points,
// after update_kinematics(). Allocates nothing.
double muscle_tendon_length(const Model& model, int muscle, const State& state);

}  // namespace reconsim
