// The surgery procedure scripts in scripts/: each runs, writes the
// files it promises, gives the engine's own numbers (computed here in C++ with the
// same edits) and the same bytes on a second run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "ScriptProcedureTest.h"
#include "common/TestPaths.h"
#include "reconsim/surgery/Operation.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/model/Sweep.h"
#include "reconsim/model/Units.h"
#include "reconsim/script/ScriptRunner.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;


// The value of a column where x equals `x` (degrees); NaN when there is none.
double at_x(const std::map<std::string, std::vector<double>>& csv, const std::string& column,
            double x) {
  const auto& xs = csv.at("x");
  const auto& ys = csv.at(column);
  for (std::size_t i = 0; i < xs.size() && i < ys.size(); ++i) {
    if (std::abs(xs[i] - x) < 1e-9) return ys[i];
  }
  return std::nan("");
}

void expect_close(double actual, double expected) {
  EXPECT_NEAR(actual, expected, 1e-9 * std::max(1.0, std::abs(expected)));
}

// --- The engine's own values -------------------------------------------------

Model nominal() { return load_model(test::shipped_model_dir()).model; }

void apply(Model& model, const Model& original, const Operation& op) {
  validate(model, original, op);
  apply_operation(model, original, op);
}

// A state at a pose given in degrees (others at 0), evaluated.
State evaluated(const Model& model, const std::map<std::string, double>& degrees) {
  State state(model);
  for (std::size_t c = 0; c < state.q.size(); ++c) state.q[c] = 0.0;
  for (const auto& [name, value] : degrees) {
    state.q[model.find_coordinate(name)] = degrees_to_radians(value);
  }
  evaluate_pose(model, state);
  return state;
}

// A group's moment in its direction (as m:moment(coord, group)).
double group_moment(const Model& model, const State& state, const std::string& group) {
  int coordinate = -1;
  int sign = 0;
  EXPECT_TRUE(group_direction(model, group, coordinate, sign)) << group;
  const auto& members = model.groups[model.find_group(group)].muscles;
  return total_moment(state, members, coordinate, ForcePart::ActivePlusPassive, sign);
}

double muscle_moment_at(const Model& model, const State& state, const std::string& muscle,
                        const std::string& coordinate) {
  return muscle_moment(state, model.find_muscle(muscle), model.find_coordinate(coordinate));
}

// --- Running the scripts ------------------------------------------------------

class Procedure : public test::ScriptProcedureTest {};

TEST_F(Procedure, AchillesLengthening) {
  run("achilles_lengthening",
      {"achilles_pre_ankle_pf.csv", "achilles_plus1cm_ankle_pf.csv",
       "achilles_plus2cm_ankle_pf.csv", "achilles_lengthening.json"});
  const Model original = nominal();
  // Nominal curve, knee extended, at ankle 0 and -20.
  {
    const auto pre = csv("achilles_pre_ankle_pf.csv");
    EXPECT_EQ(pre.at("x").size(), 71u);
    for (double ankle : {0.0, -20.0}) {
      const State s = evaluated(original, {{"ankle_angle", ankle}});
      expect_close(at_x(pre, "y", ankle), group_moment(original, s, "ankle_pf"));
    }
  }
  // +2 cm: the curve at ankle 10 and the Chapter 5 pose's moment; +1 cm: SOL's force.
  for (double metres : {0.01, 0.02}) {
    Model model = original;
    for (const char* mu : {"SOL", "MEDGAS", "LATGAS"}) {
      apply(model, original, ChangeTendonLength{mu, metres, LengthUnit::Metres});
    }
    const std::string tag = metres == 0.01 ? "plus1cm" : "plus2cm";
    const auto post = csv("achilles_" + tag + "_ankle_pf.csv");
    const State s = evaluated(model, {{"ankle_angle", 10.0}});
    expect_close(at_x(post, "y", 10.0), group_moment(model, s, "ankle_pf"));
    const State c5 =
        evaluated(model, {{"hip_flexion", 10.0}, {"knee_angle", -20.0}, {"ankle_angle", 10.0}});
    const Json summary = json("achilles_lengthening.json")["conditions"][tag];
    expect_close(summary["ankle_pf_moment"].get<double>(), group_moment(model, c5, "ankle_pf"));
    expect_close(summary["muscles"]["SOL"]["force"].get<double>(),
                 c5.muscles[model.find_muscle("SOL")].tendon_force);
  }
}

