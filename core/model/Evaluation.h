// Evaluating a whole model at a pose: kinematics, every muscle's path, moment arms
// and isometric force, and the joint moments they produce (sections 3.2.4, 4.4).
#pragma once

#include <vector>

#include "reconsim/model/Model.h"
#include "reconsim/model/State.h"

namespace reconsim {

// update_kinematics, update_velocities, then every muscle's length, moment arms
// about every coordinate and force equilibrium. Allocates nothing once `state`
// was made for `model`.
void evaluate_pose(const Model& model, State& state);

// The kinematics and just the listed muscles, for sweeps of a few muscles (also
// allocation-free). The other muscles' entries in `state` are left as they were.
void evaluate_muscles(const Model& model, const std::vector<int>& muscles, State& state);

enum class ForcePart {
  ActivePlusPassive,  // the tendon force
  Active,             // the part the active fibers carry
  Passive,
};

// A muscle's moment about a coordinate: force times moment arm (N m). A positive
// moment drives the coordinate positive. Needs evaluate_pose().
double muscle_moment(const State& state, int muscle, int coordinate,
                     ForcePart part = ForcePart::ActivePlusPassive);

// The summed moment of `muscles` about `coordinate`. With direction +1 (or -1)
// only members whose moment is positive (negative) count: the moment of a group
// in its named direction, such as hip extension for `hip_ext`.
double total_moment(const State& state, const std::vector<int>& muscles, int coordinate,
                    ForcePart part = ForcePart::ActivePlusPassive, int direction = 0);

// The coordinate and sign a muscle group's name stands for, by the naming of the
// 1990 lower-limb model (`hip_ext`: hip_flexion, negative; `knee_ext`: knee_angle,
// positive; `ankle_pf`: ankle_angle, negative; ...). False when the name or the
// coordinate is unknown.
bool group_direction(const Model& model, const std::string& group, int& coordinate, int& sign);

}  // namespace reconsim
