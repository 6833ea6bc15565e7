// The osteotomy procedures in scripts/: chiari_osteotomy.lua,
// femoral_derotation.lua and varus_osteotomy.lua run, write what they promise, the same
// bytes twice, and the engine's own numbers (the same cuts made here in C++ through
// apply_operation(Osteotomy)); and Chapter 6's finding holds: a steeper Chiari cut
// shortens the gluteus medius and lowers its abduction moment.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "ScriptProcedureTest.h"
#include "common/TestPaths.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/model/Units.h"
#include "reconsim/script/ScriptRunner.h"
#include "reconsim/surgery/Operation.h"

namespace reconsim {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;


Eigen::Vector3d vec(const Json& j) {
  return Eigen::Vector3d(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>());
}

Model nominal() {
  return load_model(test::shipped_model_dir()).model;
}

// A state at a pose in degrees (the other coordinates at 0), evaluated.
State evaluated(const Model& model, const std::map<std::string, double>& degrees) {
  State state(model);
  for (std::size_t c = 0; c < state.q.size(); ++c) state.q[c] = 0.0;
  for (const auto& [name, value] : degrees) {
    state.q[model.find_coordinate(name)] = degrees_to_radians(value);
  }
  evaluate_pose(model, state);
  return state;
}

// The summed moment of `muscles` about `coordinate`, times `sign`.
double moment(const Model& model, const State& state, const std::vector<std::string>& muscles,
              const std::string& coordinate, ForcePart part, double sign) {
  double sum = 0.0;
  for (const auto& mu : muscles) {
    sum += muscle_moment(state, model.find_muscle(mu), model.find_coordinate(coordinate), part);
  }
  return sign * sum;
}

void expect_close(double actual, double expected) {
  EXPECT_NEAR(actual, expected, 1e-9 * std::max(1.0, std::abs(expected)));
}

// The Chiari cut of scripts/chiari_osteotomy.lua (its header gives the geometry).
Osteotomy chiari(const Json& landmarks, double ang_deg, double dis, double rot_deg) {
  const double a = degrees_to_radians(ang_deg);
  Osteotomy op;
  op.segment = "pelvis";
  op.point = vec(landmarks.at("cut_point"));
  op.normal = Eigen::Vector3d(0.0, std::cos(a), std::sin(a));
  op.moving = Osteotomy::Moving::Distal;
  op.translation = Eigen::Vector3d(0.0, dis * std::sin(a), -dis * std::cos(a));
  op.axis = Eigen::Vector3d::UnitY();
  op.angle = degrees_to_radians(rot_deg);
  op.pivot = vec(landmarks.at("sacroiliac_joint"));
  op.new_segment = "pelvis_distal";
  op.new_joint = "chiari";
  return op;
}

const std::vector<std::string> kGluteusMedius = {"GMED1", "GMED2", "GMED3"};

class OsteotomyProcedure : public test::ScriptProcedureTest {};

TEST_F(OsteotomyProcedure, ChiariSteeperCutLowersGluteusMediusMoment) {
  run("chiari_osteotomy",
      {"chiari_pre.csv", "chiari_post.csv", "chiari_family_angulation.csv",
       "chiari_family_displacement.csv", "chiari_family_rotation.csv", "chiari_osteotomy.json"});
  const Json summary = json("chiari_osteotomy.json");
  const Model original = nominal();

  // The script's presurgery gluteus medius moment is the engine's (abduction positive).
  const State pre = evaluated(original, {});
  const double pre_gmed =
      moment(original, pre, kGluteusMedius, "hip_adduction", ForcePart::Active, -1.0);
  expect_close(summary["pre_anatomical"]["gluteus_medius"].get<double>(), pre_gmed);
  EXPECT_GT(pre_gmed, 0.0);

  // The angulation family at a fixed displacement and rotation, from the sweep.
  for (const double dis : {0.01, 0.02, 0.03}) {
    std::map<double, double> by_angulation;  // ang (deg) -> post gluteus medius moment
    for (const Json& t : summary["sweep"]) {
      if (t["dis"].get<double>() == dis && t["rot"].get<double>() == 0.0) {
        by_angulation[t["ang"].get<double>()] = t["gluteus_medius"].get<double>();
      }
    }
    ASSERT_GE(by_angulation.size(), 3u) << "dis " << dis;
    std::ostringstream values;
    values << "post-surgery gluteus medius abduction moment at the anatomical position, dis "
           << dis * 1000 << " mm, rot 0 (pre " << pre_gmed << " N m):";
    double previous = NAN;
    for (const auto& [ang, gmed] : by_angulation) {
      values << "  ang " << ang << " deg: " << gmed << " N m";
      EXPECT_TRUE(std::isfinite(gmed)) << ang;
      if (!std::isnan(previous)) {
        EXPECT_LT(gmed, previous) << "ang " << ang << " deg, dis " << dis;
      }
      previous = gmed;
    }
    std::cout << values.str() << "\n";
    EXPECT_LT(by_angulation.rbegin()->second, 0.9 * by_angulation.begin()->second);
  }

  // A technique of the sweep made in C++: the same moment, and the fibers shortened
  // (section 6.5: a steep cut brings the insertion toward the origin).
  for (const double ang : {0.0, 30.0}) {
    Model model = original;
    const Osteotomy op = chiari(summary["landmarks"], ang, 0.02, 10.0);
    validate(model, original, op);
    apply_operation(model, original, op);
    const State post = evaluated(model, {});
    const double gmed =
        moment(model, post, kGluteusMedius, "hip_adduction", ForcePart::Active, -1.0);
    bool found = false;
    for (const Json& t : summary["sweep"]) {
      if (t["ang"].get<double>() == ang && t["dis"].get<double>() == 0.02 &&
          t["rot"].get<double>() == 10.0) {
        expect_close(t["gluteus_medius"].get<double>(), gmed);
        found = true;
      }
    }
    EXPECT_TRUE(found) << ang;
    if (ang == 30.0) {
      const int gmed2 = model.find_muscle("GMED2");
      EXPECT_LT(post.muscles[gmed2].muscle_tendon_length, pre.muscles[gmed2].muscle_tendon_length);
    }
  }

  // The example technique: its procedure records the cut, and the moment falls.
  const Json& example = summary["example"]["technique"];
  EXPECT_NE(summary["procedure"].get<std::string>().find("m:osteotomy{segment = \"pelvis\""),
            std::string::npos);
  EXPECT_LT(summary["example"]["post"]["abduction_0"]["gluteus_medius"].get<double>(),
            summary["example"]["pre"]["abduction_0"]["gluteus_medius"].get<double>())
      << "ang " << example["ang"] << " dis " << example["dis"];
}

// A cut of the femur normal to the shaft axis of the scripts' landmarks, the distal
// fragment turned `angle_deg` about `axis` through `point`.
Osteotomy femoral_cut(const Json& landmarks, const Eigen::Vector3d& point,
                      const Eigen::Vector3d& axis, double angle_deg, const std::string& joint) {
  Osteotomy op;
  op.segment = "femur";
  op.point = point;
  op.normal = vec(landmarks.at("shaft_axis"));
  op.moving = Osteotomy::Moving::Distal;
  op.axis = axis;
  op.angle = degrees_to_radians(angle_deg);
  op.pivot = point;
  op.new_segment = "femur_distal";
  op.new_joint = joint;
  return op;
}

double length(const Model& model, const State& state, const std::string& muscle) {
  return state.muscles[model.find_muscle(muscle)].muscle_tendon_length;
}

TEST_F(OsteotomyProcedure, FemoralDerotation) {
  run("femoral_derotation", {"derotation_pre_hip_inrot.csv", "derotation_pre_hip_extrot.csv",
                             "derotation_ext20_hip_inrot.csv", "derotation_ext20_hip_extrot.csv",
                             "femoral_derotation.json"});
  const Json summary = json("femoral_derotation.json");
  const Json& landmarks = summary["landmarks"];
  const Eigen::Vector3d axis = vec(landmarks["shaft_axis"]);
  EXPECT_NEAR(axis.norm(), 1.0, 1e-12);
  const Model original = nominal();
  const State pre = evaluated(original, {});
  for (const int d : {10, 20, 30}) {
    const Json& result = summary["derotations"]["ext" + std::to_string(d)];
    Model model = original;
    const Osteotomy op =
        femoral_cut(landmarks, vec(landmarks["shaft_top"]), axis, -d, "derotation");
    validate(model, original, op);
    apply_operation(model, original, op);
    const State post = evaluated(model, {});
    // Gracilis inserts on the tibia: it goes with the leg and its length changes as
    // the engine says; gluteus medius inserts above the cut and keeps its length.
    expect_close(result["length_change_m"]["GRA"].get<double>(),
                 length(model, post, "GRA") - length(original, pre, "GRA"));
    EXPECT_NE(length(model, post, "GRA"), length(original, pre, "GRA"));
    EXPECT_FALSE(result["length_change_m"].contains("GMED2"));
    EXPECT_EQ(length(model, post, "GMED2"), length(original, pre, "GMED2"));
    // The external rotators all insert above the cut: their moment is unchanged.
    expect_close(result["moments_at_rotation_0"]["hip_extrot"].get<double>(),
                 summary["pre"]["hip_extrot"].get<double>());
    EXPECT_EQ(result["anteversion_change_deg"].get<double>(), -d);
  }
}

TEST_F(OsteotomyProcedure, VarusOsteotomy) {
  run("varus_osteotomy",
      {"varus_pre.csv", "varus_10.csv", "varus_20.csv", "varus_30.csv", "varus_osteotomy.json"});
  const Json summary = json("varus_osteotomy.json");
  const Json& landmarks = summary["landmarks"];
  const Model original = nominal();
  const State pre = evaluated(original, {});
  const double pre0 = summary["pre"]["moments_at_abduction_0"].get<double>();
  const std::vector<std::string> abductors = {"GMED1", "GMED2", "GMED3", "GMIN1",
                                              "GMIN2", "GMIN3", "TFL"};
  expect_close(pre0, moment(original, pre, abductors, "hip_adduction", ForcePart::Active, -1.0));
  double previous = pre0;
  for (const int v : {10, 20, 30}) {
    const Json& result = summary["varus"]["varus_" + std::to_string(v)];
    Model model = original;
    const Osteotomy op =
        femoral_cut(landmarks, vec(landmarks["cut_point"]), Eigen::Vector3d::UnitX(), v, "varus");
    validate(model, original, op);
    apply_operation(model, original, op);
    // TFL runs to the tibia: its length change is the engine's.
    const State post = evaluated(model, {});
    expect_close(result["length_change_m"]["TFL"].get<double>(),
                 length(model, post, "TFL") - length(original, pre, "TFL"));
    // With the shaft realigned (the hip abducted by V) the abductors' moment is the
    // engine's and falls as the varus grows.
    const State realigned = evaluated(model, {{"hip_adduction", -v}});
    const double moment_realigned =
        moment(model, realigned, abductors, "hip_adduction", ForcePart::Active, -1.0);
    expect_close(result["shaft_realigned"]["moment"].get<double>(), moment_realigned);
    EXPECT_LT(moment_realigned, previous) << "varus " << v;
    previous = moment_realigned;
  }
}

}  // namespace
}  // namespace reconsim
