#include "reconsim/surgery/Osteotomy.h"

#include <Eigen/Geometry>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <memory>
#include <set>
#include <stdexcept>

#include "reconsim/model/Kinematics.h"
#include "reconsim/model/MusclePath.h"
#include "reconsim/model/NameSuggestion.h"
#include "reconsim/model/MuscleTendon.h"
#include "reconsim/surgery/BoneCutter.h"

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
  if (plan.segment < 0) fail(unknown_name_message(model, ModelNameKind::Segment, op.segment));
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

namespace {

// "bones/r_femur" or "bones/r_femur.asc" -> "bones/r_femur_<fragment><suffix>.asc",
// with a number added if a segment or made bone has that name already. A bone named
// by an absolute path gets its fragment in bones/, beside the model, not beside the
// original: saving never writes into someone else's geometry folder.
std::string fragment_file_name(const Model& model, const std::string& bone,
                               const std::string& fragment, const std::string& suffix) {
  namespace fs = std::filesystem;
  const fs::path original(bone);
  const fs::path folder = original.is_absolute() ? fs::path("bones") : original.parent_path();
  std::set<std::string> taken;
  for (const Segment& segment : model.segments) {
    taken.insert(segment.bone_files.begin(), segment.bone_files.end());
  }
  for (const auto& made : model.made_bones) taken.insert(made.first);
  const std::string stem = original.stem().string() + "_" + fragment + suffix;
  std::string name = (folder / (stem + ".asc")).generic_string();
  for (int n = 2; taken.count(name); ++n) {
    name = (folder / (stem + "_" + std::to_string(n) + ".asc")).generic_string();
  }
  return name;
}

// Gives each fragment its part of the cut segment's bones: a bone the plane crosses
// becomes two made bones, one the plane misses keeps its file on its side.
void share_bones(Model& result, const OsteotomyPlan& plan, int fragment,
                 const SegmentBoneCut& cut) {
  const std::vector<std::string> bones = result.segments[plan.segment].bone_files;
  const std::vector<BoneMesh>& moving = plan.moving_side > 0 ? cut.above : cut.below;
  const std::vector<BoneMesh>& fixed = plan.moving_side > 0 ? cut.below : cut.above;
  const Segment original = result.segments[plan.segment];
  std::vector<std::string> fixed_files, moving_files;
  // A cut bone's fragments are cut from the scaled bone (the cutter scales it), so they
  // are not scaled again; a bone kept whole keeps its scale factors.
  std::vector<Eigen::Vector3d> fixed_scales, moving_scales;
  for (std::size_t i = 0; i < bones.size(); ++i) {
    const bool has_moving = i < moving.size() && !moving[i].polygons.empty();
    const bool has_fixed = i < fixed.size() && !fixed[i].polygons.empty();
    if (has_moving && has_fixed) {
      const std::string stays = fragment_file_name(result, bones[i], plan.new_segment, "_fixed");
      result.made_bones[stays] = std::make_shared<const BoneMesh>(fixed[i]);
      const std::string goes = fragment_file_name(result, bones[i], plan.new_segment, "");
      result.made_bones[goes] = std::make_shared<const BoneMesh>(moving[i]);
      fixed_files.push_back(stays);
      moving_files.push_back(goes);
      fixed_scales.push_back(Eigen::Vector3d::Ones());
      moving_scales.push_back(Eigen::Vector3d::Ones());
    } else if (has_moving) {
      moving_files.push_back(bones[i]);
      moving_scales.push_back(original.bone_scale(i));
    } else {
      fixed_files.push_back(bones[i]);
      fixed_scales.push_back(original.bone_scale(i));
    }
  }
  result.segments[plan.segment].bone_files = std::move(fixed_files);
  result.segments[fragment].bone_files = std::move(moving_files);
  result.segments[plan.segment].bone_scales.clear();
  result.segments[fragment].bone_scales.clear();
  if (original.has_bone_scales()) {
    result.segments[plan.segment].bone_scales = std::move(fixed_scales);
    result.segments[fragment].bone_scales = std::move(moving_scales);
  }
}

// Equilibrium fiber length, pennation and muscle-tendon length of every muscle at
// the model's default pose, fully activated.
std::vector<MuscleTendonEquilibrium> default_pose_equilibria(const Model& model) {
  State state(model);
  update_kinematics(model, state);
  std::vector<MuscleTendonEquilibrium> result;
  for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) {
    MuscleTendonParameters p = MuscleTendonParameters::of(model, m);
    p.activation = 1.0;
    result.push_back(solve_isometric(p, muscle_tendon_length(model, m, state)));
  }
  return result;
}

