// Muscle paths at a pose (section 3.2.4, equation 6).
#pragma once

#include <Eigen/Core>

#include "reconsim/model/Model.h"
#include "reconsim/model/State.h"

namespace reconsim {

// Whether a path point is part of the path at the state's coordinate values:
// every one of its ranges must hold (bounds inclusive).
bool is_point_active(const PathPoint& point, const State& state);

// A path point in its segment's frame at the state's coordinates: its position, with
// the components of a moving point (PathPoint::moving) from their functions.
Eigen::Vector3d point_in_segment(const Model& model, const PathPoint& point, const State& state);
// A path point in the root segment's frame.
Eigen::Vector3d point_in_root(const Model& model, const PathPoint& point, const State& state);
// The same for a point known not to move (its fixed position only).
Eigen::Vector3d point_in_root(const PathPoint& point, const State& state);

// Muscle-tendon length: the summed lengths of the lines joining the active points,
// after update_kinematics(). Allocates nothing.
double muscle_tendon_length(const Model& model, int muscle, const State& state);

// Whether a muscle's length (and so its force and moment arms) can change with a
// coordinate: some joint between its path points' segments depends on it, or a
// via point's range does. Needs plan_kinematics() (any State made for the model).
bool muscle_depends_on(const Model& model, int muscle, int coordinate, const State& state);

// Moment arms by the partial-velocity method (section 3.2.4, equations 1-4, summed
// over every joint the muscle spans): r = -dL/dq, so a positive moment arm means
// the muscle's force drives q positive. Needs update_kinematics() and
// update_velocities(). Exact within a region where the active points do not change.
double moment_arm(const Model& model, int muscle, int coordinate, const State& state);
// All coordinates at once into out[0 .. coordinate count). Allocates nothing.
void moment_arms(const Model& model, int muscle, const State& state, double* out);
// Both in one pass over the path: returns the muscle-tendon length.
double length_and_moment_arms(const Model& model, int muscle, const State& state, double* out);

}  // namespace reconsim
