// The osteotomy on the shipped model: which side of the plane
// moves, the joint that holds the repositioning, what it does to the muscles, undo,
// save and load, and the rejection of bad input.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <stdexcept>

#include "reconsim/io/ModelReader.h"
#include "reconsim/io/ModelWriter.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/model/Kinematics.h"
#include "reconsim/model/Units.h"
#include "reconsim/surgery/Osteotomy.h"
#include "surgery/SurgeryFixture.h"

namespace reconsim {
namespace {

using test::model_differences;
using test::shipped_model;

// A plane through the femoral shaft 0.3 m below the hip center (the femur's origin),
// its normal along the shaft: the knee (about 0.4 m down) is below it.
Osteotomy femoral_cut() {
  Osteotomy o;
  o.segment = "femur";
  o.point = {0.0, -0.3, 0.0};
  o.normal = {0.0, 1.0, 0.0};
  return o;
}

// A cut through the pelvis above the acetabulum (the hip center is at y = -0.0661).
Osteotomy pelvic_cut() {
  Osteotomy o;
  o.segment = "pelvis";
  o.point = {-0.07, -0.03, 0.08};
  o.normal = {0.1, 1.0, 0.05};
  return o;
}

int segment(const Model& model, const char* name) {
  const int s = model.find_segment(name);
  EXPECT_GE(s, 0) << name;
  return s;
}

// Segment b's frame in segment a's frame.
RigidTransform relative(const State& state, int a, int b) {
  return state.segment_to_root[a].inverse() * state.segment_to_root[b];
}

Eigen::Matrix3d rotation_of(const Osteotomy& o) {
  return Eigen::AngleAxisd(o.angle, o.axis.normalized()).toRotationMatrix();
}

// x_segment = R (x_fragment - pivot) + pivot + translation.
Eigen::Vector3d repositioned(const Osteotomy& o, const Eigen::Vector3d& x) {
  return rotation_of(o) * (x - o.pivot) + o.pivot + o.translation;
}

void random_pose(const Model& model, std::mt19937& rng, State& state) {
  for (std::size_t c = 0; c < model.coordinates.size(); ++c) {
    const Coordinate& coordinate = model.coordinates[c];
    state.q[c] =
        std::uniform_real_distribution<double>(coordinate.range_min, coordinate.range_max)(rng);
  }
}

bool same(double a, double b) {
  return a == b || std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b));
}

TEST(Osteotomy, AFemoralCutMovesTheKneeAndTheDistalFemursPointsOnly) {
  SurgerySession session(shipped_model());
  session.apply(femoral_cut());
  const Model& before = shipped_model();
  const Model& after = session.model();
  const int femur = segment(after, "femur");
  ASSERT_EQ(after.segments.size(), before.segments.size() + 1);
  ASSERT_EQ(after.joints.size(), before.joints.size() + 1);
  const int fragment = static_cast<int>(before.segments.size());  // appended
  EXPECT_EQ(after.segments[fragment].name, "femur_distal");
  EXPECT_TRUE(after.segments[fragment].bone_files.empty());
  const Joint& cut = after.joints.back();
  EXPECT_EQ(cut.name, "femur_distal_osteotomy");
  EXPECT_EQ(cut.parent, femur);
  EXPECT_EQ(cut.child, fragment);
  for (std::size_t j = 0; j < before.joints.size(); ++j) {  // existing indices unchanged
    EXPECT_EQ(after.joints[j].name, before.joints[j].name);
  }
  EXPECT_EQ(after.joints[after.find_joint("knee")].parent, fragment);
  EXPECT_EQ(after.joints[after.find_joint("hip")].child, femur);

  // Every femoral point below the plane goes with the fragment, at the same numbers;
  // the others stay where they were.
  int moved = 0;
  int stayed = 0;
  for (std::size_t m = 0; m < before.muscles.size(); ++m) {
    for (std::size_t i = 0; i < before.muscles[m].points.size(); ++i) {
      const PathPoint& old_point = before.muscles[m].points[i];
      const PathPoint& new_point = after.muscles[m].points[i];
      EXPECT_EQ(new_point.position, old_point.position);
      const bool below = old_point.segment == femur && old_point.position.y() < -0.3;
      EXPECT_EQ(new_point.segment, below ? fragment : old_point.segment)
          << before.muscles[m].name << " point " << i + 1;
      (below ? moved : stayed) += old_point.segment == femur;
    }
  }
  EXPECT_GT(moved, 10);
  EXPECT_GT(stayed, 20);
  // The gastrocnemius origins go, and the vasti's distal points, not their origins.
  for (const char* name : {"MEDGAS", "LATGAS"}) {
    const Muscle& muscle = after.muscles[after.find_muscle(name)];
    EXPECT_EQ(muscle.points.front().segment, fragment) << name;
  }
  for (const char* name : {"VASMED", "VASINT", "VASLAT"}) {
    const Muscle& muscle = after.muscles[after.find_muscle(name)];
    EXPECT_EQ(muscle.points.front().segment, femur) << name;
    const bool some_moved = std::any_of(muscle.points.begin(), muscle.points.end(),
                                        [&](const PathPoint& p) { return p.segment == fragment; });
    EXPECT_TRUE(some_moved) << name;
  }
  EXPECT_EQ(after.muscles[after.find_muscle("GMED1")].points.back().segment, femur);
}

