// Moving path points in SIMM's muscle file (`fN(GC)` for a point's coordinate,
// FORMATS.md): saving and reading back keeps them, with their functions' knots in
// degrees in the file for a rotational coordinate, so an OpenSim model with
// MovingPathPoints (gait2392's knee muscles) survives `reconsim import`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/TestPaths.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/io/ModelWriter.h"
#include "reconsim/io/OsimReader.h"
#include "reconsim/model/Kinematics.h"
#include "reconsim/model/MusclePath.h"
#include "reconsim/model/Units.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

// The shipped model with RF's insertion sliding along y with the knee angle.
Model with_moving_point() {
  Model model = load_model(test::shipped_joint_file()).model;
  const int knee = model.find_coordinate("knee_angle");
  const Coordinate& k = model.coordinates[knee];
  model.functions.push_back(
      {"f_rf_y", ScalarFunction(FunctionKind::NaturalCubicSpline,
                                {k.range_min, 0.5 * (k.range_min + k.range_max), k.range_max},
                                {-0.05, -0.045, -0.06})});
  PathPoint& rf = model.muscles[model.find_muscle("RF")].points.back();
  rf.moving[1] = PointMotion{static_cast<int>(model.functions.size()) - 1, knee};
  return model;
}

void expect_same_lengths(const Model& a, const Model& b, int poses) {
  State sa(a), sb(b);
  std::mt19937 rng(5);
  for (int pose = 0; pose < poses; ++pose) {
    for (int c = 0; c < static_cast<int>(a.coordinates.size()); ++c) {
      const Coordinate& k = a.coordinates[c];
      sa.q[c] = std::uniform_real_distribution<double>(k.range_min, k.range_max)(rng);
      sb.q[b.find_coordinate(k.name)] = sa.q[c];
    }
    update_kinematics(a, sa);
    update_kinematics(b, sb);
    for (int m = 0; m < static_cast<int>(a.muscles.size()); ++m) {
      const int n = b.find_muscle(a.muscles[m].name);
      ASSERT_GE(n, 0);
      EXPECT_NEAR(muscle_tendon_length(a, m, sa), muscle_tendon_length(b, n, sb), 1e-12)
          << a.muscles[m].name << " at pose " << pose;
    }
  }
}

TEST(MovingPointFiles, SavedAndReadBackTheSame) {
  const Model model = with_moving_point();
  const fs::path folder = fs::path(testing::TempDir()) / "moving_point_files";
  fs::remove_all(folder);
  const SavedFiles saved = save_model(model, folder.string(), "moving");
  std::ifstream muscles(saved.muscle_file);
  std::stringstream text;
  text << muscles.rdbuf();
  EXPECT_NE(text.str().find("f_rf_y(knee_angle)"), std::string::npos);
  const Model back = load_model(saved.joint_file).model;
  const PathPoint& point = back.muscles[back.find_muscle("RF")].points.back();
  ASSERT_TRUE(point.moving[1].has_value());
  EXPECT_FALSE(point.moving[0].has_value());
  const ScalarFunction& f = back.functions[point.moving[1]->function].curve;
  const ScalarFunction& g = model.functions.back().curve;
  ASSERT_EQ(f.x().size(), g.x().size());
  for (std::size_t i = 0; i < f.x().size(); ++i) {
    EXPECT_NEAR(f.x()[i], g.x()[i], 1e-15);
    EXPECT_EQ(f.y()[i], g.y()[i]);
  }
  expect_same_lengths(model, back, 200);
  fs::remove_all(folder);
}

TEST(MovingPointFiles, AFunctionThatTurnsAJointCannotMoveAPoint) {
  const fs::path folder = fs::path(testing::TempDir()) / "moving_point_bad";
  fs::remove_all(folder);
  const SavedFiles saved =
      save_model(load_model(test::shipped_joint_file()).model, folder.string(), "bad");
  std::ifstream in(saved.muscle_file);
  std::stringstream text;
  text << in.rdbuf();
  std::string muscles = text.str();
  // RF's first point's y as f4(knee_angle), the knee's flexion angle.
  const std::size_t rf = muscles.find("beginmuscle RF");
  const std::size_t points = muscles.find("beginpoints", rf);
  const std::size_t line = muscles.find('\n', points) + 1;
  const std::size_t first_space = muscles.find(' ', line);
  const std::size_t second_space = muscles.find(' ', first_space + 1);
  muscles.replace(first_space + 1, second_space - first_space - 1, "f4(knee_angle)");
  std::ofstream(saved.muscle_file) << muscles;
  try {
    load_model(saved.joint_file);
    FAIL() << "a joint's angle function was read as a point coordinate";
  } catch (const ParseError& error) {
    EXPECT_NE(std::string(error.what()).find("turns a joint"), std::string::npos) << error.what();
    EXPECT_GT(error.where().line, 0);
  }
  fs::remove_all(folder);
}

TEST(MovingPointFiles, Gait2392SurvivesSavingAsSimmFiles) {
  const fs::path file =
      fs::path(RECONSIM_SHARED_DATA_DIR) / "opensim-models" / "gait2392_simbody.osim";
  if (!fs::exists(file)) GTEST_SKIP() << file << " is absent";
  const Model gait = import_osim(file.string()).loaded.model;
  int moving = 0;
  for (const Muscle& m : gait.muscles) {
    for (const PathPoint& p : m.points) moving += p.is_moving() ? 1 : 0;
  }
  EXPECT_EQ(moving, 8);  // the file's MovingPathPoints
  const fs::path folder = fs::path(testing::TempDir()) / "gait2392_simm";
  fs::remove_all(folder);
  const SavedFiles saved = save_model(gait, folder.string(), "gait2392");
  const Model back = load_model(saved.joint_file).model;
  expect_same_lengths(gait, back, 50);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace reconsim
