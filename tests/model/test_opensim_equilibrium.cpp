// The isometric equilibrium of every muscle of five OpenSim models against OpenSim
// 4.6's own (../shared/data/opensim-ref, at activation 1 with zero speeds): each
// model read with the project's .osim reader, each muscle solved at OpenSim's own
// muscle-tendon length (so the check is of the muscle models alone, not of the
// paths), and the parameters the reader builds checked against OpenSim's. Millard
// 2012 (Rajagopal 2016), Thelen 2003 (arm26, leg6dof9musc, gait2392) and the
// curves in the file (the wrist's Schutte 1993 muscles). Skips without the data.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "common/TestPaths.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/io/ModelWriter.h"
#include "reconsim/io/OsimReader.h"
#include "reconsim/io/OsimWriter.h"
#include "reconsim/model/MuscleTendon.h"
#include "reconsim/model/muscles/MuscleModel.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string ref_dir() { return test::shared_data_dir() + "/opensim-ref"; }
std::string model_dir() { return test::shared_data_dir() + "/opensim-models"; }

// OpenSim's properties of a muscle as ours are named: a curve object's as
// "Curve.property"; flags as 0 or 1; unset optional properties (empty lists) as NaN.
std::map<std::string, double> flattened(const json& properties, const std::string& prefix = "") {
  std::map<std::string, double> out;
  for (auto it = properties.begin(); it != properties.end(); ++it) {
    const json& v = it.value();
    if (v.is_object() && v.contains("properties")) {
      const auto inner = flattened(v["properties"], prefix + it.key() + ".");
      out.insert(inner.begin(), inner.end());
    } else if (v.is_boolean()) {
      out[prefix + it.key()] = v.get<bool>() ? 1.0 : 0.0;
    } else if (v.is_number()) {
      out[prefix + it.key()] = v.get<double>();
    } else if (v.is_array() && v.empty()) {
      out[prefix + it.key()] = std::nan("");
    }
  }
  return out;
}

std::vector<double> numbers_of(const std::string& text) {  // "(1 2 3)"
  std::string t = text;
  std::replace(t.begin(), t.end(), '(', ' ');
  std::replace(t.begin(), t.end(), ')', ' ');
  std::istringstream in(t);
  std::vector<double> out;
  for (double v; in >> v;) out.push_back(v);
  return out;
}

struct Worst {
  double value = 0.0;
  std::string where;
  void take(double error, const std::string& at) {
    if (error > value) {
      value = error;
      where = at;
    }
  }
};

void expect_parameters(const Model& model, int m, const json& params, const std::string& name) {
  const Muscle& muscle = model.muscles[m];
  const MuscleTendonParameters p = MuscleTendonParameters::of(model, m);
  auto same = [&](double ours, const json& theirs, const char* what) {
    EXPECT_NEAR(ours, theirs.get<double>(), 1e-15 * std::abs(theirs.get<double>()))
        << name << " " << what;
  };
  same(p.max_force, params["max_isometric_force"], "max_isometric_force");
  same(p.optimal_fiber_length, params["optimal_fiber_length"], "optimal_fiber_length");
  same(p.tendon_slack_length, params["tendon_slack_length"], "tendon_slack_length");
  same(p.pennation_angle, params["pennation_angle_at_optimal"], "pennation_angle_at_optimal");
  const std::string kind = params["class"];
  const auto theirs = flattened(params["properties"]);
  if (!is_muscle_model_kind(kind)) {  // the curves are the file's functions
    ASSERT_FALSE(muscle.model) << name;
    const std::pair<const char*, MuscleCurve> curves[] = {
        {"tendon_force_length_curve", MuscleCurve::TendonForceLength},
        {"active_force_length_curve", MuscleCurve::ActiveForceLength},
        {"passive_force_length_curve", MuscleCurve::PassiveForceLength}};
    for (const auto& [element, curve] : curves) {
      const json& f = params["properties"][element]["properties"];
      ASSERT_TRUE(p.tendon_force_length && p.active_force_length && p.passive_force_length);
      const ScalarFunction& ours = *muscle.curve(curve);
      EXPECT_EQ(ours.x(), numbers_of(f["x"])) << name << " " << element;
      EXPECT_EQ(ours.y(), numbers_of(f["y"])) << name << " " << element;
    }
    return;
  }
  ASSERT_TRUE(muscle.model) << name;
  EXPECT_EQ(std::string(muscle.model->kind()), kind) << name;
  const MuscleModelProperties ours = muscle.model->properties();
  for (const auto& [property, value] : ours) {
    const auto it = theirs.find(property);
    ASSERT_NE(it, theirs.end()) << name << ": OpenSim has no " << property;
    EXPECT_EQ(value, it->second) << name << " " << property;
  }
  // An optional property OpenSim leaves unset is unset here too.
  for (const auto& [property, value] : theirs) {
    if (std::isnan(value)) {
      EXPECT_FALSE(has_property(ours, property)) << name << " " << property;
    }
  }
}

