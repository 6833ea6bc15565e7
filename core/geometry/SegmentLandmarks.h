// What a model says about where a segment's bones are: the joint centres in the segment's
// frame and the muscle path points fixed to it. The surrogate bone shapes are built on these.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "reconsim/model/Model.h"

namespace reconsim {

struct AttachmentPoint {
  std::string muscle;
  int index_on_segment = 0;  // 0 for the muscle's first point on this segment, 1 for the next...
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  bool via = false;  // a via (wrapping) point with coordinate ranges
};

struct JointCentre {
  std::string joint;
  std::string other_segment;  // the segment at the other end of the joint
  // The joint's location in this segment's frame at the model's default pose: the child
  // segment's origin (SIMM places a child frame's origin at the joint).
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  // The other segment's origin in this segment's frame at the default pose (for a child, the
  // inverse of the joint's transform applied to the parent's origin).
  Eigen::Vector3d other_origin = Eigen::Vector3d::Zero();
  // The axis of the joint's first rotation (its main motion) in this segment's frame at the
  // default pose.
  Eigen::Vector3d first_rotation_axis = Eigen::Vector3d::UnitZ();
};

class SegmentLandmarks {
 public:
  std::string segment;
  std::vector<JointCentre> joints;
  std::vector<AttachmentPoint> attachments;

  // The n-th path point (0-based, in path order) of a muscle on this segment. Throws
  // std::invalid_argument naming the muscle and segment when the model has no such point,
  // because a surrogate shape cannot be placed without it.
  Eigen::Vector3d point(const std::string& muscle, int n = 0) const;
  // The last path point of a muscle on this segment (its insertion when the path ends here).
  Eigen::Vector3d last_point(const std::string& muscle) const;
  // The mean of the first points of the named muscles on this segment.
  Eigen::Vector3d mean_of(const std::vector<std::string>& muscles) const;
  // The joint with the named other segment. Throws std::invalid_argument.
  const JointCentre& joint_with(const std::string& other_segment) const;
};

// The landmarks of one segment of the model. Throws std::invalid_argument when the model has no
// segment of that name, or when its kinematics cannot be planned.
SegmentLandmarks segment_landmarks(const Model& model, const std::string& segment);

}  // namespace reconsim
