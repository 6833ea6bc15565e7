// The shipped 1990 lower-limb model against Appendices A and B of the dissertation,
// and against the faithful 1990-dialect transcription kept as a fixture.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "common/AppendixA.h"
#include "common/TestPaths.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/model/Kinematics.h"
#include "reconsim/model/ModelCompare.h"
#include "reconsim/model/MusclePath.h"
#include "reconsim/model/Units.h"

namespace reconsim {
namespace {

using test::fixture_1990_joint_file;
using test::fixture_1990_muscle_file;
using test::shipped_model_dir;

const LoadedModel& shipped() {
  static const LoadedModel model = load_model(shipped_model_dir());
  return model;
}

TEST(ShippedModel, HasTheSegmentsCoordinatesJointsAndFunctionsOfAppendixB) {
  const Model& m = shipped().model;
  std::vector<std::string> segments;
  for (const Segment& s : m.segments) segments.push_back(s.name);
  EXPECT_EQ(segments, (std::vector<std::string>{"pelvis", "femur", "tibia", "patella", "talus",
                                                "calcn", "toes"}));
  ASSERT_EQ(m.joints.size(), 6u);
  EXPECT_EQ(m.functions.size(), 12u);
  ASSERT_EQ(m.coordinates.size(), 7u);
  // Appendix B, section (2): ranges in degrees.
  const std::map<std::string, std::pair<double, double>> ranges = {
      {"hip_flexion", {-10, 120}}, {"hip_adduction", {-50, 30}}, {"hip_rotation", {-20, 20}},
      {"knee_angle", {-90, 0}},    {"ankle_angle", {-40, 33}},   {"subtalar_angle", {-20, 20}},
      {"mtp_angle", {-30, 30}}};
  for (const Coordinate& c : m.coordinates) {
    ASSERT_TRUE(ranges.count(c.name)) << c.name;
    EXPECT_EQ(c.kind, CoordinateKind::Rotational);
    EXPECT_NEAR(radians_to_degrees(c.range_min), ranges.at(c.name).first, 1e-12) << c.name;
    EXPECT_NEAR(radians_to_degrees(c.range_max), ranges.at(c.name).second, 1e-12) << c.name;
  }
  // The corrected hip translation (printed -0.707 -0.661).
  const Joint& hip = m.joints[m.find_joint("hip")];
  EXPECT_DOUBLE_EQ(hip.dofs[kTx].terms.at(0).constant, -0.0707);
  EXPECT_DOUBLE_EQ(hip.dofs[kTy].terms.at(0).constant, -0.0661);
  EXPECT_DOUBLE_EQ(hip.dofs[kTz].terms.at(0).constant, 0.0835);
  // The corrected ankle axis (printed -.0105 -0.174 0.979), normalised on reading.
  const Eigen::Vector3d ankle_axis = Eigen::Vector3d(-0.105, -0.174, 0.979).normalized();
  EXPECT_LT((m.joints[m.find_joint("ankle")].axes[2] - ankle_axis).norm(), 1e-15);
}

TEST(ShippedModel, EveryMuscleHasTheFourParametersOfAppendixA) {
  const Model& m = shipped().model;
  ASSERT_EQ(m.muscles.size(), 44u);
  ASSERT_EQ(std::size(test::kAppendixA), 44u);
  for (std::size_t i = 0; i < std::size(test::kAppendixA); ++i) {
    const test::AppendixAParameters& expected = test::kAppendixA[i];
    SCOPED_TRACE(expected.name);
    const int muscle = m.find_muscle(expected.name);
    ASSERT_EQ(muscle, static_cast<int>(i)) << "muscles keep the appendix's order";
    EXPECT_DOUBLE_EQ(m.parameter(muscle, MuscleParameter::MaxForce), expected.max_force);
    EXPECT_DOUBLE_EQ(m.parameter(muscle, MuscleParameter::OptimalFiberLength),
                     expected.optimal_fiber_length);
    EXPECT_DOUBLE_EQ(m.parameter(muscle, MuscleParameter::TendonSlackLength),
                     expected.tendon_slack_length);
    EXPECT_NEAR(radians_to_degrees(m.parameter(muscle, MuscleParameter::PennationAngle)),
                expected.pennation_angle, 1e-12);
    EXPECT_EQ(m.parameter(muscle, MuscleParameter::Activation), 1.0);
  }
}

TEST(ShippedModel, MusclesInheritTheDefaultMusclesCurves) {
  const Model& m = shipped().model;
  ASSERT_TRUE(m.default_muscle.has_value());
  const int sol = m.find_muscle("SOL");
  const int solstif = m.find_muscle("SOLSTIF");
  EXPECT_FALSE(m.muscles[sol].curve(MuscleCurve::TendonForceLength).has_value());
  EXPECT_EQ(m.curve(sol, MuscleCurve::TendonForceLength),
            &*m.default_muscle->curve(MuscleCurve::TendonForceLength));
  // SOLSTIF has its own tendon 100 times stiffer than the default.
  ASSERT_TRUE(m.muscles[solstif].curve(MuscleCurve::TendonForceLength).has_value());
  EXPECT_NEAR(m.curve(solstif, MuscleCurve::TendonForceLength)->value(0.0013), 1.1, 1e-12);
  EXPECT_NEAR(m.curve(sol, MuscleCurve::TendonForceLength)->value(0.0013), 0.011, 1e-12);
  // The corrected active force-length knot (printed (0.522, 0.226)).
  EXPECT_NEAR(m.curve(sol, MuscleCurve::ActiveForceLength)->value(0.527), 0.226, 1e-12);
}

TEST(ShippedModel, GroupsAreTheAppendixGroupsWithRunTogetherNamesSplit) {
  const Model& m = shipped().model;
  for (const char* name : {"hip_ext", "hip_flex", "hip_abd", "hip_add", "hip_inrot",
                           "hip_extrot", "knee_ext", "knee_bend", "ankle_pf", "ankle_df",
                           "inverter", "everter"}) {
    EXPECT_GE(m.find_group(name), 0) << name;
  }
  for (const Muscle& muscle : m.muscles) {
    for (const std::string& group : muscle.groups) {
      EXPECT_EQ(m.find_group(group) >= 0, true);
      EXPECT_EQ(group.find("_knee_"), std::string::npos) << muscle.name << ": " << group;
      EXPECT_EQ(group.find("_inverter"), std::string::npos) << muscle.name << ": " << group;
      EXPECT_EQ(group.find("_everter"), std::string::npos) << muscle.name << ": " << group;
    }
  }
  const MuscleGroup& knee_ext = m.groups[m.find_group("knee_ext")];
  std::vector<std::string> members;
  for (int i : knee_ext.muscles) members.push_back(m.muscles[i].name);
  EXPECT_EQ(members, (std::vector<std::string>{"RF", "VASMED", "VASINT", "VASLAT"}));
}

TEST(ShippedModel, EqualsTheFaithful1990Transcription) {
  const LoadedModel old = load_model(fixture_1990_joint_file(), fixture_1990_muscle_file());
  EXPECT_EQ(old.dialect, Dialect::Simm1990);
  EXPECT_EQ(shipped().dialect, Dialect::Simm);
  CompareOptions options;
  options.relative_tolerance = 1e-12;
  // The shipped file adds landmarks for the procedures (its README, "Markers"); the
  // 1990 file has none.
  options.compare_markers = false;
  // The 1990 file numbers its segments and coordinates through #define.
  options.renamed = {{"1", "pelvis"}, {"2", "femur"},   {"3", "tibia"},      {"4", "patella"},
                     {"5", "talus"},  {"6", "calcn"},   {"7", "toes"},
                     {"q1", "hip_flexion"}, {"q2", "hip_adduction"}, {"q3", "hip_rotation"},
                     {"q4", "knee_angle"},  {"q5", "ankle_angle"},   {"q6", "subtalar_angle"},
                     {"q7", "mtp_angle"}};
  Model renamed_name = old.model;
  renamed_name.name = shipped().model.name;
  const std::vector<std::string> differences =
      compare_models(renamed_name, shipped().model, options);
  for (const std::string& d : differences) ADD_FAILURE() << d;
  EXPECT_TRUE(differences.empty());
}

}  // namespace
}  // namespace reconsim

namespace reconsim {
namespace {

// The README's physical-sense check: at the anatomical pose a muscle-tendon unit is
// about as long as its optimal fiber length plus its tendon slack length. A dropped
// digit or decimal point in a point or parameter moves the ratio far from 1.
TEST(ShippedModel, MuscleLengthsAtTheAnatomicalPoseAreNearFiberPlusTendonLength) {
  const Model& m = shipped().model;
  State state(m);
  for (double q : state.q) ASSERT_EQ(q, 0.0);
  for (int i = 0; i < static_cast<int>(m.muscles.size()); ++i) {
    const double length = muscle_tendon_length(m, i, state);
    const double expected = m.parameter(i, MuscleParameter::OptimalFiberLength) +
                            m.parameter(i, MuscleParameter::TendonSlackLength);
    EXPECT_GT(length / expected, 0.7) << m.muscles[i].name;
    EXPECT_LT(length / expected, 1.25) << m.muscles[i].name;
  }
}

}  // namespace
}  // namespace reconsim
