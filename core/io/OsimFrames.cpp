#include "reconsim/io/OsimFrames.h"

#include <Eigen/Geometry>
#include <cmath>

namespace reconsim::osim {

Eigen::Matrix3d body_fixed_xyz(const Eigen::Vector3d& angles) {
  return (Eigen::AngleAxisd(angles.x(), Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(angles.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(angles.z(), Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

RigidTransform frame_transform(const Eigen::Vector3d& translation,
                               const Eigen::Vector3d& orientation) {
  return {body_fixed_xyz(orientation), translation};
}

Eigen::Vector3d xyz_angles(const Eigen::Matrix3d& r) {
  // R = Rx(a) Ry(b) Rz(c): R(0,2) = sin b, R(1,2) = -sin a cos b, R(2,2) = cos a cos b,
  // R(0,1) = -cos b sin c, R(0,0) = cos b cos c.
  const double sb = std::max(-1.0, std::min(1.0, r(0, 2)));
  const double b = std::asin(sb);
  if (std::abs(sb) < 1.0 - 1e-12) {
    return {std::atan2(-r(1, 2), r(2, 2)), b, std::atan2(-r(0, 1), r(0, 0))};
  }
  // Gimbal lock: only a +- c is defined; take c = 0.
  return {std::atan2(r(2, 1), r(1, 1)), b, 0.0};
}

void set_constant_joint(Joint& joint, const Eigen::Vector3d& translation,
                        const Eigen::Vector3d& orientation) {
  joint.order = {JointStep::Translation, JointStep::Rotation1, JointStep::Rotation2,
                 JointStep::Rotation3};
  joint.axes = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  for (int i = 0; i < 3; ++i) {
    joint.dofs[kTx + i].terms = {DofTerm::make_constant(translation[i])};
    joint.dofs[kR1 + i].terms = {DofTerm::make_constant(orientation[i])};
  }
}

void set_inverse_constant_joint(Joint& joint, const Eigen::Vector3d& translation,
                                const Eigen::Vector3d& orientation) {
  // (T(t) Rx(a) Ry(b) Rz(c))^-1 = Rz(-c) Ry(-b) Rx(-a) T(-t).
  joint.order = {JointStep::Rotation1, JointStep::Rotation2, JointStep::Rotation3,
                 JointStep::Translation};
  joint.axes = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
  for (int i = 0; i < 3; ++i) {
    joint.dofs[kTx + i].terms = {DofTerm::make_constant(-translation[i])};
    joint.dofs[kR1 + i].terms = {DofTerm::make_constant(-orientation[2 - i])};
  }
}

}  // namespace reconsim::osim
