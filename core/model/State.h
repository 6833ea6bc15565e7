// What changes with the pose: coordinate values and the caches computed from them.
// One Model can be evaluated for many States at once (one per thread).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace reconsim {

class Model;

// A rigid transform: x_outer = rotation * x_inner + translation.
struct RigidTransform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Eigen::Vector3d apply(const Eigen::Vector3d& x) const { return rotation * x + translation; }
  RigidTransform operator*(const RigidTransform& inner) const {
    return {rotation * inner.rotation, rotation * inner.translation + translation};
  }
  RigidTransform inverse() const {
    Eigen::Matrix3d rt = rotation.transpose();
    return {rt, -(rt * translation)};
  }
};

// How the joints are walked from the root segment: computed once per model
// topology, so that a pose update allocates nothing.
struct KinematicStep {
  int joint = -1;
  bool reversed = false;  // the joint is listed (child, parent) relative to the walk
  int from_segment = -1;  // already placed
  int to_segment = -1;    // placed by this step
};

class State {
 public:
  State() = default;
  explicit State(const Model& model);  // coordinates at their default values

  std::vector<double> q;  // coordinate values, SI (radians or metres)

  // Caches, valid after update_kinematics().
  std::vector<RigidTransform> segment_to_root;  // one per segment
  std::vector<KinematicStep> walk;              // joint order from the root
  int root_segment = 0;
};

}  // namespace reconsim