void expect_equilibria_match(const std::string& file) {
  const std::string ref_path = ref_dir() + "/" + file + "_public.json";
  const std::string model_path = model_dir() + "/" + file + ".osim";
  if (!fs::exists(ref_path) || !fs::exists(model_path)) GTEST_SKIP() << "no " << ref_path;
  std::ifstream in(ref_path);
  const json ref = json::parse(in);
  const Model model = read_osim(model_path).model;

  Worst force, fiber, pennation, tendon;
  int checked = 0;
  for (const auto& [name, params] : ref["muscle_params"].items()) {
    const int m = model.find_muscle(name);
    ASSERT_GE(m, 0) << name;
    expect_parameters(model, m, params, name);
    MuscleTendonParameters p = MuscleTendonParameters::of(model, m);
    p.activation = 1.0;
    EquilibriumGuess guess;  // as a pose's evaluation solves: from the table's start
    guess.reset(p);
    for (const json& pose : ref["poses"]) {
      const json& r = pose["muscles"][name];
      const double lmt = r["length"];
      const MuscleTendonEquilibrium e = solve_isometric(p, lmt);
      const MuscleTendonEquilibrium started = solve_isometric(p, lmt, &guess);
      EXPECT_NEAR(started.fiber_length, e.fiber_length, 1e-8) << name;
      EXPECT_NEAR(started.tendon_force, e.tendon_force, 1e-6 * p.max_force) << name;
      EXPECT_EQ(started.fiber_at_minimum, e.fiber_at_minimum) << name;
      const std::string at = name + " at pose " + std::to_string(pose["index"].get<int>());
      const double ft = r["tendon_force"];
      const double force_error = std::abs(e.tendon_force - ft);
      EXPECT_LE(force_error, std::max(0.5, 1e-3 * std::abs(ft))) << at;
      EXPECT_NEAR(e.fiber_length, r["fiber_length"].get<double>(), 1e-5) << at;
      EXPECT_NEAR(e.pennation_angle, r["pennation"].get<double>(), 1e-5) << at;
      EXPECT_NEAR(e.tendon_length, r["tendon_length"].get<double>(), 1e-5) << at;
      if (p.model) {
        EXPECT_EQ(e.fiber_at_minimum, r.value("fiber_at_min_length", false)) << at;
        EXPECT_NEAR(e.active_fiber_force, r["active_fiber_force"].get<double>(),
                    std::max(0.5, 1e-3 * std::abs(r["active_fiber_force"].get<double>())))
            << at;
        EXPECT_NEAR(e.passive_fiber_force, r["passive_fiber_force"].get<double>(),
                    std::max(0.5, 1e-3 * std::abs(r["passive_fiber_force"].get<double>())))
            << at;
      }
      force.take(force_error, at);
      fiber.take(std::abs(e.fiber_length - r["fiber_length"].get<double>()), at);
      pennation.take(std::abs(e.pennation_angle - r["pennation"].get<double>()), at);
      tendon.take(std::abs(e.tendon_length - r["tendon_length"].get<double>()), at);
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
  std::cout << file << ": " << checked << " muscle-poses; worst tendon force " << force.value
            << " N (" << force.where << "), fiber length " << fiber.value << " m ("
            << fiber.where << "), pennation " << pennation.value << " rad (" << pennation.where
            << "), tendon length " << tendon.value << " m (" << tendon.where << ")\n";
}

TEST(OpenSimEquilibrium, Rajagopal2016Millard2012MusclesMatchOpenSim) {
  expect_equilibria_match("Rajagopal2016");
}
TEST(OpenSimEquilibrium, Arm26Thelen2003MusclesMatchOpenSim) { expect_equilibria_match("arm26"); }
TEST(OpenSimEquilibrium, Leg6Dof9MuscThelen2003MusclesMatchOpenSim) {
  expect_equilibria_match("leg6dof9musc");
}
TEST(OpenSimEquilibrium, Gait2392Thelen2003MusclesMatchOpenSim) {
  expect_equilibria_match("gait2392_simbody");
}
TEST(OpenSimEquilibrium, WristSchutte1993MusclesOnTheFilesCurvesMatchOpenSim) {
  expect_equilibria_match("wrist");
}

// A model read and written back as .osim keeps each muscle's class and every
// property of its model, so it gives the same equilibria; written as SIMM files
// (which only hold curves) its muscles are their curves sampled, and the file says so.
TEST(OpenSimEquilibrium, MuscleModelsSurviveWritingAndReadingBack) {
  const std::string path = model_dir() + "/arm26.osim";
  if (!fs::exists(path)) GTEST_SKIP() << "no " << path;
  Model model = read_osim(path).model;
  ASSERT_GE(model.muscles.size(), 3u);
  // Thelen's muscles as read, and two made Millard's, one with a rigid tendon.
  model.muscles[0].model = make_muscle_model(
      "Millard2012EquilibriumMuscle", {{"ignore_tendon_compliance", 1.0},
                                       {"ActiveForceLengthCurve.minimum_value", 0.0},
                                       {"TendonForceLengthCurve.strain_at_one_norm_force", 0.06}});
  model.muscles[1].model = make_muscle_model(
      "Millard2012EquilibriumMuscle", {{"FiberForceLengthCurve.stiffness_at_low_force", 0.3},
                                       {"FiberForceLengthCurve.stiffness_at_one_norm_force", 4.0},
                                       {"FiberForceLengthCurve.curviness", 0.6}});
  const fs::path dir = test::fresh_test_dir("muscle_models_round_trip");
  const std::string written = (dir / "written.osim").string();
  export_osim(model, written);
  const Model back = read_osim(written).model;
  ASSERT_EQ(back.muscles.size(), model.muscles.size());
  for (std::size_t m = 0; m < model.muscles.size(); ++m) {
    const Muscle& a = model.muscles[m];
    const Muscle& b = back.muscles[m];
    ASSERT_TRUE(a.model && b.model) << a.name;
    EXPECT_EQ(std::string(a.model->kind()), b.model->kind()) << a.name;
    EXPECT_EQ(a.model->properties(), b.model->properties()) << a.name;
    const MuscleTendonParameters pa = MuscleTendonParameters::of(model, static_cast<int>(m));
    const MuscleTendonParameters pb = MuscleTendonParameters::of(back, static_cast<int>(m));
    for (double stretch : {0.9, 1.0, 1.1, 1.3}) {
      const double lmt = stretch * (pa.tendon_slack_length + pa.optimal_fiber_length);
      EXPECT_EQ(solve_isometric(pa, lmt).tendon_force, solve_isometric(pb, lmt).tendon_force)
          << a.name;
    }
  }
  EXPECT_EQ(std::string(back.muscles[0].model->kind()), "Millard2012EquilibriumMuscle");
  EXPECT_EQ(std::string(back.muscles[2].model->kind()), "Thelen2003Muscle");
  // SIMM's muscle file holds curves only: the muscles come back as their curves.
  std::ostringstream msl;
  write_muscle_file(model, msl);
  EXPECT_NE(msl.str().find(model.muscles[0].name + " is a Millard2012EquilibriumMuscle muscle"),
            std::string::npos);
  EXPECT_NE(msl.str().find(model.muscles[2].name + " is a Thelen2003Muscle muscle"),
            std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace reconsim
