// bench_osteotomy: Chapter 6's Chiari pelvic osteotomy sweep, on one core.
//   BM_ChiariSweep      the full three-parameter sweep: 11 angulations (0..50 deg) x 7
//                       medial displacements (0..30 mm) x 7 internal rotations (0..30 deg)
//                       = 539 techniques, each cut through apply_operation(Osteotomy) on
//                       a copy of the shipped model, then the abductor group's moment
//                       (GMED1-3, GMIN1-3, TFL; active, about hip_adduction) at each of
//                       31 hip abduction angles (-14..46 deg)            (target < 1 s)
//   BM_ChiariTechnique  one technique of it: copy, cut, plan, 31 angles
// The cut is the one of scripts/chiari_osteotomy.lua (its header gives the geometry and
// the landmarks' sources); keep the two in step.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "reconsim/io/ModelReader.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/model/Units.h"
#include "reconsim/surgery/Operation.h"

namespace {

using reconsim::degrees_to_radians;

const reconsim::Model& shipped() {
  static const reconsim::Model m =
      reconsim::load_model(std::string(RECONSIM_SOURCE_DIR) + "/resources/models/lower_limb_1990")
          .model;
  return m;
}

// Landmarks in the pelvis frame (metres), as in scripts/chiari_osteotomy.lua.
const Eigen::Vector3d kCutPoint(-0.0707, -0.0400, 0.1010);
const Eigen::Vector3d kSacroiliac(-0.1280, 0.0385, 0.0500);
// Pelvis path points on the sacrum and spine that the real cut never reaches.
struct SpinePoint {
  const char* muscle;
  int index;  // 0-based
  Eigen::Vector3d position;
};
const SpinePoint kSpinePoints[] = {{"GMAX3", 0, {-0.1556, -0.0314, 0.0058}},
                                   {"PERI", 0, {-0.1396, 0.0003, 0.0235}},
                                   {"PSOAS", 0, {-0.0647, 0.0887, 0.0289}}};

constexpr int kAngulations = 11, kDisplacements = 7, kRotations = 7, kAbductionAngles = 31;

struct Technique {
  double ang_deg, dis_m, rot_deg;
};

std::vector<Technique> full_grid() {
  std::vector<Technique> grid;
  for (int a = 0; a < kAngulations; ++a) {
    for (int d = 0; d < kDisplacements; ++d) {
      for (int r = 0; r < kRotations; ++r) grid.push_back({5.0 * a, 0.005 * d, 5.0 * r});
    }
  }
  return grid;
}

std::vector<int> abductors(const reconsim::Model& model) {
  std::vector<int> indices;
  for (const char* mu : {"GMED1", "GMED2", "GMED3", "GMIN1", "GMIN2", "GMIN3", "TFL"}) {
    indices.push_back(model.find_muscle(mu));
  }
  return indices;
}

// Cuts a copy of the shipped model with `t` and returns the abductors' moment
// (abduction positive, N m) summed over the abduction angles; `curve` gets each.
double technique_moments(const Technique& t, std::vector<double>& curve) {
  const reconsim::Model& original = shipped();
  reconsim::Model model = original;
  const double a = degrees_to_radians(t.ang_deg);
  reconsim::Osteotomy op;
  op.segment = "pelvis";
  op.point = kCutPoint;
  op.normal = Eigen::Vector3d(0.0, std::cos(a), std::sin(a));
  op.moving = reconsim::Osteotomy::Moving::Distal;
  op.translation = Eigen::Vector3d(0.0, t.dis_m * std::sin(a), -t.dis_m * std::cos(a));
  op.axis = Eigen::Vector3d::UnitY();
  op.angle = degrees_to_radians(t.rot_deg);
  op.pivot = kSacroiliac;
  op.new_segment = "pelvis_distal";
  op.new_joint = "chiari";
  reconsim::validate(model, original, op);
  reconsim::apply_operation(model, original, op);
  for (const SpinePoint& p : kSpinePoints) {
    if (op.normal.dot(p.position - kCutPoint) < 0.0) {  // went with the fragment
      const reconsim::SetPointSegment back{p.muscle, p.index, "pelvis"};
      reconsim::apply_operation(model, original, back);
    }
  }

  const std::vector<int> muscles = abductors(model);
  const int adduction = model.find_coordinate("hip_adduction");
  reconsim::State state(model);
  for (double& q : state.q) q = 0.0;
  double sum = 0.0;
  curve.resize(kAbductionAngles);
  for (int i = 0; i < kAbductionAngles; ++i) {
    state.q[adduction] = -degrees_to_radians(-14.0 + 2.0 * i);
    reconsim::evaluate_muscles(model, muscles, state);
    curve[i] = -reconsim::total_moment(state, muscles, adduction, reconsim::ForcePart::Active);
    sum += curve[i];
  }
  return sum;
}

void BM_ChiariSweep(benchmark::State& bench) {
  const std::vector<Technique> grid = full_grid();
  std::vector<double> curve;
  double lowest_at_anatomical = 0.0;
  for (auto _ : bench) {
    double total = 0.0;
    lowest_at_anatomical = INFINITY;
    for (const Technique& t : grid) {
      total += technique_moments(t, curve);
      lowest_at_anatomical = std::min(lowest_at_anatomical, curve[7]);  // abduction 0
    }
    benchmark::DoNotOptimize(total);
  }
  bench.counters["techniques"] = static_cast<double>(grid.size());
  bench.counters["angles"] = kAbductionAngles;
  bench.counters["min_moment_at_0_Nm"] = lowest_at_anatomical;
}
BENCHMARK(BM_ChiariSweep)->Unit(benchmark::kMillisecond);

void BM_ChiariTechnique(benchmark::State& bench) {
  std::vector<double> curve;
  for (auto _ : bench) {
    benchmark::DoNotOptimize(technique_moments({30.0, 0.015, 10.0}, curve));
  }
}
BENCHMARK(BM_ChiariTechnique)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