TEST(Osteotomy, TheFragmentAndTheKneeMoveByExactlyTheAppliedTransform) {
  Osteotomy o = femoral_cut();
  o.translation = {0.004, -0.01, 0.003};
  o.axis = {0.1, 1.0, -0.05};
  o.angle = degrees_to_radians(20.0);
  o.pivot = {0.01, -0.3, 0.005};
  SurgerySession session(shipped_model());
  session.apply(o);
  const Model& before = shipped_model();
  const Model& after = session.model();
  const int femur = segment(after, "femur");
  const int fragment = segment(after, "femur_distal");
  const int tibia = segment(after, "tibia");
  std::mt19937 rng(8);
  State old_state(before);
  State new_state(after);
  for (int pose = 0; pose < 20; ++pose) {
    random_pose(before, rng, old_state);
    new_state.q = old_state.q;
    update_kinematics(before, old_state);
    update_kinematics(after, new_state);
    const RigidTransform move = relative(new_state, femur, fragment);
    EXPECT_LE((move.rotation - rotation_of(o)).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LE((move.translation - repositioned(o, Eigen::Vector3d::Zero())).norm(), 1e-12);
    const RigidTransform knee_before = relative(old_state, femur, tibia);
    const RigidTransform knee_after = relative(new_state, femur, tibia);
    EXPECT_LE((knee_after.translation - repositioned(o, knee_before.translation)).norm(), 1e-12);
    EXPECT_LE((knee_after.rotation - rotation_of(o) * knee_before.rotation).cwiseAbs().maxCoeff(),
              1e-12);
    // The hip, on the fixed side, did not move.
    const int pelvis = segment(after, "pelvis");
    EXPECT_LE((relative(new_state, pelvis, femur).translation -
               relative(old_state, pelvis, femur).translation)
                  .norm(),
              1e-15);
  }
}

TEST(Osteotomy, TheIdentityChangesNoLengthMomentArmOrForceAnywhere) {
  Osteotomy proximal = femoral_cut();
  proximal.moving = Osteotomy::Moving::Proximal;
  Osteotomy pelvis = pelvic_cut();
  for (const Osteotomy& o : {femoral_cut(), proximal, pelvis}) {
    SurgerySession session(shipped_model());
    session.apply(o);
    const Model& before = shipped_model();
    const Model& after = session.model();
    ASSERT_EQ(after.muscles.size(), before.muscles.size());
    std::mt19937 rng(1990);
    State old_state(before);
    State new_state(after);
    int compared = 0;
    for (int pose = 0; pose < 100; ++pose) {
      random_pose(before, rng, old_state);
      new_state.q = old_state.q;
      evaluate_pose(before, old_state);
      evaluate_pose(after, new_state);
      for (std::size_t m = 0; m < before.muscles.size(); ++m) {
        const MuscleTendonEquilibrium& a = old_state.muscles[m];
        const MuscleTendonEquilibrium& b = new_state.muscles[m];
        ASSERT_TRUE(same(a.muscle_tendon_length, b.muscle_tendon_length))
            << o.segment << " " << before.muscles[m].name << " pose " << pose;
        ASSERT_TRUE(same(a.fiber_length, b.fiber_length)) << before.muscles[m].name;
        ASSERT_TRUE(same(a.tendon_force, b.tendon_force)) << before.muscles[m].name;
        for (std::size_t c = 0; c < before.coordinates.size(); ++c) {
          ASSERT_TRUE(same(old_state.moment_arm(static_cast<int>(m), static_cast<int>(c)),
                           new_state.moment_arm(static_cast<int>(m), static_cast<int>(c))))
              << before.muscles[m].name << " about " << before.coordinates[c].name;
          ++compared;
        }
      }
    }
    EXPECT_EQ(compared, 100 * static_cast<int>(before.muscles.size() * before.coordinates.size()));
  }
}

TEST(Osteotomy, TranslatingTheFragmentAlongAMusclesLineChangesItsLengthByThatDistance) {
  // The inferior adductor magnus runs from the pelvis to a femoral insertion below
  // the plane: its only point that moves, and the end of its path.
  const Model& before = shipped_model();
  const int amag = before.find_muscle("AMAG3");
  ASSERT_GE(amag, 0);
  const Muscle& muscle = before.muscles[amag];
  const int femur = segment(before, "femur");
  ASSERT_EQ(muscle.points.size(), 2u);
  ASSERT_NE(muscle.points[0].segment, femur);
  ASSERT_EQ(muscle.points[1].segment, femur);
  State state(before);
  evaluate_pose(before, state);
  const double length = state.muscles[amag].muscle_tendon_length;
  const Eigen::Vector3d origin = state.segment_to_root[femur].inverse().apply(
      state.segment_to_root[muscle.points[0].segment].apply(muscle.points[0].position));
  const Eigen::Vector3d line = (muscle.points[1].position - origin).normalized();
  for (double d : {0.012, -0.02}) {
    Osteotomy o = femoral_cut();
    o.translation = d * line;
    SurgerySession session(before);
    session.apply(o);
    const Model& after = session.model();
    EXPECT_EQ(after.muscles[amag].points[1].segment, segment(after, "femur_distal"));
    EXPECT_EQ(after.muscles[amag].points[0].segment, muscle.points[0].segment);
    State moved(after);
    evaluate_pose(after, moved);
    EXPECT_NEAR(moved.muscles[amag].muscle_tendon_length - length, d, 1e-9);
  }
}

TEST(Osteotomy, APelvicCutAboveTheHipMovesTheHipCenterByTheAppliedTransform) {
  Osteotomy o = pelvic_cut();
  o.moving = Osteotomy::Moving::Distal;
  o.translation = {0.01, -0.005, 0.015};
  o.axis = {1.0, 0.0, 0.2};
  o.angle = degrees_to_radians(15.0);
  o.pivot = o.point;
  o.new_segment = "pelvis_fragment";
  o.new_joint = "chiari";
  SurgerySession session(shipped_model());
  session.apply(o);
  const Model& before = shipped_model();
  const Model& after = session.model();
  const int pelvis = segment(after, "pelvis");
  const int femur = segment(after, "femur");
  const int fragment = segment(after, "pelvis_fragment");
  EXPECT_EQ(after.joints[after.find_joint("hip")].parent, fragment);
  EXPECT_EQ(after.joints[after.find_joint("chiari")].child, fragment);
  std::mt19937 rng(6);
  State old_state(before);
  State new_state(after);
  for (int pose = 0; pose < 10; ++pose) {
    if (pose > 0) random_pose(before, rng, old_state);
    new_state.q = old_state.q;
    update_kinematics(before, old_state);
    update_kinematics(after, new_state);
    const Eigen::Vector3d hip_before = relative(old_state, pelvis, femur).translation;
    const Eigen::Vector3d hip_after = relative(new_state, pelvis, femur).translation;
    EXPECT_LE((hip_after - repositioned(o, hip_before)).norm(), 1e-12);
    EXPECT_GT((hip_after - hip_before).norm(), 0.01);
    const RigidTransform move = relative(new_state, pelvis, fragment);
    EXPECT_LE((move.rotation - rotation_of(o)).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LE((move.translation - repositioned(o, Eigen::Vector3d::Zero())).norm(), 1e-12);
  }
}

TEST(Osteotomy, AJointListedAgainstTheWalkFromTheRootMovesWithItsSide) {
  // The hip listed (femur, pelvis): the walk from the pelvis takes it reversed, and
  // its origin in the femur's frame is its translation (where the pelvis's origin
  // sits), above the cut. Moving the proximal fragment carries it.
  Model reversed = shipped_model();
  Joint& hip = reversed.joints[reversed.find_joint("hip")];
  std::swap(hip.parent, hip.child);
  Osteotomy o = femoral_cut();
  o.moving = Osteotomy::Moving::Proximal;
  o.translation = {0.002, 0.004, -0.003};
  o.axis = {0.0, 1.0, 0.1};
  o.angle = degrees_to_radians(-25.0);
  o.pivot = {0.0, -0.3, 0.01};
  SurgerySession session(reversed);
  session.apply(o);
  const Model& after = session.model();
  const int femur = segment(after, "femur");
  const int pelvis = segment(after, "pelvis");
  const int fragment = segment(after, "femur_proximal");
  EXPECT_EQ(after.joints[after.find_joint("hip")].parent, fragment);
  EXPECT_EQ(after.joints[after.find_joint("knee")].parent, femur);
  std::mt19937 rng(3);
  State old_state(reversed);
  State new_state(after);
  for (int pose = 0; pose < 10; ++pose) {
    random_pose(reversed, rng, old_state);
    new_state.q = old_state.q;
    update_kinematics(reversed, old_state);
    update_kinematics(after, new_state);
    // The pelvis hangs on the fragment: in the femur's frame it moved by the transform.
    const RigidTransform pelvis_before = relative(old_state, femur, pelvis);
    const RigidTransform pelvis_after = relative(new_state, femur, pelvis);
    EXPECT_LE((pelvis_after.translation - repositioned(o, pelvis_before.translation)).norm(),
              1e-12);
    EXPECT_LE(
        (pelvis_after.rotation - rotation_of(o) * pelvis_before.rotation).cwiseAbs().maxCoeff(),
        1e-12);
  }
}

TEST(Osteotomy, UndoRestoresTheModelExactlyAndRedoAppliesItAgain) {
  Osteotomy o = pelvic_cut();
  o.translation = {0.01, 0.0, 0.0};
  o.angle = degrees_to_radians(-12.5);
  o.axis = {0.0, 0.0, 1.0};
  SurgerySession session(shipped_model());
  session.apply(ChangeTendonLength{"SOL", 0.01});
  const Model edited = session.model();
  session.apply(o);
  EXPECT_EQ(part_changed_by(edited, o).kind, ModelPart::Kind::Model);
  const Model cut = session.model();
  EXPECT_FALSE(model_differences(cut, edited).empty());
  session.undo();
  EXPECT_EQ(model_differences(session.model(), edited), std::vector<std::string>{});
  session.redo();
  EXPECT_EQ(model_differences(session.model(), cut), std::vector<std::string>{});
  // A second cut of the same segment needs its own names; with them it applies.
  EXPECT_THROW(session.apply(o), std::invalid_argument);
  o.new_segment = "pelvis_second";
  session.apply(o);
  EXPECT_EQ(session.model().joints.back().name, "pelvis_second_osteotomy");
  session.undo();
  session.undo();
  session.undo();
  EXPECT_EQ(model_differences(session.model(), shipped_model()), std::vector<std::string>{});
  // A state planned for the cut model is planned again for the restored one.
  State state(cut);
  replan_kinematics(session.model(), state);
  EXPECT_EQ(state.walk.size(), shipped_model().joints.size());
  EXPECT_EQ(state.segment_to_root.size(), shipped_model().segments.size());
  evaluate_pose(session.model(), state);
}

TEST(Osteotomy, TheProcedureLineReplaysTheCut) {
  Osteotomy o = femoral_cut();
  o.moving = Osteotomy::Moving::Proximal;
  o.translation = {0.001, 0.0, -0.002};
  o.angle = degrees_to_radians(20.0);
  o.pivot = {0.0, -0.3, 0.0};
  o.new_joint = "derotation";
  SurgerySession session(shipped_model());
  session.apply(o);
  EXPECT_EQ(to_lua(session.model(), o),
            "m:osteotomy{segment = \"femur\", point = {0, -0.3, 0}, normal = {0, 1, 0}, "
            "moving = \"proximal\", translate = {0.001, 0, -0.002}, rotate = {axis = {0, 1, 0}, "
            "angle = 20, pivot = {0, -0.3, 0}}, joint = \"derotation\"}");
  const Model& after = session.model();
  const int fragment = segment(after, "femur_proximal");
  EXPECT_EQ(after.joints[after.find_joint("hip")].child, fragment);
  EXPECT_EQ(after.joints[after.find_joint("knee")].parent, segment(after, "femur"));
  EXPECT_EQ(after.muscles[after.find_muscle("GMED1")].points.back().segment, fragment);
}

TEST(Osteotomy, SaveAndLoadKeepTheCut) {
  Osteotomy o = femoral_cut();
  o.translation = {0.003, 0.0, 0.0};
  o.axis = {0.0, 1.0, 0.0};
  o.angle = degrees_to_radians(20.0);
  o.pivot = {0.0, -0.3, 0.0};
  SurgerySession session(shipped_model());
  session.apply(o);
  const Model& cut = session.model();
  const std::filesystem::path folder =
      std::filesystem::path(::testing::TempDir()) / "reconsim_osteotomy_save";
  std::filesystem::remove_all(folder);
  const SavedFiles files = save_model(cut, folder.string(), "cut", true);
  const Model read = load_model(files.joint_file).model;
  CompareOptions exact;
  exact.compare_bone_files = true;
  // Saved fragments are read back as bone files, not made bones (test_osteotomy_bones).
  exact.compare_made_bones = false;
  EXPECT_EQ(compare_models(cut, read, exact), std::vector<std::string>{});
  std::mt19937 rng(44);
  State a(cut);
  State b(read);
  for (int pose = 0; pose < 10; ++pose) {
    random_pose(cut, rng, a);
    b.q = a.q;
    evaluate_pose(cut, a);
    evaluate_pose(read, b);
    for (std::size_t m = 0; m < cut.muscles.size(); ++m) {
      EXPECT_TRUE(same(a.muscles[m].muscle_tendon_length, b.muscles[m].muscle_tendon_length))
          << cut.muscles[m].name;
    }
  }
  std::filesystem::remove_all(folder);
}

// The operation is rejected with `message` (a part of it) and the model is unchanged.
void expect_rejected(const Osteotomy& o, const std::string& message) {
  SurgerySession session(shipped_model());
  try {
    session.apply(o);
    ADD_FAILURE() << "accepted; expected: " << message;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos)
        << "got: " << e.what() << "\nexpected: " << message;
  }
  EXPECT_EQ(model_differences(session.model(), shipped_model()), std::vector<std::string>{});
}

TEST(Osteotomy, BadInputIsRejectedWithAClearMessage) {
  Osteotomy o = femoral_cut();
  o.segment = "humerus";
  expect_rejected(o, "unknown segment 'humerus'");

  o = femoral_cut();
  o.normal = Eigen::Vector3d::Zero();
  expect_rejected(o, "the cutting plane's normal must not be zero");
  o = femoral_cut();
  o.axis = Eigen::Vector3d::Zero();
  expect_rejected(o, "the osteotomy's rotation axis must not be zero");

  const double nan = std::nan("");
  o = femoral_cut();
  o.point.x() = nan;
  expect_rejected(o, "the osteotomy's plane point is not a finite point");
  o = femoral_cut();
  o.normal.y() = HUGE_VAL;
  expect_rejected(o, "the osteotomy's plane normal is not a finite point");
  o = femoral_cut();
  o.translation.z() = nan;
  expect_rejected(o, "the osteotomy's translation is not a finite point");
  o = femoral_cut();
  o.pivot.z() = -HUGE_VAL;
  expect_rejected(o, "the osteotomy's rotation pivot is not a finite point");
  o = femoral_cut();
  o.axis.x() = nan;
  expect_rejected(o, "the osteotomy's rotation axis is not a finite point");
  o = femoral_cut();
  o.angle = nan;
  expect_rejected(o, "the osteotomy's rotation angle is not a finite number");

  // Through the hip center (the femur's origin).
  o = femoral_cut();
  o.point = Eigen::Vector3d::Zero();
  expect_rejected(o, "joint hip lies on the cutting plane");
  // Below the knee: hip and knee on one side.
  o = femoral_cut();
  o.point = {0.0, -0.6, 0.0};
  expect_rejected(o,
                  "the cutting plane does not separate joint hip (toward the root) from "
                  "joint knee (away from it)");
  // Through the tibial shaft: the patella's joint above, the ankle below.
  o = femoral_cut();
  o.segment = "tibia";
  o.point = {0.0, -0.2, 0.0};
  expect_rejected(o,
                  "joints tp and ankle, which lead away from the root, lie on both sides of "
                  "the cutting plane of tibia");

  o = femoral_cut();
  o.new_segment = "tibia";
  expect_rejected(o, "the model already has a segment named 'tibia'");
  o = femoral_cut();
  o.new_joint = "knee";
  expect_rejected(o, "the model already has a joint named 'knee'");
  o = femoral_cut();
  o.new_segment = "distal femur";
  expect_rejected(o, "the new segment's name 'distal femur' must not contain spaces");
  o = femoral_cut();
  o.new_joint = "a\tb";
  expect_rejected(o, "the new joint's name 'a\tb' must not contain spaces");
}

}  // namespace
}  // namespace reconsim
