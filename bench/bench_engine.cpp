// bench_engine: evaluating the shipped 1990 lower-limb model, on one core.
//   BM_FullPose           kinematics, all 44 muscles' lengths, moment arms about all 7
//                         coordinates and equilibrium forces            (target < 10 us)
//   BM_SweepTotalMoment   200 points of the total moment of all muscles about the knee
//                                                                        (target < 2 ms)
//   BM_FullPoseRajagopal  OpenSim's Rajagopal 2016 (../shared/data), its right leg:
//                         kinematics, the wrapped lengths of its 40 muscles, their moment
//                         arms about every coordinate they cross and their equilibrium
//                         forces                                          (target < 40 us)
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <numeric>
#include <random>

#include "reconsim/io/ModelReader.h"
#include "reconsim/io/OsimReader.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/model/Sweep.h"
#include "reconsim/model/Units.h"

namespace {

const reconsim::Model& model() {
  static const reconsim::Model m =
      reconsim::load_model(std::string(RECONSIM_SOURCE_DIR) + "/resources/models/lower_limb_1990")
          .model;
  return m;
}

// Poses spread over every coordinate's range, so the solver and the spline
// look-ups see varied input.
std::vector<std::vector<double>> random_poses(std::size_t count) {
  std::mt19937 random(1990);
  std::vector<std::vector<double>> poses(count);
  for (auto& q : poses) {
    for (const reconsim::Coordinate& c : model().coordinates) {
      q.push_back(std::uniform_real_distribution<double>(c.range_min, c.range_max)(random));
    }
  }
  return poses;
}

void BM_FullPose(benchmark::State& bench) {
  const auto poses = random_poses(256);
  reconsim::State state(model());
  reconsim::evaluate_pose(model(), state);
  std::size_t i = 0;
  for (auto _ : bench) {
    state.q = poses[i++ & 255];  // same size: no allocation
    reconsim::evaluate_pose(model(), state);
    benchmark::DoNotOptimize(state.muscles.data());
  }
}
BENCHMARK(BM_FullPose)->Unit(benchmark::kMicrosecond);

void BM_SweepTotalMoment(benchmark::State& bench) {
  reconsim::State pose(model());
  reconsim::SweepRequest request;
  request.coordinate = model().find_coordinate("knee_angle");
  request.from = reconsim::degrees_to_radians(-90);
  request.to = 0;
  request.step = (request.to - request.from) / 199;  // 200 points
  request.quantity = reconsim::Quantity::Moment;
  request.muscles.resize(model().muscles.size());
  std::iota(request.muscles.begin(), request.muscles.end(), 0);
  request.sum = true;
  for (auto _ : bench) {
    const reconsim::SweepResult result = reconsim::sweep(model(), pose, request);
    benchmark::DoNotOptimize(result.curves[0].data());
  }
}
BENCHMARK(BM_SweepTotalMoment)->Unit(benchmark::kMillisecond);

// Rajagopal 2016 from the shared data beside the checkout; empty when it is absent.
const reconsim::Model* rajagopal() {
  static const std::unique_ptr<reconsim::Model> m = []() -> std::unique_ptr<reconsim::Model> {
    const std::string path =
        std::string(RECONSIM_SOURCE_DIR) + "/../shared/data/opensim-models/Rajagopal2016.osim";
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error)) return nullptr;
    return std::make_unique<reconsim::Model>(reconsim::read_osim(path).model);
  }();
  return m.get();
}

void BM_FullPoseRajagopal(benchmark::State& bench) {
  const reconsim::Model* model = rajagopal();
  if (!model) {
    bench.SkipWithError("no ../shared/data/opensim-models/Rajagopal2016.osim");
    return;
  }
  std::vector<int> right_leg;
  for (int m = 0; m < static_cast<int>(model->muscles.size()); ++m) {
    const std::string& name = model->muscles[m].name;
    if (name.size() > 2 && name.compare(name.size() - 2, 2, "_r") == 0) right_leg.push_back(m);
  }
  // Poses over the free coordinates' ranges; locked ones and the coupled patella
  // coordinates (whose range is unbounded) stay at their defaults.
  std::mt19937 random(2016);
  std::vector<std::vector<double>> poses(256);
  for (auto& q : poses) {
    for (const reconsim::Coordinate& c : model->coordinates) {
      const bool free = !c.locked && c.range_max - c.range_min < 100;
      q.push_back(free ? std::uniform_real_distribution<double>(c.range_min, c.range_max)(random)
                       : c.default_value);
    }
  }
  reconsim::State state(*model);
  reconsim::evaluate_muscles(*model, right_leg, state);
  std::size_t i = 0;
  for (auto _ : bench) {
    state.q = poses[i++ & 255];
    reconsim::evaluate_muscles(*model, right_leg, state);
    benchmark::DoNotOptimize(state.muscles.data());
  }
}
BENCHMARK(BM_FullPoseRajagopal)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