TEST_F(Procedure, TibialisPosteriorTransfer) {
  run("tibialis_posterior_transfer",
      {"tibpost_pre_ankle_pf.csv", "tibpost_post_ankle_pf.csv", "tibpost_pre_ankle_df.csv",
       "tibpost_post_ankle_df.csv", "tibpost_pre_tibpost.csv", "tibpost_post_tibpost.csv",
       "tibialis_posterior_transfer.json"});
  const auto pre_df = csv("tibpost_pre_ankle_df.csv");
  const auto post_df = csv("tibpost_post_ankle_df.csv");
  // The transferred tibialis posterior dorsiflexes: more dorsiflexion moment at 0.
  EXPECT_GT(at_x(post_df, "y", 0.0), at_x(pre_df, "y", 0.0));
  EXPECT_GT(at_x(post_df, "TIBPOST", 0.0), 0.0);
  EXPECT_LT(at_x(pre_df, "TIBPOST", 0.0), 0.0);

  // The same surgery in C++.
  const Model original = nominal();
  Model model = original;
  for (const char* mu : {"SOL", "MEDGAS", "LATGAS"}) {
    apply(model, original, ChangeTendonLength{mu, 0.01, LengthUnit::Metres});
  }
  const int tp = model.find_muscle("TIBPOST");
  const double length_pre = evaluated(model, {}).muscles[tp].muscle_tendon_length;
  apply(model, original, DeletePathPoint{"TIBPOST", 2});
  apply(model, original, MovePathPoint{"TIBPOST", 1, Eigen::Vector3d(0.03, -0.395, -0.005)});
  apply(model, original,
        TendonTransfer{"TIBPOST", "calcn", {}, {Eigen::Vector3d(0.1, 0.03, 0.0)}});
  const double shortening = length_pre - evaluated(model, {}).muscles[tp].muscle_tendon_length;
  ASSERT_GT(shortening, 0.0);
  apply(model, original, ChangeTendonLength{"TIBPOST", -shortening, LengthUnit::Metres});
  const Json summary = json("tibialis_posterior_transfer.json");
  expect_close(summary["tibpost_tendon_shortening_m"].get<double>(), shortening);

  // Pre: the plantarflexion curve at -20; post: TIBPOST's own moment at 0 and the
  // plantarflexion moment at 10.
  const State pre = evaluated(original, {{"ankle_angle", -20.0}});
  expect_close(at_x(csv("tibpost_pre_ankle_pf.csv"), "y", -20.0),
               group_moment(original, pre, "ankle_pf"));
  const State post0 = evaluated(model, {});
  expect_close(at_x(csv("tibpost_post_tibpost.csv"), "y", 0.0),
               muscle_moment_at(model, post0, "TIBPOST", "ankle_angle"));
  const State post10 = evaluated(model, {{"ankle_angle", 10.0}});
  expect_close(at_x(csv("tibpost_post_ankle_pf.csv"), "y", 10.0),
               group_moment(model, post10, "ankle_pf"));
  // The dorsiflexion moment: ankle_df's dorsiflexors and TIBPOST.
  std::vector<int> dorsiflexors = model.groups[model.find_group("ankle_df")].muscles;
  dorsiflexors.push_back(tp);
  expect_close(at_x(post_df, "y", 0.0),
               total_moment(post0, dorsiflexors, model.find_coordinate("ankle_angle"),
                            ForcePart::ActivePlusPassive, +1));
  expect_close(summary["post"]["ankle_0"]["dorsiflexion"].get<double>(), at_x(post_df, "y", 0.0));
}

TEST_F(Procedure, HamstringLengthening) {
  std::vector<std::string> files = {"hamstring_lengthening.json"};
  for (const char* c : {"pre", "SEMIMEM_plus1cm", "SEMIMEM_plus2cm", "SEMITEN_plus1cm",
                        "SEMITEN_plus2cm"}) {
    files.push_back(std::string("hamstring_") + c + "_knee_bend.csv");
    files.push_back(std::string("hamstring_") + c + "_hip_ext.csv");
  }
  run("hamstring_lengthening", files);
  const Model original = nominal();
  const Json summary = json("hamstring_lengthening.json");
  const std::map<std::string, double> c5 = {
      {"hip_flexion", 10.0}, {"knee_angle", -20.0}, {"ankle_angle", 10.0}};
  {
    const State s = evaluated(original, c5);
    expect_close(summary["pre"]["hip_ext_moment"].get<double>(),
                 group_moment(original, s, "hip_ext"));
  }
  for (const char* mu : {"SEMIMEM", "SEMITEN"}) {
    Model model = original;
    apply(model, original, ChangeTendonLength{mu, 0.02, LengthUnit::Metres});
    const std::string tag = std::string(mu) + "_plus2cm";
    const State knee = evaluated(model, {{"knee_angle", -30.0}});
    expect_close(at_x(csv("hamstring_" + tag + "_knee_bend.csv"), "y", -30.0),
                 group_moment(model, knee, "knee_bend"));
    const State hip = evaluated(model, {{"hip_flexion", 40.0}});
    expect_close(at_x(csv("hamstring_" + tag + "_hip_ext.csv"), "y", 40.0),
                 group_moment(model, hip, "hip_ext"));
    const State s = evaluated(model, c5);
    expect_close(summary[tag]["knee_bend_moment"].get<double>(),
                 group_moment(model, s, "knee_bend"));
  }
}

