#include "model/Kinematics.h"

#include <Eigen/Geometry>
#include <stdexcept>

namespace reconsim {

State::State(const Model& model) {
  q.reserve(model.coordinates.size());
  for (const Coordinate& c : model.coordinates) q.push_back(c.default_value);
  plan_kinematics(model, *this);
  update_kinematics(model, *this);
}

double dof_value(const Model& model, const Dof& dof, const State& state) {
  double sum = 0.0;
  for (const DofTerm& term : dof.terms) {
    if (term.kind == DofTerm::Kind::Constant) {
      sum += term.constant;
    } else {
      sum += model.functions[term.function].curve.value(state.q[term.coordinate]);
    }
  }
  return sum;
}

RigidTransform joint_transform(const Model& model, const Joint& joint, const State& state) {
  RigidTransform t;
  for (JointStep step : joint.order) {
    if (step == JointStep::Translation) {
      const Eigen::Vector3d offset(dof_value(model, joint.dofs[kTx], state),
                                   dof_value(model, joint.dofs[kTy], state),
                                   dof_value(model, joint.dofs[kTz], state));
      t.translation += t.rotation * offset;  // along the axes as they stand now
    } else {
      const int axis = static_cast<int>(step) - static_cast<int>(JointStep::Rotation1);
      const double angle = dof_value(model, joint.dofs[kR1 + axis], state);
      // Post-multiplying makes the rotation body-fixed: about the axis as already
      // turned by the earlier steps.
      t.rotation = t.rotation * Eigen::AngleAxisd(angle, joint.axes[axis]).toRotationMatrix();
    }
  }
  return t;
}

void plan_kinematics(const Model& model, State& state) {
  const int segment_count = static_cast<int>(model.segments.size());
  state.walk.clear();
  state.segment_to_root.assign(segment_count, RigidTransform{});
  state.root_segment = 0;
  if (segment_count == 0) return;

  std::vector<bool> placed(segment_count, false);
  std::vector<bool> used(model.joints.size(), false);
  placed[state.root_segment] = true;
  // Breadth-first from the root: repeat until no joint adds a segment.
  for (bool grew = true; grew;) {
    grew = false;
    for (int j = 0; j < static_cast<int>(model.joints.size()); ++j) {
      if (used[j]) continue;
      const Joint& joint = model.joints[j];
      const bool parent_placed = placed[joint.parent];
      const bool child_placed = placed[joint.child];
      if (parent_placed && child_placed) {
        throw std::invalid_argument("joint " + joint.name +
                                    " closes a loop: both its segments are already connected");
      }
      if (!parent_placed && !child_placed) continue;
      const bool reversed = child_placed;
      const int from = reversed ? joint.child : joint.parent;
      const int to = reversed ? joint.parent : joint.child;
      state.walk.push_back({j, reversed, from, to});
      placed[to] = true;
      used[j] = true;
      grew = true;
    }
  }
  for (int s = 0; s < segment_count; ++s) {
    if (!placed[s]) {
      throw std::invalid_argument("segment " + model.segments[s].name +
                                  " is not connected to " +
                                  model.segments[state.root_segment].name + " by any joint");
    }
  }
}

void update_kinematics(const Model& model, State& state) {
  for (std::size_t i = 0; i < state.q.size(); ++i) {
    state.q[i] = model.coordinates[i].clamp(state.q[i]);
  }
  state.segment_to_root[state.root_segment] = RigidTransform{};
  for (const KinematicStep& step : state.walk) {
    const RigidTransform parent_to_child = joint_transform(model, model.joints[step.joint], state);
    const RigidTransform& from = state.segment_to_root[step.from_segment];
    state.segment_to_root[step.to_segment] =
        step.reversed ? from * parent_to_child.inverse() : from * parent_to_child;
  }
}

}  // namespace reconsim
