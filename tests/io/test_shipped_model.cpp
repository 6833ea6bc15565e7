// The shipped 1990 lower-limb model against Appendices A and B of the dissertation,
// and against the faithful 1990-dialect transcription kept as a fixture.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "common/TestPaths.h"
#include "io/ModelReader.h"
#include "model/Kinematics.h"
#include "model/ModelCompare.h"
#include "model/MusclePath.h"
#include "model/Units.h"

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

struct AppendixAParameters {
  const char* name;
  double max_force;             // N
  double optimal_fiber_length;  // m
  double tendon_slack_length;   // m
  double pennation_angle;       // degrees
};

// Appendix A, transcribed independently of the model files (ADDBREV is printed AADBREV).
const AppendixAParameters kAppendixA[] = {
    {"GMED1", 546, 0.0535, 0.0780, 8},    {"GMED2", 382, 0.0845, 0.0530, 0},
    {"GMED3", 435, 0.0646, 0.0530, 19},   {"GMIN1", 180, 0.0680, 0.0160, 10},
    {"GMIN2", 190, 0.0560, 0.0260, 0},    {"GMIN3", 215, 0.0380, 0.0510, 1},
    {"SEMIMEM", 1030, 0.0800, 0.3590, 15}, {"SEMITEN", 328, 0.2010, 0.2620, 5},
    {"BIFEMLH", 717, 0.1090, 0.3410, 0},  {"BIFEMSH", 402, 0.1730, 0.1000, 23},
    {"SAR", 104, 0.5790, 0.0400, 0},      {"ADDLONG", 418, 0.1380, 0.1100, 6},
    {"ADDBREV", 286, 0.1330, 0.0200, 0},  {"AMAG1", 346, 0.0870, 0.0600, 5},
    {"AMAG2", 312, 0.1210, 0.1300, 3},    {"AMAG3", 444, 0.1310, 0.2600, 5},
    {"TFL", 155, 0.0950, 0.4250, 3},      {"PECT", 177, 0.1330, 0.0010, 0},
    {"GRA", 108, 0.3520, 0.1400, 3},      {"GMAX1", 382, 0.1420, 0.1250, 5},
    {"GMAX2", 546, 0.1470, 0.1270, 0},    {"GMAX3", 368, 0.1440, 0.1450, 5},
    {"ILIACUS", 429, 0.1000, 0.0900, 7},  {"PSOAS", 371, 0.1040, 0.1300, 8},
    {"QUADFEM", 254, 0.0540, 0.0240, 0},  {"GEM", 109, 0.0240, 0.0390, 0},
    {"PERI", 296, 0.0260, 0.1150, 10},    {"RF", 779, 0.0840, 0.3460, 5},
    {"VASMED", 1294, 0.0890, 0.1260, 5},  {"VASINT", 1365, 0.0870, 0.1360, 3},
    {"VASLAT", 1871, 0.0840, 0.1570, 5},  {"MEDGAS", 1113, 0.0450, 0.4080, 17},
    {"LATGAS", 488, 0.0640, 0.3850, 8},   {"SOL", 2839, 0.0300, 0.2680, 25},
    {"SOLSTIF", 2839, 0.0300, 0.2680, 25}, {"TIBPOST", 1270, 0.0310, 0.3100, 12},
    {"FLEXDIG", 310, 0.0340, 0.4000, 7},  {"FLEXHAL", 322, 0.0430, 0.3800, 10},
    {"TIBANT", 603, 0.0980, 0.2230, 5},   {"PERBREV", 348, 0.0500, 0.1610, 5},
    {"PERLONG", 754, 0.0490, 0.3450, 10}, {"PERTERT", 90, 0.0790, 0.1000, 13},
    {"EXTDIG", 341, 0.1020, 0.3450, 8},   {"EXTHAL", 108, 0.1110, 0.3050, 6},
};

TEST(ShippedModel, EveryMuscleHasTheFourParametersOfAppendixA) {
  const Model& m = shipped().model;
  ASSERT_EQ(m.muscles.size(), 44u);
  ASSERT_EQ(std::size(kAppendixA), 44u);
  for (std::size_t i = 0; i < std::size(kAppendixA); ++i) {
    const AppendixAParameters& expected = kAppendixA[i];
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
