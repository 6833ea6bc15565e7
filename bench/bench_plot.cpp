// bench_plot: the plot maker (section 3.3) redrawing after an edit.
//   BM_PlotUpdate          Plot::update of 20 muscles' tendon force over 200 points of
//                          knee_angle after a tendon change (the engine's part)
//   BM_PlotUpdateAndChart  the same plus PlotChart::set_data (our own work, no GL):
//                          what a slider drag or an edit costs before drawing
//                                                                   (target < 16 ms)
//   BM_PlotDrawOffscreen   for reference: the chart drawn off-screen at 800x600 and
//                          its pixels read back (Mesa llvmpipe here), warm
// When DISPLAY is unset the drawing benchmark starts its own private Xvfb.
#include <benchmark/benchmark.h>
#include <vtkContextView.h>
#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <memory>
#include <string>

#include "reconsim/io/ModelReader.h"
#include "reconsim/model/Units.h"
#include "reconsim/plot/PlotData.h"
#include "reconsim/render/PlotChart.h"
#include "reconsim/render/PrivateDisplay.h"

namespace {

using namespace reconsim;

Model load() {
  return load_model(std::string(RECONSIM_SOURCE_DIR) + "/resources/models/lower_limb_1990").model;
}

// Twenty muscles that cross the knee or the hip: most change with knee_angle.
PlotSpec twenty_muscle_spec(const Model& model) {
  PlotSpec spec;
  spec.quantity = Quantity::TendonForce;
  spec.coordinate = "knee_angle";
  spec.from = degrees_to_radians(-120);
  spec.to = degrees_to_radians(10);
  spec.points = 200;
  for (const char* group : {"knee_ext", "knee_bend", "hip_flex", "ankle_pf"}) {
    for (int m : model.groups[model.find_group(group)].muscles) {
      const std::string& name = model.muscles[m].name;
      if (spec.muscles.size() < 20 &&
          std::find(spec.muscles.begin(), spec.muscles.end(), name) == spec.muscles.end()) {
        spec.muscles.push_back(name);
      }
    }
  }
  return spec;
}

// Each iteration changes a tendon slack length (as an edit would), then updates.
void run_updates(benchmark::State& bench, bool chart) {
  Model model = load();
  const State pose(model);
  Plot plot(twenty_muscle_spec(model));
  plot.update(model, pose);
  plot.snapshot("pre");
  std::unique_ptr<render::PlotChart> view;
  if (chart) {
    view = std::make_unique<render::PlotChart>();
    view->set_data(plot.data());
  }
  const int rf = model.find_muscle("RF");
  const double slack = model.parameter(rf, MuscleParameter::TendonSlackLength);
  int k = 0;
  for (auto _ : bench) {
    model.muscles[rf].parameter(MuscleParameter::TendonSlackLength) = slack + 0.001 * (k++ % 10);
    plot.update(model, pose);
    if (view) view->set_data(plot.data());
    benchmark::DoNotOptimize(plot.data().curves.front().y.data());
  }
  bench.counters["muscles"] = static_cast<double>(plot.spec().muscles.size());
  bench.counters["points"] = plot.spec().points;
}

void BM_PlotUpdate(benchmark::State& bench) {
  run_updates(bench, false);
}
BENCHMARK(BM_PlotUpdate)->Unit(benchmark::kMillisecond);

void BM_PlotUpdateAndChart(benchmark::State& bench) {
  run_updates(bench, true);
}
BENCHMARK(BM_PlotUpdateAndChart)->Unit(benchmark::kMillisecond);

void BM_PlotDrawOffscreen(benchmark::State& bench) {
  render::PrivateDisplay display;
  render::PrivateDisplay::require_reachable_display();
  Model model = load();
  Plot plot(twenty_muscle_spec(model));
  plot.update(model, State(model));
  plot.snapshot("pre");
  render::PlotChart chart;
  chart.set_data(plot.data());
  chart.set_cursor(-30.0);
  vtkRenderWindow* window = chart.view()->GetRenderWindow();
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(800, 600);
  window->Render();  // the first frame compiles shaders
  auto pixels = vtkSmartPointer<vtkUnsignedCharArray>::New();
  for (auto _ : bench) {
    chart.set_data(plot.data());
    window->Render();
    window->GetRGBACharPixelData(0, 0, 799, 599, 0, pixels);
    benchmark::DoNotOptimize(pixels->GetPointer(0));
  }
}
BENCHMARK(BM_PlotDrawOffscreen)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
