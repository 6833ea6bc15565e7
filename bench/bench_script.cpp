// bench_script: Lua scripting.
//   BM_TibialisPosteriorTransferScript  scripts/tibialis_posterior_transfer.lua run
//                                       headless end to end          (target < 0.5 s)
//   BM_LuaForceCall                     one Lua call of sol:force()  (target < 1 us)
//   BM_CppForceLookup                   what the same call does in C++, for comparison
#include <benchmark/benchmark.h>

#include <filesystem>

#include "reconsim/io/ModelReader.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/script/ScriptRunner.h"

namespace {

const std::string kSource = RECONSIM_SOURCE_DIR;
const std::string kModel = kSource + "/resources/models/lower_limb_1990";

reconsim::ScriptOptions options() {
  reconsim::ScriptOptions o;
  o.output_dir = (std::filesystem::temp_directory_path() / "reconsim_bench_script").string();
  o.default_model = kModel;
  o.read_dirs = {kModel};
  o.arguments = {o.output_dir};
  return o;
}

void BM_TibialisPosteriorTransferScript(benchmark::State& state) {
  const std::string script = kSource + "/scripts/tibialis_posterior_transfer.lua";
  if (!std::filesystem::exists(script)) {
    state.SkipWithError("scripts/tibialis_posterior_transfer.lua is missing");
    return;
  }
  reconsim::ScriptRunner runner(options());
  for (auto _ : state) {
    const reconsim::ScriptResult result = runner.run_file(script);
    if (!result.ok) state.SkipWithError(result.error.c_str());
  }
}
BENCHMARK(BM_TibialisPosteriorTransferScript)->Unit(benchmark::kMillisecond);

constexpr int kCalls = 200000;

void BM_LuaForceCall(benchmark::State& state) {
  reconsim::ScriptRunner runner(options());
  const std::string code =
      "local sol = reconsim.load_default():muscle('SOL')\n"
      "sol:force()\n"
      "for i = 1, " +
      std::to_string(kCalls) + " do sol:force() end\n";
  for (auto _ : state) {
    const reconsim::ScriptResult result = runner.run_string(code, "bench");
    if (!result.ok) state.SkipWithError(result.error.c_str());
  }
  state.SetItemsProcessed(state.iterations() * kCalls);  // calls per second
}
BENCHMARK(BM_LuaForceCall)->Unit(benchmark::kMillisecond);

void BM_CppForceLookup(benchmark::State& state) {
  const reconsim::Model model = reconsim::load_model(kModel).model;
  reconsim::State pose(model);
  reconsim::evaluate_pose(model, pose);
  for (auto _ : state) {
    for (int i = 0; i < kCalls; ++i) {
      benchmark::DoNotOptimize(pose.muscles[model.find_muscle("SOL")].tendon_force);
    }
  }
  state.SetItemsProcessed(state.iterations() * kCalls);
}
BENCHMARK(BM_CppForceLookup)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