TEST_F(Procedure, RectusFemorisTransfer) {
  std::vector<std::string> files = {"rectus_femoris_transfer.json"};
  for (const char* c : {"pre", "insertion_only", "sartorius_path"}) {
    for (const char* q : {"knee_ext", "knee_bend", "rf_moment", "rf_moment_arm"}) {
      files.push_back(std::string("rf_") + c + "_" + q + ".csv");
    }
  }
  run("rectus_femoris_transfer", files);
  const Model original = nominal();
  const int rf = original.find_muscle("RF");
  const int knee = original.find_coordinate("knee_angle");
  // The SAR insertion, read from the model.
  const Eigen::Vector3d sar = original.muscles[original.find_muscle("SAR")].points.back().position;
  {
    const State s = evaluated(original, {{"knee_angle", -30.0}});
    expect_close(at_x(csv("rf_pre_rf_moment_arm.csv"), "y", -30.0), s.moment_arm(rf, knee));
    expect_close(at_x(csv("rf_pre_knee_ext.csv"), "y", -30.0),
                 group_moment(original, s, "knee_ext"));
  }
  Model model = original;
  apply(model, original, TendonTransfer{"RF", "tibia", {}, {sar}});
  for (double angle : {-60.0, 0.0}) {
    const State s = evaluated(model, {{"knee_angle", angle}});
    expect_close(at_x(csv("rf_insertion_only_rf_moment.csv"), "y", angle),
                 muscle_moment_at(model, s, "RF", "knee_angle"));
    expect_close(at_x(csv("rf_insertion_only_rf_moment_arm.csv"), "y", angle),
                 s.moment_arm(rf, knee));
  }
  // Along the sartorius path RF flexes the knee at 60 degrees of flexion.
  const Json summary = json("rectus_femoris_transfer.json");
  EXPECT_LT(summary["sartorius_path"]["at"]["knee_-60"]["rf_moment_arm"].get<double>(), 0.0);
  EXPECT_GT(summary["pre"]["at"]["knee_-60"]["rf_moment_arm"].get<double>(), 0.0);
}

TEST_F(Procedure, TendonSensitivity) {
  std::vector<std::string> files = {"tendon_sensitivity.json"};
  for (const char* mu : {"MEDGAS", "RF", "SEMITEN", "GRA"}) {
    for (const char* c :
         {"nominal", "tendon_plus5", "tendon_minus5", "fiber_plus5", "fiber_minus5"}) {
      files.push_back(std::string("sensitivity_") + mu + "_" + c + ".csv");
    }
  }
  run("tendon_sensitivity", files);
  const Json summary = json("tendon_sensitivity.json");
  const Model original = nominal();

  struct Case {
    const char* muscle;
    const char* coordinate;
    double from, to;
    const char* condition;
    Operation op;
  };
  const std::vector<Case> cases = {
      {"MEDGAS", "ankle_angle", -40, 30, "tendon_plus5",
       ChangeTendonLength{"MEDGAS", 5.0, LengthUnit::Percent}},
      {"RF", "knee_angle", -90, 0, "fiber_minus5",
       ChangeFiberLength{"RF", -5.0, LengthUnit::Percent}},
      {"SEMITEN", "knee_angle", -90, 0, "tendon_minus5",
       ChangeTendonLength{"SEMITEN", -5.0, LengthUnit::Percent}},
  };
  for (const Case& c : cases) {
    Model model = original;
    apply(model, original, c.op);
    const State pose = evaluated(model, {});
    SweepRequest request;
    request.coordinate = model.find_coordinate(c.coordinate);
    request.from = degrees_to_radians(c.from);
    request.to = degrees_to_radians(c.to);
    request.step = degrees_to_radians(1.0);
    request.quantity = Quantity::ActiveForce;
    request.muscles = {model.find_muscle(c.muscle)};
    const SweepResult curve = sweep(model, pose, request);
    const Peak peak = peak_of(curve.x, curve.curves.at(0));
    const Json entry = summary[c.muscle]["conditions"][c.condition];
    SCOPED_TRACE(std::string(c.muscle) + " " + c.condition);
    expect_close(entry["peak_active_force"].get<double>(), peak.value);
    EXPECT_NEAR(entry["peak_angle"].get<double>(), radians_to_degrees(peak.x), 1e-9);
    const auto table =
        csv(std::string("sensitivity_") + c.muscle + "_" + c.condition + ".csv");
    expect_close(at_x(table, "y", radians_to_degrees(curve.x[10])), curve.curves.at(0)[10]);
  }
  // The nominal peak changes by nothing.
  EXPECT_EQ(summary["GRA"]["conditions"]["nominal"]["peak_change_percent"].get<double>(), 0.0);
}

}  // namespace
}  // namespace reconsim
