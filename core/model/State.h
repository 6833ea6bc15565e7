// What changes with the pose: coordinate values and the caches computed from them.
// One Model can be evaluated for many States at once (one per thread).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "reconsim/model/MuscleTendon.h"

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

// How a segment's frame moves per unit rate of one coordinate, in the root frame:
// `angular` is its angular velocity and `linear` the velocity of the root-frame
// point at the origin, so a point x of the segment (in root coordinates) moves
// with angular.cross(x) + linear. These are the partial velocities of section 3.2.4.
struct Twist {
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();

  Eigen::Vector3d velocity_of(const Eigen::Vector3d& x) const { return angular.cross(x) + linear; }
};

// How the joints are walked from the root segment: computed once per model
// topology, so that a pose update allocates nothing.
struct KinematicStep {
  int joint = -1;
  bool reversed = false;  // the joint is listed (child, parent) relative to the walk
  int from_segment = -1;  // already placed
  int to_segment = -1;    // placed by this step
};

// A joint's transform after each of its four steps (translation and the three
// rotations, in the joint's order): after[k] is the product of steps 0..k. The
// partial velocities need the frames between the steps, which the pose update
// has just computed; keeping them saves recomputing every rotation.
struct JointStepFrames {
  RigidTransform after[4];
};

class State {
 public:
  State() = default;
  explicit State(const Model& model);  // coordinates at their default values

  std::vector<double> q;  // coordinate values, SI (radians or metres)

  // Caches, valid after update_kinematics().
  std::vector<RigidTransform> segment_to_root;  // one per segment
  std::vector<KinematicStep> walk;              // joint order from the root
  std::vector<JointStepFrames> joint_frames;    // per step of the walk
  int root_segment = 0;
  // Which coordinates can change the length of a line between two segments: those
  // of the joints on the tree path between them (bit c for coordinate c). Empty
  // when the model has more than 64 joints or coordinates; then every coordinate is
  // taken. Planned with the walk.
  std::vector<std::uint64_t> joints_to_root;     // per segment, bit j for joint j
  std::vector<std::uint64_t> joint_coordinates;  // per joint, bit c for coordinate c
  std::uint64_t coordinates_between(int a, int b) const {
    if (joints_to_root.empty()) return ~std::uint64_t{0};
    std::uint64_t joints = joints_to_root[a] ^ joints_to_root[b];
    std::uint64_t coordinates = 0;
    for (; joints; joints &= joints - 1) {
      coordinates |= joint_coordinates[__builtin_ctzll(joints)];
    }
    return coordinates;
  }
  // Valid after update_velocities(): [segment * coordinate count + coordinate].
  std::vector<Twist> segment_twists;

  // Valid after evaluate_pose(): per muscle, its length and force equilibrium, and
  // its moment arms about every coordinate ([muscle * coordinate count + coordinate]).
  std::vector<MuscleTendonEquilibrium> muscles;
  std::vector<double> moment_arms;
  // Where each muscle's equilibrium solver starts, built for its parameters on the
  // first evaluation (and again after they change).
  std::vector<EquilibriumGuess> equilibrium_guesses;

  double moment_arm(int muscle, int coordinate) const {
    return moment_arms[static_cast<std::size_t>(muscle) * q.size() + coordinate];
  }
  const Twist& twist(int segment, int coordinate) const {
    return segment_twists[static_cast<std::size_t>(segment) * q.size() + coordinate];
  }
};

}  // namespace reconsim
