// bench_io: reading SIMM files.
//   BM_ReadDefaultModel   the shipped 1990 model, joint and muscle file (target < 5 ms)
//   BM_ReadLargeMuscleFile a generated muscle file of about 20 MB   (target >= 20 MB/s)
//   BM_WalkThroughShippedModel OpenSim's walk (211 frames, ../shared/data) through the shipped
//                          model's right leg: every muscle's length and moment arms per frame
//   BM_WalkThroughGait2392 the same walk through gait2392 itself (92 muscles)
//   BM_ImportGait2392      reading gait2392_simbody.osim           (target < 100 ms)
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "reconsim/io/CoordinateMapping.h"
#include "reconsim/io/JointFileReader.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/io/MotionFile.h"
#include "reconsim/io/MuscleFileReader.h"
#include "reconsim/model/Kinematics.h"
#include "reconsim/model/MusclePath.h"

namespace {

const std::string kModel = std::string(RECONSIM_SOURCE_DIR) + "/resources/models/lower_limb_1990";

void BM_ReadDefaultModel(benchmark::State& state) {
  for (auto _ : state) {
    reconsim::LoadedModel loaded = reconsim::load_model(kModel);
    benchmark::DoNotOptimize(loaded.model.muscles.data());
  }
}
BENCHMARK(BM_ReadDefaultModel)->Unit(benchmark::kMillisecond);

// Many copies of the shipped muscles under new names: realistic token mix.
std::string make_large_muscle_file(std::size_t target_bytes) {
  std::ifstream in(kModel + "/lower_limb_1990.msl");
  std::stringstream whole;
  whole << in.rdbuf();
  const std::string text = whole.str();
  const std::size_t first_muscle = text.find("beginmuscle GMED1");
  const std::string header = text.substr(0, first_muscle);
  const std::string body = text.substr(first_muscle);
  std::string out = header;
  for (int copy = 0; out.size() < target_bytes; ++copy) {
    std::string renamed = body;
    const std::string suffix = "_" + std::to_string(copy);
    for (std::size_t at = 0; (at = renamed.find("beginmuscle ", at)) != std::string::npos;) {
      at += 12;
      const std::size_t end = renamed.find_first_of(" \t\n", at);
      renamed.insert(end, suffix);
    }
    out += renamed;
  }
  return out;
}

void BM_ReadLargeMuscleFile(benchmark::State& state) {
  const reconsim::JointFileResult joints =
      reconsim::read_joint_file(kModel + "/lower_limb_1990.jnt");
  const std::string path =
      (std::filesystem::temp_directory_path() / "reconsim_bench_large.msl").string();
  const std::string text = make_large_muscle_file(20u << 20);
  std::ofstream(path, std::ios::binary) << text;
  for (auto _ : state) {
    reconsim::Model model = joints.model;
    reconsim::read_muscle_file(path, joints.dialect, model);
    benchmark::DoNotOptimize(model.muscles.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(text.size()));
  std::filesystem::remove(path);
}
BENCHMARK(BM_ReadLargeMuscleFile)->Unit(benchmark::kMillisecond)->Iterations(3);

// What `reconsim motion MODEL walk.mot --quantity muscle_tendon_length` and a moment-arm plot along the
// walk cost: per frame the mapped coordinates are set, the kinematics and partial velocities
// updated, and each muscle's length and moment arms about every coordinate found in one pass
// along its path. Reading the motion is outside the loop (BM_ReadDefaultModel-like reads are
// measured above).
const std::string kOpenSimModels =
    std::string(RECONSIM_SOURCE_DIR) + "/../shared/data/opensim-models";

// The walk through `model_path` with `mapping` (every muscle's length and moment arms
// about every coordinate, frame by frame).
void walk_through(benchmark::State& state, const std::string& model_path,
                  const reconsim::CoordinateMapping& mapping_text) {
  const std::string walk = kOpenSimModels + "/subject01_walk1_ik.mot";
  for (const std::string& needed : {walk, model_path}) {
    if (!std::filesystem::exists(needed)) {
      state.SkipWithError(("no " + needed).c_str());
      return;
    }
  }
  const reconsim::LoadedModel loaded = reconsim::load_model(model_path);
  const reconsim::Model& model = loaded.model;
  const reconsim::Motion motion = reconsim::read_motion(walk);
  const reconsim::ResolvedMapping mapping = reconsim::resolve_mapping(mapping_text, model, motion);
  reconsim::State pose(model);
  const std::size_t coordinates = model.coordinates.size();
  std::vector<double> arms(model.muscles.size() * coordinates);
  std::vector<double> lengths(model.muscles.size());
  for (auto _ : state) {
    for (std::size_t f = 0; f < motion.frame_count(); ++f) {
      reconsim::apply_motion_frame(model, motion, mapping, f, pose);
      reconsim::update_kinematics(model, pose);
      reconsim::update_velocities(model, pose);
      for (std::size_t m = 0; m < model.muscles.size(); ++m) {
        lengths[m] = reconsim::length_and_moment_arms(model, static_cast<int>(m), pose,
                                                      arms.data() + m * coordinates);
      }
      benchmark::DoNotOptimize(lengths.data());
      benchmark::DoNotOptimize(arms.data());
    }
  }
  state.counters["frames"] = static_cast<double>(motion.frame_count());
  state.counters["muscles"] = static_cast<double>(model.muscles.size());
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(motion.frame_count()));
}

void BM_WalkThroughShippedModel(benchmark::State& state) {
  walk_through(state, kModel, reconsim::opensim_gait_to_lower_limb_1990());
}
BENCHMARK(BM_WalkThroughShippedModel)->Unit(benchmark::kMillisecond);

// The walk through the model it was recorded for: all 92 muscles of gait2392, every
// column driving the coordinate of its name.
void BM_WalkThroughGait2392(benchmark::State& state) {
  walk_through(state, kOpenSimModels + "/gait2392_simbody.osim", reconsim::CoordinateMapping{});
}
BENCHMARK(BM_WalkThroughGait2392)->Unit(benchmark::kMillisecond);

// Importing OpenSim's gait2392 (target under 100 ms).
void BM_ImportGait2392(benchmark::State& state) {
  const std::string path = kOpenSimModels + "/gait2392_simbody.osim";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("no " + path).c_str());
    return;
  }
  for (auto _ : state) {
    reconsim::LoadedModel loaded = reconsim::load_model(path);
    benchmark::DoNotOptimize(loaded.model.muscles.data());
  }
}
BENCHMARK(BM_ImportGait2392)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
