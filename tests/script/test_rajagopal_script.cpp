// scripts/rajagopal_hamstring_lengths.lua on OpenSim's Rajagopal 2016 model (from
// ../shared/data, skipped when it is absent): rs.load reads it in a script, and the
// CSV the script writes holds the model's own lengths and moment arms at each knee
// angle and both hip angles, moment arms that are -dL/dq of those lengths, and hip
// moment arms of exactly zero for the one head that does not cross the hip. Run
// without the model readable, the script says why and draws the shipped model's
// hamstrings instead.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/TestPaths.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/model/Units.h"
#include "reconsim/script/ScriptRunner.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;

// A CSV's columns by header.
std::map<std::string, std::vector<double>> read_columns(const fs::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t i = 0; i < names.size() && std::getline(row, cell, ','); ++i) {
      columns[names[i]].push_back(std::stod(cell));
    }
  }
  return columns;
}

class RajagopalScript : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fresh_test_dir("reconsim_rajagopal_script");
    options_.output_dir = (dir_ / "out").string();
    options_.default_model = test::shipped_model_dir();
    options_.read_dirs = {test::shipped_model_dir()};
  }
  void TearDown() override { fs::remove_all(dir_); }
  ScriptResult run() {
    return ScriptRunner(options_).run_file(test::source_dir() +
                                           "/scripts/rajagopal_hamstring_lengths.lua");
  }
  nlohmann::json summary() const {
    std::ifstream in(dir_ / "out" / "rajagopal_hamstring_lengths.json");
    return nlohmann::json::parse(in);
  }
  fs::path dir_;
  ScriptOptions options_;
};

TEST_F(RajagopalScript, PlotsTheModelsOwnHamstringLengthsAndMomentArms) {
  const std::string models = test::shared_data_dir() + "/opensim-models";
  const std::string file = models + "/Rajagopal2016.osim";
  if (!fs::exists(file)) GTEST_SKIP() << file << " is absent";
  options_.read_dirs.push_back(models);  // as --read gives it
  const ScriptResult r = run();
  ASSERT_TRUE(r.ok) << r.error;
  const nlohmann::json s = summary();
  EXPECT_EQ(s["model"], "Rajagopal2016");
  EXPECT_EQ(s["note"], "");

  const Model model = load_model(file).model;
  const int knee = model.find_coordinate("knee_angle_r");
  const int hip = model.find_coordinate("hip_flexion_r");
  ASSERT_GE(knee, 0);
  ASSERT_GE(hip, 0);
  const char* muscles[] = {"semimem_r", "semiten_r", "bflh_r", "bfsh_r"};
  std::map<int, std::map<std::string, std::vector<double>>> at_hip;
  for (int hip_degrees : {0, 60}) {
    auto& columns = at_hip[hip_degrees];
    columns = read_columns(dir_ / "out" /
                           ("rajagopal_hamstrings_hip" + std::to_string(hip_degrees) + ".csv"));
    const std::vector<double>& x = columns.at("x");  // the knee angle, degrees
    ASSERT_EQ(x.size(), 61u);
    EXPECT_EQ(x.front(), 0.0);
    EXPECT_EQ(x.back(), 120.0);
    State state(model);
    for (std::size_t i = 0; i < x.size(); i += 6) {
      state.q[hip] = degrees_to_radians(hip_degrees);
      state.q[knee] = degrees_to_radians(x[i]);
      evaluate_pose(model, state);
      for (const char* name : muscles) {
        const int m = model.find_muscle(name);
        ASSERT_GE(m, 0) << name;
        const std::string n = name;
        EXPECT_NEAR(columns.at(n + "_length")[i], state.muscles[m].muscle_tendon_length, 1e-12)
            << name << " at knee " << x[i];
        EXPECT_NEAR(columns.at(n + "_knee_moment_arm")[i], state.moment_arm(m, knee), 1e-12);
        EXPECT_NEAR(columns.at(n + "_hip_moment_arm")[i], state.moment_arm(m, hip), 1e-12);
      }
    }
    // r = -dL/dq: central differences of the script's own lengths, 2 degrees apart.
    const double h = degrees_to_radians(2.0);
    for (const char* name : muscles) {
      const std::string n = name;
      const std::vector<double>& length = columns.at(n + "_length");
      const std::vector<double>& arm = columns.at(n + "_knee_moment_arm");
      for (std::size_t i = 1; i + 1 < length.size(); ++i) {
        EXPECT_NEAR(arm[i], -(length[i + 1] - length[i - 1]) / (2 * h), 5e-4)
            << name << " at knee " << x[i] << ", hip " << hip_degrees;
      }
      // Knee flexors: positive moment arms about the flexion-positive knee angle.
      EXPECT_GT(arm[30], 0.0) << name;
    }
    for (double r : columns.at("bfsh_r_hip_moment_arm")) EXPECT_EQ(r, 0.0);
  }
  // Hip flexion stretches the three that cross the hip, not the short head.
  for (const char* name : {"semimem_r", "semiten_r", "bflh_r"}) {
    const std::string n = std::string(name) + "_length";
    EXPECT_GT(at_hip[60].at(n)[0], at_hip[0].at(n)[0] + 0.01) << name;
  }
  // The short head runs from the femur to the tibia: the same length to rounding (its
  // points pass through the pelvis's frame, which the hip turns).
  const std::vector<double>& straight = at_hip[0].at("bfsh_r_length");
  const std::vector<double>& flexed = at_hip[60].at("bfsh_r_length");
  ASSERT_EQ(flexed.size(), straight.size());
  for (std::size_t i = 0; i < flexed.size(); ++i) EXPECT_NEAR(flexed[i], straight[i], 1e-12);
}

TEST_F(RajagopalScript, WithoutTheModelItSaysWhyAndDrawsTheShippedModelsHamstrings) {
  const ScriptResult r = run();  // the shared data is not among the readable folders
  ASSERT_TRUE(r.ok) << r.error;
  const nlohmann::json s = summary();
  EXPECT_EQ(s["model"], "lower_limb_1990");
  const std::string note = s["note"];
  EXPECT_NE(note.find("Rajagopal2016.osim could not be read"), std::string::npos) << note;
  EXPECT_NE(note.find("--read"), std::string::npos) << note;
  const auto columns = read_columns(dir_ / "out" / "rajagopal_hamstrings_hip60.csv");
  EXPECT_EQ(columns.count("SEMIMEM_length"), 1u);
  EXPECT_EQ(columns.at("SEMIMEM_length").size(), 46u);  // knee_angle -90..0, step 2
}

}  // namespace
}  // namespace reconsim
