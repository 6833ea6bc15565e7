#include "reconsim/geometry/SegmentLandmarks.h"

#include <stdexcept>

#include "reconsim/model/Kinematics.h"
#include "reconsim/model/State.h"

namespace reconsim {

Eigen::Vector3d SegmentLandmarks::point(const std::string& muscle, int n) const {
  for (const AttachmentPoint& a : attachments) {
    if (a.muscle == muscle && a.index_on_segment == n) return a.position;
  }
  throw std::invalid_argument("the model has no point " + std::to_string(n + 1) + " of muscle '" +
                              muscle + "' on segment '" + segment +
                              "', which the surrogate bone shapes are placed from");
}

Eigen::Vector3d SegmentLandmarks::last_point(const std::string& muscle) const {
  const AttachmentPoint* last = nullptr;
  for (const AttachmentPoint& a : attachments) {
    if (a.muscle == muscle) last = &a;
  }
  if (last == nullptr) return point(muscle, 0);  // throws with the message
  return last->position;
}

Eigen::Vector3d SegmentLandmarks::mean_of(const std::vector<std::string>& muscles) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const std::string& muscle : muscles) sum += point(muscle, 0);
  return sum / static_cast<double>(muscles.size());
}

const JointCentre& SegmentLandmarks::joint_with(const std::string& other_segment) const {
  for (const JointCentre& j : joints) {
    if (j.other_segment == other_segment) return j;
  }
  throw std::invalid_argument("the model has no joint between segments '" + segment + "' and '" +
                              other_segment + "', which the surrogate bone shapes are placed from");
}

SegmentLandmarks segment_landmarks(const Model& model, const std::string& segment) {
  const int index = model.find_segment(segment);
  if (index < 0) {
    throw std::invalid_argument("the model has no segment '" + segment +
                                "', needed for its surrogate bones");
  }
  SegmentLandmarks landmarks;
  landmarks.segment = segment;
  const State state(model);  // the default pose
  for (const Joint& joint : model.joints) {
    if (joint.parent < 0 || joint.child < 0 || joint.parent >= int(model.segments.size()) ||
        joint.child >= int(model.segments.size())) {
      continue;
    }
    if (joint.parent != index && joint.child != index) continue;
    const RigidTransform child_in_parent = joint_transform(model, joint, state);
    // The axis of the first rotation in `order`, which SIMM expresses in the parent's frame as
    // it stands after the translation: for the parent it is the axis as given; for the child it
    // is that axis seen from the child's frame.
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    for (JointStep step : joint.order) {
      if (step == JointStep::Translation) continue;
      axis = joint.axes[static_cast<int>(step) - static_cast<int>(JointStep::Rotation1)];
      break;
    }
    JointCentre centre;
    centre.joint = joint.name;
    if (joint.parent == index) {
      centre.other_segment = model.segments[joint.child].name;
      centre.position = child_in_parent.translation;
      centre.other_origin = child_in_parent.translation;
      centre.first_rotation_axis = axis;
    } else {
      const RigidTransform parent_in_child = child_in_parent.inverse();
      centre.other_segment = model.segments[joint.parent].name;
      centre.position = Eigen::Vector3d::Zero();
      centre.other_origin = parent_in_child.translation;
      centre.first_rotation_axis = parent_in_child.rotation * axis;
    }
    landmarks.joints.push_back(centre);
  }
  for (const Muscle& muscle : model.muscles) {
    int n = 0;
    for (const PathPoint& p : muscle.points) {
      if (p.segment != index) continue;
      landmarks.attachments.push_back(
          AttachmentPoint{muscle.name, n++, p.position, !p.ranges.empty()});
    }
  }
  return landmarks;
}

}  // namespace reconsim
