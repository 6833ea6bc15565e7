// The VTK chart of a plot (section 3.3's plot maker): a vtkChartXY in a
// vtkContextView, one line per curve, snapshots dashed in their live curve's
// color (several snapshots of one curve: dashes, dots, dash-dots, ...), a
// legend where the curves do not run (plot/PlotLegend.h), axis labels with units and an optional vertical cursor at the current
// pose. For the GUI plot maker (which puts view() in a
// QVTKOpenGLNativeWidget) and for the plot files (PlotFiles.h).
#pragma once

#include <memory>
#include <optional>

#include "reconsim/plot/PlotData.h"
#include "reconsim/plot/PlotLegend.h"

class vtkContextView;
class vtkChartXY;

namespace reconsim::render {

class PlotChart {
 public:
  PlotChart();
  ~PlotChart();
  PlotChart(const PlotChart&) = delete;
  PlotChart& operator=(const PlotChart&) = delete;

  // Shows `data`. Reuses the tables and line plots of the previous call when the
  // curves have the same count and lengths (a slider drag), so that redrawing is
  // cheap; rebuilds them otherwise.
  void set_data(const PlotData& data);
  // A vertical marker at x (display units: degrees or metres), e.g. the pose's
  // value of the independent coordinate; nullopt hides it.
  void set_cursor(std::optional<double> x);

  // Places the legend for a chart of width x height pixels (set_data places it for
  // the window's size at the time): call after resizing the window for a file.
  void fit_legend(int width, int height);
  // Where the legend is and how much of the curves it covers: for tests.
  const LegendPlacement& legend_placement() const;

  vtkContextView* view();
  vtkChartXY* chart();

  // How many line plots the chart holds (curves, without the cursor): for tests.
  int curve_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace reconsim::render
