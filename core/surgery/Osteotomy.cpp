#include "surgery/Osteotomy.h"

#include <Eigen/Geometry>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "model/Kinematics.h"

namespace reconsim {

namespace {

[[noreturn]] void fail(const std::string& message) {
  throw std::invalid_argument(message);
}

void check_finite(const Eigen::Vector3d& v, const std::string& what) {
  if (!v.allFinite()) fail("the osteotomy's " + what + " is not a finite point");
}

// A name the joint file can hold as one word, not yet used.
void check_new_name(const std::string& name, const char* kind, bool taken) {
  if (name.empty()) fail(std::string("the new ") + kind + "'s name must not be empty");
  for (char c : name) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      fail(std::string("the new ") + kind + "'s name '" + name + "' must not contain spaces");
    }
  }
  if (taken) fail(std::string("the model already has a ") + kind + " named '" + name + "'");
}

// The origin of the joint's child frame in the cut segment's frame (see the header).
Eigen::Vector3d joint_origin(const Model& model, const State& state, int joint, int segment) {
  const Joint& j = model.joints[joint];
  if (j.parent == segment) return joint_transform(model, j, state).translation;
  return Eigen::Vector3d::Zero();
}

}  // namespace

OsteotomyPlan plan_osteotomy(const Model& model, const Osteotomy& op) {
  OsteotomyPlan plan;
  plan.segment = model.find_segment(op.segment);
  if (plan.segment < 0) fail("unknown segment '" + op.segment + "'");
  check_finite(op.point, "plane point");
  check_finite(op.normal, "plane normal");
  check_finite(op.translation, "translation");
  check_finite(op.axis, "rotation axis");
  check_finite(op.pivot, "rotation pivot");
  if (!std::isfinite(op.angle)) fail("the osteotomy's rotation angle is not a finite number");
  if (!(op.normal.norm() > 0.0)) fail("the cutting plane's normal must not be zero");
  if (!(op.axis.norm() > 0.0)) fail("the osteotomy's rotation axis must not be zero");

  const bool distal = op.moving == Osteotomy::Moving::Distal;
  plan.new_segment =
      op.new_segment.empty() ? op.segment + (distal ? "_distal" : "_proximal") : op.new_segment;
  plan.new_joint = op.new_joint.empty() ? plan.new_segment + "_osteotomy" : op.new_joint;
  check_new_name(plan.new_segment, "segment", model.find_segment(plan.new_segment) >= 0);
  check_new_name(plan.new_joint, "joint", model.find_joint(plan.new_joint) >= 0);

  // Sides at the default pose, from the walk: which joints lead away from the root.
  const State state(model);
  const Eigen::Vector3d normal = op.normal.normalized();
  auto side_of = [&](int joint) {
    const double d = normal.dot(joint_origin(model, state, joint, plan.segment) - op.point);
    if (d == 0.0) fail("joint " + model.joints[joint].name + " lies on the cutting plane");
    return d > 0.0 ? 1.0 : -1.0;
  };
  int first_away = -1;
  int toward_root = -1;
  double away_side = 0.0;
  for (const KinematicStep& step : state.walk) {
    if (step.to_segment == plan.segment) toward_root = step.joint;
    if (step.from_segment != plan.segment) continue;
    const double side = side_of(step.joint);
    if (first_away < 0) {
      first_away = step.joint;
      away_side = side;
    } else if (side != away_side) {
      fail("joints " + model.joints[first_away].name + " and " + model.joints[step.joint].name +
           ", which lead away from the root, lie on both sides of the cutting plane of " +
           op.segment);
    }
  }
  double distal_side = 0.0;
  if (first_away >= 0) {
    distal_side = away_side;
    if (toward_root >= 0 && side_of(toward_root) == distal_side) {
      fail("the cutting plane does not separate joint " + model.joints[toward_root].name +
           " (toward the root) from joint " + model.joints[first_away].name + " (away from it)");
    }
  } else if (toward_root >= 0) {
    distal_side = -side_of(toward_root);
  } else {
    fail("segment " + op.segment + " has no joints: the sides of the cut are not defined");
  }
  plan.moving_side = distal ? distal_side : -distal_side;

  for (int j = 0; j < static_cast<int>(model.joints.size()); ++j) {
    const Joint& joint = model.joints[j];
    if (joint.parent != plan.segment && joint.child != plan.segment) continue;
    if (side_of(j) == plan.moving_side) plan.moving_joints.push_back(j);
  }
  return plan;
}

Joint osteotomy_joint(const Osteotomy& op, const std::string& name, int segment, int fragment) {
  Joint joint;
  joint.name = name;
  joint.parent = segment;
  joint.child = fragment;
  joint.order = {JointStep::Translation, JointStep::Rotation1, JointStep::Rotation2,
                 JointStep::Rotation3};
  joint.axes[0] = op.axis.normalized();
  // Kinematics builds the rotation the same way, so the joint gives exactly this R.
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(op.angle, joint.axes[0]).toRotationMatrix();
  const Eigen::Vector3d offset = op.pivot - rotation * op.pivot + op.translation;
  for (int axis = 0; axis < 3; ++axis) {
    joint.dofs[kTx + axis].terms = {DofTerm::make_constant(offset[axis])};
  }
  joint.dofs[kR1].terms = {DofTerm::make_constant(op.angle)};
  joint.dofs[kR2].terms = {DofTerm::make_constant(0.0)};
  joint.dofs[kR3].terms = {DofTerm::make_constant(0.0)};
  return joint;
}

void apply_osteotomy(Model& model, const Osteotomy& op, const OsteotomyPlan& plan) {
  Model result = model;  // nothing half done if anything throws
  const int fragment = static_cast<int>(result.segments.size());
  // No bone files yet: cutting the segment's meshes into the two fragments is a
  // separate part of the osteotomy tool (core/render).
  result.segments.push_back(Segment{plan.new_segment, {}});
  for (int j : plan.moving_joints) {
    Joint& joint = result.joints[j];
    if (joint.parent == plan.segment) joint.parent = fragment;
    if (joint.child == plan.segment) joint.child = fragment;
  }
  const Eigen::Vector3d normal = op.normal.normalized();
  for (Muscle& muscle : result.muscles) {
    for (PathPoint& point : muscle.points) {
      if (point.segment != plan.segment) continue;
      if (normal.dot(point.position - op.point) * plan.moving_side > 0.0) point.segment = fragment;
    }
  }
  result.joints.push_back(osteotomy_joint(op, plan.new_joint, plan.segment, fragment));
  model = std::move(result);
}

}  // namespace reconsim