// Keeps each muscle's equilibrium fiber length at the default pose: the fiber, its
// pennation and so its force stay, so the tendon must keep its strain. With the
// tendon's length lT = lMT - lM cos(alpha) changing to lT' = lMT' - lM cos(alpha),
// the same strain needs lsT' = lsT lT' / lT.
void keep_fiber_lengths(Model& result, const Model& before) {
  const std::vector<MuscleTendonEquilibrium> pre = default_pose_equilibria(before);
  State state(result);
  update_kinematics(result, state);
  for (int m = 0; m < static_cast<int>(result.muscles.size()); ++m) {
    const double length_after = muscle_tendon_length(result, m, state);
    if (length_after == pre[m].muscle_tendon_length) continue;
    const double along_fibers = pre[m].fiber_length * std::cos(pre[m].pennation_angle);
    const double tendon_before = pre[m].muscle_tendon_length - along_fibers;
    const double tendon_after = length_after - along_fibers;
    if (!(tendon_before > 0.0) || !(tendon_after > 0.0)) {
      fail("cannot keep " + result.muscles[m].name +
           "'s fiber length: its tendon would have no length at the default pose");
    }
    const double slack = result.parameter(m, MuscleParameter::TendonSlackLength);
    result.muscles[m].parameter(MuscleParameter::TendonSlackLength) =
        slack * tendon_after / tendon_before;
  }
}

}  // namespace

void apply_osteotomy(Model& model, const Osteotomy& op, const OsteotomyPlan& plan,
                     const SegmentBoneCutter& bone_cutter) {
  Model result = model;  // nothing half done if anything throws
  const int fragment = static_cast<int>(result.segments.size());
  result.segments.push_back(Segment{plan.new_segment});
  for (int j : plan.moving_joints) {
    Joint& joint = result.joints[j];
    if (joint.parent == plan.segment) joint.parent = fragment;
    if (joint.child == plan.segment) joint.child = fragment;
  }
  const Eigen::Vector3d normal = op.normal.normalized();
  auto moves = [&](const Eigen::Vector3d& x) {
    return normal.dot(x - op.point) * plan.moving_side > 0.0;
  };
  for (Muscle& muscle : result.muscles) {
    for (PathPoint& point : muscle.points) {
      if (point.segment == plan.segment && moves(point.position)) point.segment = fragment;
    }
  }
  std::vector<Marker>& markers = result.segments[plan.segment].markers;
  for (auto it = markers.begin(); it != markers.end();) {
    if (moves(it->position)) {
      result.segments[fragment].markers.push_back(*it);
      it = markers.erase(it);
    } else {
      ++it;
    }
  }
  // A wrap surface goes with the fragment that holds its centre (the origin of its
  // frame), as a bone's landmark would; its numbers stay, as the points' do.
  for (WrapObject& object : result.wrap_objects) {
    if (object.segment == plan.segment && moves(object.translation)) object.segment = fragment;
  }
  result.joints.push_back(osteotomy_joint(op, plan.new_joint, plan.segment, fragment));
  if (op.cut_bones && bone_cutter && !model.segments[plan.segment].bone_files.empty()) {
    if (const std::optional<SegmentBoneCut> cut =
            bone_cutter(model, plan.segment, op.point, op.normal)) {
      share_bones(result, plan, fragment, *cut);
    }
  }
  if (op.keep_fiber_lengths) keep_fiber_lengths(result, model);
  model = std::move(result);
}

}  // namespace reconsim
