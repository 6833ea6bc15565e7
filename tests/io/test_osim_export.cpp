// Exporting to OpenSim (.osim) and reading the file back: the
// shipped 1990 model gives the same muscle-tendon lengths and moment arms at 1,000
// random poses (to 1e-9 m), although its knee angle drives two joints and its joints
// rotate in SIMM's orders; what OpenSim cannot hold is refused with the reason.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/TestPaths.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/io/OsimReader.h"
#include "reconsim/io/OsimWriter.h"
#include "reconsim/model/Kinematics.h"
#include "reconsim/model/MusclePath.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

std::string exported_file(const Model& model, const std::string& name) {
  const fs::path path = fs::path(testing::TempDir()) / name;
  std::error_code ignored;
  fs::remove(path, ignored);
  export_osim(model, path.string());
  return path.string();
}

// Sets the coordinates of `b` that `a` has (by name) to a's values.
void copy_pose(const Model& a, const State& from, const Model& b, State& to) {
  for (int c = 0; c < static_cast<int>(a.coordinates.size()); ++c) {
    const int k = b.find_coordinate(a.coordinates[c].name);
    ASSERT_GE(k, 0) << a.coordinates[c].name;
    to.q[k] = from.q[c];
  }
}

// Lengths and moment arms of every muscle of `a` and of the muscle of the same name
// in `b`, at `poses` random poses within a's ranges. Returns the largest difference.
double largest_difference(const Model& a, const Model& b, int poses, unsigned seed) {
  State sa(a), sb(b);
  std::mt19937 rng(seed);
  std::vector<double> ra(a.coordinates.size()), rb(b.coordinates.size());
  double largest = 0.0;
  for (int pose = 0; pose < poses; ++pose) {
    for (int c = 0; c < static_cast<int>(a.coordinates.size()); ++c) {
      const Coordinate& k = a.coordinates[c];
      sa.q[c] = std::uniform_real_distribution<double>(k.range_min, k.range_max)(rng);
    }
    copy_pose(a, sa, b, sb);
    update_kinematics(a, sa);
    update_velocities(a, sa);
    update_kinematics(b, sb);
    update_velocities(b, sb);
    for (int m = 0; m < static_cast<int>(a.muscles.size()); ++m) {
      const int n = b.find_muscle(a.muscles[m].name);
      EXPECT_GE(n, 0) << a.muscles[m].name;
      if (n < 0) continue;
      const double la = length_and_moment_arms(a, m, sa, ra.data());
      const double lb = length_and_moment_arms(b, n, sb, rb.data());
      largest = std::max(largest, std::abs(la - lb));
      EXPECT_NEAR(la, lb, 1e-9) << a.muscles[m].name << " at pose " << pose;
      for (int c = 0; c < static_cast<int>(a.coordinates.size()); ++c) {
        const int k = b.find_coordinate(a.coordinates[c].name);
        largest = std::max(largest, std::abs(ra[c] - rb[k]));
        EXPECT_NEAR(ra[c], rb[k], 1e-9)
            << a.muscles[m].name << " about " << a.coordinates[c].name << " at pose " << pose;
      }
    }
  }
  return largest;
}

TEST(OsimExport, ShippedModelReadsBackWithTheSameLengthsAndMomentArms) {
  const Model shipped = load_model(test::shipped_joint_file()).model;
  const OsimImport back = import_osim(exported_file(shipped, "shipped.osim"));
  const Model& model = back.loaded.model;
  EXPECT_EQ(model.muscles.size(), shipped.muscles.size());
  for (const Segment& s : shipped.segments) {
    const int k = model.find_segment(s.name);
    ASSERT_GE(k, 0) << s.name;
    EXPECT_EQ(model.segments[k].bone_files, s.bone_files) << s.name;
    EXPECT_EQ(model.segments[k].markers.size(), s.markers.size()) << s.name;
  }
  for (const Coordinate& c : shipped.coordinates) {
    const int k = model.find_coordinate(c.name);
    ASSERT_GE(k, 0) << c.name;
    EXPECT_EQ(model.coordinates[k].range_min, c.range_min);
    EXPECT_EQ(model.coordinates[k].range_max, c.range_max);
    EXPECT_EQ(model.coordinates[k].default_value, c.default_value);
  }
  for (int m = 0; m < static_cast<int>(shipped.muscles.size()); ++m) {
    const int k = model.find_muscle(shipped.muscles[m].name);
    for (MuscleParameter p :
         {MuscleParameter::MaxForce, MuscleParameter::OptimalFiberLength,
          MuscleParameter::TendonSlackLength, MuscleParameter::PennationAngle}) {
      EXPECT_EQ(model.parameter(k, p), shipped.parameter(m, p)) << shipped.muscles[m].name;
    }
  }
  const double largest = largest_difference(shipped, model, 1000, 1990);
  RecordProperty("largest_difference_m", std::to_string(largest));
  // And once more: the exported model exported again reads back the same.
  const Model twice = import_osim(exported_file(model, "shipped_twice.osim")).loaded.model;
  largest_difference(shipped, twice, 100, 7);
}

