// OpenSim's frames (a PhysicalOffsetFrame's translation and orientation, 3.x's
// location_in_parent and orientation_in_parent) as rigid transforms, and as SIMM
// joints of constants. Internal to the .osim reader.
#pragma once

#include <Eigen/Core>

#include "reconsim/model/Joint.h"
#include "reconsim/model/State.h"

namespace reconsim::osim {

// OpenSim's orientation: body-fixed rotations about x, then y, then z (radians):
// R = Rx(a) Ry(b) Rz(c).
Eigen::Matrix3d body_fixed_xyz(const Eigen::Vector3d& angles);
// The frame placed by `translation` and `orientation` in its parent: x_parent = R x + t.
RigidTransform frame_transform(const Eigen::Vector3d& translation,
                               const Eigen::Vector3d& orientation);
// Angles (a, b, c) with body_fixed_xyz(angles) == R (to rounding; c = 0 at gimbal lock).
Eigen::Vector3d xyz_angles(const Eigen::Matrix3d& rotation);

// A joint of constants equal to frame_transform(translation, orientation): order
// `t r1 r2 r3`, axes x, y, z (exact: it applies the same rotations in the same order).
void set_constant_joint(Joint& joint, const Eigen::Vector3d& translation,
                        const Eigen::Vector3d& orientation);
// A joint of constants equal to frame_transform(translation, orientation).inverse():
// order `r1 r2 r3 t` with axes z, y, x turned by minus the angles, then the
// translation -t along the turned axes (exact, no decomposition).
void set_inverse_constant_joint(Joint& joint, const Eigen::Vector3d& translation,
                                const Eigen::Vector3d& orientation);

}  // namespace reconsim::osim
