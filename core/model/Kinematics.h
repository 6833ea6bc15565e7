// Forward kinematics with SIMM's joint semantics (section 3.2.2, ARCHITECTURE.md).
#pragma once

#include <string>

#include "reconsim/model/Model.h"
#include "reconsim/model/State.h"

namespace reconsim {

// The value of one degree of freedom (SI) at the state's coordinate values.
double dof_value(const Model& model, const Dof& dof, const State& state);

// The transform of a joint's child frame in its parent's frame, for the state.
RigidTransform joint_transform(const Model& model, const Joint& joint, const State& state);

// Plans the joint walk from the root segment (the first segment, e.g. the pelvis).
// Joints may be listed in either direction. Throws std::invalid_argument when a
// segment cannot be reached or a loop closes.
void plan_kinematics(const Model& model, State& state);

// Plans the walk again for a model whose segments or joints changed since `state`
// was made for it (an osteotomy adds a segment and a joint, its undo removes them),
// keeping the coordinate values (new coordinates at their defaults), then updates
// the kinematics and sizes the twists. Throws as plan_kinematics() does.
void replan_kinematics(const Model& model, State& state);

// Fills state.segment_to_root for state.q (clamping clamped coordinates first).
// Allocates nothing once the state was prepared for the model.
void update_kinematics(const Model& model, State& state);

// Fills state.segment_twists: for every segment and coordinate, the partial
// velocity of the segment's frame (section 3.2.4, equations 1-3, summed over every
// joint between the segment and the root). Call after update_kinematics().
// Allocates nothing.
void update_velocities(const Model& model, State& state);

}  // namespace reconsim