TEST(OsimExport, TheKneeAngleDrivesThePatellaThroughACoupledCopy) {
  const Model shipped = load_model(test::shipped_joint_file()).model;
  std::ostringstream text;
  write_osim(shipped, text);
  EXPECT_NE(text.str().find("<dependent_coordinate_name>knee_angle_in_tp"), std::string::npos);
  EXPECT_NE(text.str().find("CoordinateCouplerConstraint"), std::string::npos);
  // The hip's rotations come after its translation: one CustomJoint.
  EXPECT_EQ(text.str().find("hip_frame"), std::string::npos);
}

TEST(OsimExport, RotationsBeforeTheTranslationGoThroughAnIntermediateBody) {
  Model model = load_model(test::shipped_joint_file()).model;
  Joint& knee = model.joints[model.find_joint("knee")];
  knee.order = {JointStep::Rotation3, JointStep::Translation, JointStep::Rotation1,
                JointStep::Rotation2};
  const OsimImport back = import_osim(exported_file(model, "reordered.osim"));
  EXPECT_GE(back.loaded.model.find_segment("knee_frame"), 0);
  largest_difference(model, back.loaded.model, 200, 3);
}

TEST(OsimExport, WhatOpenSimCannotHoldIsRefusedWithTheReason) {
  const Model shipped = load_model(test::shipped_joint_file()).model;
  auto refusal = [](const Model& model) {
    std::ostringstream out;
    try {
      write_osim(model, out);
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  Model sum = shipped;
  sum.joints[sum.find_joint("knee")].dofs[kTz].terms.push_back(DofTerm::make_constant(0.01));
  EXPECT_NE(refusal(sum).find("dof tz of joint knee is a sum of 2 terms"), std::string::npos)
      << refusal(sum);
  Model ranges = shipped;
  PathPoint& point = ranges.muscles[0].points[0];
  point.ranges = {{0, -1.0, 1.0}, {1, -1.0, 1.0}};
  EXPECT_NE(refusal(ranges).find("has 2 coordinate ranges"), std::string::npos) << refusal(ranges);
  // A coordinate that moves no joint is kept, on a joint that moves nothing.
  Model unused = shipped;
  Coordinate extra;
  extra.name = "spare";
  extra.range_min = -1.0;
  extra.range_max = 2.0;
  unused.coordinates.push_back(extra);
  EXPECT_EQ(refusal(unused), "");
  const Model held = import_osim(exported_file(unused, "spare.osim")).loaded.model;
  ASSERT_GE(held.find_coordinate("spare"), 0);
  EXPECT_EQ(held.coordinates[held.find_coordinate("spare")].range_max, 2.0);
  // An existing file is not replaced unless asked.
  const std::string path = exported_file(shipped, "kept.osim");
  EXPECT_THROW(export_osim(shipped, path), std::runtime_error);
}

TEST(OsimExport, Gait2392ReadsBackWithTheSameLengths) {
  const fs::path file =
      fs::path(RECONSIM_SHARED_DATA_DIR) / "opensim-models" / "gait2392_simbody.osim";
  if (!fs::exists(file)) GTEST_SKIP() << file << " is absent";
  const Model gait = import_osim(file.string()).loaded.model;
  const Model back = import_osim(exported_file(gait, "gait2392_back.osim")).loaded.model;
  largest_difference(gait, back, 50, 2392);
}

}  // namespace
}  // namespace reconsim
