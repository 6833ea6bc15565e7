#include "reconsim/model/Kinematics.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <stdexcept>

namespace reconsim {

State::State(const Model& model) {
  q.reserve(model.coordinates.size());
  for (const Coordinate& c : model.coordinates) q.push_back(c.default_value);
  plan_kinematics(model, *this);
  update_kinematics(model, *this);
  segment_twists.assign(model.segments.size() * model.coordinates.size(), Twist{});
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

namespace {

// joint_transform(), leaving the transform after each step in `frames`.
RigidTransform joint_transform_by_steps(const Model& model, const Joint& joint, const State& state,
                                        JointStepFrames& frames) {
  RigidTransform t;
  int k = 0;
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
    frames.after[k++] = t;
  }
  return t;
}

}  // namespace

RigidTransform joint_transform(const Model& model, const Joint& joint, const State& state) {
  JointStepFrames frames;
  return joint_transform_by_steps(model, joint, state, frames);
}

namespace {

// Maps a twist given in a frame placed by `t` (velocity field at that frame's origin)
// to the outer frame: the adjoint of t.
Twist transform_twist(const RigidTransform& t, const Eigen::Vector3d& angular,
                      const Eigen::Vector3d& linear) {
  const Eigen::Vector3d w = t.rotation * angular;
  return {w, t.rotation * linear + t.translation.cross(w)};
}

// Adds, for each coordinate the joint depends on, the joint's partial velocity
// (child relative to parent, in the parent's frame at its origin) to `out`,
// mapped through `placed` and multiplied by `sign`. `frames` are the joint's
// transforms after each step at this pose (from update_kinematics).
void add_joint_twists(const Model& model, const Joint& joint, const JointStepFrames& frames,
                      const State& state, const RigidTransform& placed, double sign, Twist* out) {
  const RigidTransform identity;
  for (int k = 0; k < 4; ++k) {
    const RigidTransform& prefix = k == 0 ? identity : frames.after[k - 1];  // steps before k
    const JointStep step = joint.order[k];
    if (step == JointStep::Translation) {
      for (int axis = 0; axis < 3; ++axis) {
        for (const DofTerm& term : joint.dofs[kTx + axis].terms) {
          if (term.kind != DofTerm::Kind::Function) continue;
          const double rate =
              model.functions[term.function].curve.derivative(state.q[term.coordinate]);
          const Eigen::Vector3d linear = prefix.rotation.col(axis) * (rate * sign);
          const Twist t = transform_twist(placed, Eigen::Vector3d::Zero(), linear);
          out[term.coordinate].angular += t.angular;
          out[term.coordinate].linear += t.linear;
        }
      }
    } else {
      const int axis = static_cast<int>(step) - static_cast<int>(JointStep::Rotation1);
      for (const DofTerm& term : joint.dofs[kR1 + axis].terms) {
        if (term.kind != DofTerm::Kind::Function) continue;
        const double rate =
            model.functions[term.function].curve.derivative(state.q[term.coordinate]);
        // A rotation about the axis through the prefix's origin: the velocity field
        // at the parent's origin is omega x (0 - origin).
        const Eigen::Vector3d angular = prefix.rotation * joint.axes[axis] * (rate * sign);
        const Eigen::Vector3d linear = prefix.translation.cross(angular);
        const Twist t = transform_twist(placed, angular, linear);
        out[term.coordinate].angular += t.angular;
        out[term.coordinate].linear += t.linear;
      }
    }
  }
}

}  // namespace

void update_velocities(const Model& model, State& state) {
  const std::size_t n = state.q.size();
  state.segment_twists.resize(model.segments.size() * n);  // no-op once sized
  Twist* root = &state.segment_twists[state.root_segment * n];
  std::fill(root, root + n, Twist{});
  for (std::size_t w = 0; w < state.walk.size(); ++w) {
    const KinematicStep& step = state.walk[w];
    const JointStepFrames& frames = state.joint_frames[w];
    const Twist* from = &state.segment_twists[step.from_segment * n];
    Twist* to = &state.segment_twists[step.to_segment * n];
    std::copy(from, from + n, to);
    const Joint& joint = model.joints[step.joint];
    if (step.reversed) {
      // to = from * J^-1: the joint's motion, inverted, as seen from the joint's
      // parent frame, which is the segment being placed.
      add_joint_twists(model, joint, frames, state, state.segment_to_root[step.to_segment], -1.0,
                       to);
    } else {
      add_joint_twists(model, joint, frames, state, state.segment_to_root[step.from_segment], 1.0,
                       to);
    }
  }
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
  // The coordinates each joint depends on, and the joints between each segment and
  // the root, for coordinates_between().
  state.joints_to_root.clear();
  state.joint_coordinates.clear();
  if (model.joints.size() <= 64 && model.coordinates.size() <= 64) {
    state.joint_coordinates.assign(model.joints.size(), 0);
    for (std::size_t j = 0; j < model.joints.size(); ++j) {
      for (const Dof& dof : model.joints[j].dofs) {
        for (const DofTerm& term : dof.terms) {
          if (term.kind == DofTerm::Kind::Function) {
            state.joint_coordinates[j] |= std::uint64_t{1} << term.coordinate;
          }
        }
      }
    }
    state.joints_to_root.assign(segment_count, 0);
    for (const KinematicStep& step : state.walk) {
      state.joints_to_root[step.to_segment] =
          state.joints_to_root[step.from_segment] | (std::uint64_t{1} << step.joint);
    }
  }
  for (int s = 0; s < segment_count; ++s) {
    if (!placed[s]) {
      throw std::invalid_argument("segment " + model.segments[s].name + " is not connected to " +
                                  model.segments[state.root_segment].name + " by any joint");
    }
  }
}

void replan_kinematics(const Model& model, State& state) {
  const std::size_t kept = std::min(state.q.size(), model.coordinates.size());
  state.q.resize(model.coordinates.size());
  for (std::size_t i = kept; i < state.q.size(); ++i) {
    state.q[i] = model.coordinates[i].default_value;
  }
  plan_kinematics(model, state);
  state.joint_frames.clear();
  update_kinematics(model, state);
  state.segment_twists.assign(model.segments.size() * model.coordinates.size(), Twist{});
}

void update_kinematics(const Model& model, State& state) {
  for (std::size_t i = 0; i < state.q.size(); ++i) {
    state.q[i] = model.coordinates[i].clamp(state.q[i]);
  }
  state.segment_to_root[state.root_segment] = RigidTransform{};
  state.joint_frames.resize(state.walk.size());  // no-op once sized
  for (std::size_t w = 0; w < state.walk.size(); ++w) {
    const KinematicStep& step = state.walk[w];
    const RigidTransform parent_to_child =
        joint_transform_by_steps(model, model.joints[step.joint], state, state.joint_frames[w]);
    const RigidTransform& from = state.segment_to_root[step.from_segment];
    state.segment_to_root[step.to_segment] =
        step.reversed ? from * parent_to_child.inverse() : from * parent_to_child;
  }
}

}  // namespace reconsim
