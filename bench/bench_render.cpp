// bench_render: drawing the shipped 1990 lower-limb model with VTK off-screen.
//   BM_FirstImage          time to the first image from a cold start, at the library
//                          level: scene, bones read, render, PNG written (run once,
//                          first: later images reuse compiled shaders and read bones)
//   BM_SceneUpdate         placing bones and muscle paths for a new, already evaluated
//                          pose, without drawing                   (target < 0.5 ms)
//   BM_PoseAndSceneUpdate  the same with the pose evaluation (evaluate_pose) before it
//   BM_DrawFullModel       frames per second drawing the full model at 1280x720
//                          off-screen, a new pose each frame (Mesa llvmpipe here):
//                          /viewer as ModelScene draws by default, /antialiased
//                          with FXAA as the images of Render.h are drawn
//   BM_RenderImage         a whole render_image at 800x600, warm
//   BM_ReconsimRenderCold  `reconsim render --out X.png` run as a user runs it, a new
//                          process each time, with DISPLAY unset: its own private
//                          Xvfb, the model and bones read, one 800x600 image
//
// Bones: the shipped model's own (surrogates) when present, else OpenSim's geometry
// from ../shared/data when present, else none (the label says which). When DISPLAY
// is unset the program starts its own private Xvfb.
#include <benchmark/benchmark.h>
#include <unistd.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <random>

#include "reconsim/io/ModelReader.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/render/BoneGeometry.h"
#include "reconsim/render/ImageWriter.h"
#include "reconsim/render/PrivateDisplay.h"
#include "reconsim/render/Render.h"
#include "reconsim/render/Scene.h"

namespace {

namespace fs = std::filesystem;
using namespace reconsim;

std::string model_folder() {
  return std::string(RECONSIM_SOURCE_DIR) + "/resources/models/lower_limb_1990";
}

const Model& model() {
  static const Model m = load_model(model_folder()).model;
  return m;
}

// Which bones the benchmark draws, and the options that find them.
render::RenderOptions options_with_bones(std::string* label) {
  render::RenderOptions options;
  const std::string shared = std::string(RECONSIM_SOURCE_DIR) + "/../shared/data/opensim-geometry";
  if (fs::is_directory(model_folder() + "/bones")) {
    *label = "surrogate bones";
  } else if (fs::is_directory(shared)) {
    options.geometry_path = {shared};
    *label = "OpenSim bones";
  } else {
    *label = "no bones";
  }
  return options;
}

std::vector<State> random_poses(std::size_t count) {
  std::mt19937 random(1990);
  std::vector<State> poses;
  for (std::size_t i = 0; i < count; ++i) {
    State state(model());
    for (std::size_t c = 0; c < model().coordinates.size(); ++c) {
      const Coordinate& coordinate = model().coordinates[c];
      state.q[c] = std::uniform_real_distribution<double>(coordinate.range_min,
                                                          coordinate.range_max)(random);
    }
    evaluate_pose(model(), state);
    poses.push_back(std::move(state));
  }
  return poses;
}

std::string temporary_png(const char* name) {
  return (fs::temp_directory_path() /
          (std::string("reconsim_bench_") + name + "_" + std::to_string(getpid()) + ".png"))
      .string();
}

void BM_FirstImage(benchmark::State& bench) {
  std::string label;
  render::RenderOptions options = options_with_bones(&label);
  const std::string png = temporary_png("first");
  for (auto _ : bench) {
    render::clear_geometry_cache();
    const render::RenderResult result =
        render::render_image(model(), State(model()), model_folder(), options, png);
    benchmark::DoNotOptimize(result.files.data());
  }
  fs::remove(png);
  bench.SetLabel(label + ", 800x600");
}
// Once, and first: only the first image of a process is a cold start.
BENCHMARK(BM_FirstImage)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_SceneUpdate(benchmark::State& bench) {
  std::string label;
  render::ModelScene scene(model(), model_folder(), options_with_bones(&label));
  const std::vector<State> poses = random_poses(64);
  scene.update(model(), poses[0]);
  std::size_t i = 0;
  for (auto _ : bench) {
    scene.update(model(), poses[++i & 63]);
    benchmark::ClobberMemory();
  }
  bench.SetLabel(label);
}
BENCHMARK(BM_SceneUpdate)->Unit(benchmark::kMicrosecond);

void BM_PoseAndSceneUpdate(benchmark::State& bench) {
  std::string label;
  render::ModelScene scene(model(), model_folder(), options_with_bones(&label));
  const std::vector<State> poses = random_poses(64);
  State state(model());
  evaluate_pose(model(), state);
  scene.update(model(), state);
  std::size_t i = 0;
  for (auto _ : bench) {
    state.q = poses[++i & 63].q;
    evaluate_pose(model(), state);
    scene.update(model(), state);
    benchmark::ClobberMemory();
  }
  bench.SetLabel(label);
}
BENCHMARK(BM_PoseAndSceneUpdate)->Unit(benchmark::kMicrosecond);

void BM_DrawFullModel(benchmark::State& bench, bool antialiased) {
  std::string label;
  render::RenderOptions options = options_with_bones(&label);
  options.width = 1280;
  options.height = 720;
  render::ModelScene scene(model(), model_folder(), options);
  scene.set_antialiasing(antialiased);
  const std::vector<State> poses = random_poses(64);
  scene.update(model(), poses[0]);
  auto window = render::make_offscreen_window(scene.renderer(), options.width, options.height);
  scene.set_view(render::View::Fitted);
  window->Render();  // shaders compiled and buffers uploaded before timing
  std::size_t i = 0;
  for (auto _ : bench) {
    scene.update(model(), poses[++i & 63]);
    window->Render();
    window->WaitForCompletion();  // the frame is finished, not just queued
  }
  bench.counters["fps"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
  bench.SetLabel(label + ", 1280x720" + (antialiased ? ", FXAA" : ""));
}
BENCHMARK_CAPTURE(BM_DrawFullModel, viewer, false)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_DrawFullModel, antialiased, true)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_RenderImage(benchmark::State& bench) {
  std::string label;
  render::RenderOptions options = options_with_bones(&label);
  const std::string png = temporary_png("warm");
  for (auto _ : bench) {
    render::render_image(model(), State(model()), model_folder(), options, png);
  }
  fs::remove(png);
  bench.SetLabel(label + ", 800x600");
}
BENCHMARK(BM_RenderImage)->Unit(benchmark::kMillisecond)->UseRealTime();

#ifdef RECONSIM_EXECUTABLE
void BM_ReconsimRenderCold(benchmark::State& bench) {
  const std::string png = temporary_png("cold");
  const std::string command = std::string("env -u DISPLAY '") + RECONSIM_EXECUTABLE +
                              "' render --out '" + png + "' >/dev/null 2>&1";
  for (auto _ : bench) {
    if (std::system(command.c_str()) != 0) {
      bench.SkipWithError("reconsim render failed");
      break;
    }
  }
  fs::remove(png);
  bench.SetLabel("a new process each time, its own Xvfb, 800x600");
}
BENCHMARK(BM_ReconsimRenderCold)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
#endif

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  // One server for the whole run (render_image would otherwise start one per call).
  std::unique_ptr<render::PrivateDisplay> display;
  try {
    const auto start = std::chrono::steady_clock::now();
    display = std::make_unique<render::PrivateDisplay>();
    if (display->started()) {
      const std::chrono::duration<double, std::milli> took =
          std::chrono::steady_clock::now() - start;
      std::printf("private Xvfb on %s started in %.0f ms\n", display->display().c_str(),
                  took.count());
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "bench_render: %s\n", error.what());
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
