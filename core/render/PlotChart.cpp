#include "reconsim/render/PlotChart.h"

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace reconsim::render {

namespace {

struct Rgb {
  unsigned char r, g, b;
};

// Ten colors that stay apart on white (the usual "category 10" set).
const Rgb kPalette[] = {{31, 119, 180},  {255, 127, 14}, {44, 160, 44},   {214, 39, 40},
                        {148, 103, 189}, {140, 86, 75},  {227, 119, 194}, {127, 127, 127},
                        {188, 189, 34},  {23, 190, 207}};
constexpr int kPaletteSize = sizeof(kPalette) / sizeof(kPalette[0]);

// "SOL (pre)" -> "SOL": the live curve a snapshot was taken of.
std::string live_label_of(const std::string& snapshot_label) {
  const std::size_t open = snapshot_label.rfind(" (");
  if (open == std::string::npos || snapshot_label.empty() || snapshot_label.back() != ')') {
    return snapshot_label;
  }
  return snapshot_label.substr(0, open);
}

struct CurveStyle {
  int color = 0;    // palette index
  int variant = 0;  // a snapshot: how many snapshots of the same curve come before it
};

// The style of each curve: live curves take the palette in order, a snapshot the
// color of the live curve of its name (or the next free color when there is none),
// several snapshots of one curve different dash patterns.
std::vector<CurveStyle> curve_styles(const PlotData& data) {
  std::vector<int> colors(data.curves.size(), 0);
  int next = 0;
  for (std::size_t i = 0; i < data.curves.size(); ++i) {
    if (!data.curves[i].snapshot) colors[i] = next++;
  }
  for (std::size_t i = 0; i < data.curves.size(); ++i) {
    if (!data.curves[i].snapshot) continue;
    const std::string live = live_label_of(data.curves[i].label);
    colors[i] = -1;
    for (std::size_t j = 0; j < data.curves.size(); ++j) {
      if (!data.curves[j].snapshot && data.curves[j].label == live) colors[i] = colors[j];
    }
    if (colors[i] < 0) {
      // Snapshots of one name share a color too.
      for (std::size_t j = 0; j < i; ++j) {
        if (data.curves[j].snapshot && live_label_of(data.curves[j].label) == live) {
          colors[i] = colors[j];
        }
      }
    }
    if (colors[i] < 0) colors[i] = next++;
  }
  std::vector<CurveStyle> styles(data.curves.size());
  for (std::size_t i = 0; i < data.curves.size(); ++i) {
    styles[i].color = colors[i];
    if (!data.curves[i].snapshot) continue;
    const std::string live = live_label_of(data.curves[i].label);
    for (std::size_t j = 0; j < i; ++j) {
      styles[i].variant += data.curves[j].snapshot && live_label_of(data.curves[j].label) == live;
    }
  }
  return styles;
}

const int kSnapshotLineTypes[] = {vtkPen::DASH_LINE, vtkPen::DOT_LINE, vtkPen::DASH_DOT_LINE,
                                  vtkPen::DASH_DOT_DOT_LINE};
constexpr int kSnapshotLineTypeCount = 4;

vtkSmartPointer<vtkTable> make_table(const char* x_name, const char* y_name, vtkIdType rows) {
  auto table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkDoubleArray> x;
  x->SetName(x_name);
  vtkNew<vtkDoubleArray> y;
  y->SetName(y_name);
  table->AddColumn(x);
  table->AddColumn(y);
  table->SetNumberOfRows(rows);
  return table;
}

void fill_table(vtkTable* table, const std::vector<double>& x, const std::vector<double>& y) {
  auto* xs = vtkDoubleArray::SafeDownCast(table->GetColumn(0));
  auto* ys = vtkDoubleArray::SafeDownCast(table->GetColumn(1));
  // Straight into the arrays' storage: no per-value virtual call or variant.
  std::copy(x.begin(), x.end(), xs->GetPointer(0));
  std::copy(y.begin(), y.end(), ys->GetPointer(0));
  xs->Modified();
  ys->Modified();
  table->Modified();
}

}  // namespace

struct PlotChart::Impl {
  vtkNew<vtkContextView> view;
  vtkNew<vtkChartXY> chart;
  struct Series {
    vtkSmartPointer<vtkTable> table;
    vtkPlot* plot = nullptr;  // owned by the chart
  };
  std::vector<Series> series;
  // The cursor: a two-point vertical line, kept after the curves.
  vtkSmartPointer<vtkTable> cursor_table;
  vtkPlot* cursor_plot = nullptr;
  std::optional<double> cursor_x;
  double y_min = 0.0, y_max = 1.0;  // of the curves, for the cursor's extent
  PlotData data;                     // the curves shown, for placing the legend
  LegendPlacement legend;

  void place_legend(int width, int height) {
    legend = reconsim::place_legend(data, estimate_legend_size(data, width, height));
    int horizontal = vtkChartLegend::RIGHT;
    if (legend.position == LegendPosition::TopLeft ||
        legend.position == LegendPosition::BottomLeft) {
      horizontal = vtkChartLegend::LEFT;
    } else if (legend.position == LegendPosition::TopCenter ||
               legend.position == LegendPosition::BottomCenter) {
      horizontal = vtkChartLegend::CENTER;
    }
    const bool top = legend.position == LegendPosition::TopRight ||
                     legend.position == LegendPosition::TopLeft ||
                     legend.position == LegendPosition::TopCenter;
    chart->GetLegend()->SetHorizontalAlignment(horizontal);
    chart->GetLegend()->SetVerticalAlignment(top ? vtkChartLegend::TOP : vtkChartLegend::BOTTOM);
    // vtkChartXY moves its legend only when it lays itself out again, which it does
    // for a new size or when an axis changed since: mark one, so that a chart on
    // screen (the plot maker) follows a new placement at its next paint.
    chart->GetAxis(vtkAxis::LEFT)->Modified();
  }

  void rebuild(const PlotData& data) {
    chart->ClearPlots();
    cursor_plot = nullptr;
    series.clear();
    for (const PlotCurve& curve : data.curves) {
      Series s;
      s.table = make_table("x", curve.label.c_str(), static_cast<vtkIdType>(curve.x.size()));
      s.plot = chart->AddPlot(vtkChart::LINE);
      s.plot->SetInputData(s.table, 0, 1);
      series.push_back(s);
    }
  }

  void update_cursor() {
    if (!cursor_x) {
      if (cursor_plot) cursor_plot->SetVisible(false);
      return;
    }
    if (!cursor_table) cursor_table = make_table("x", "cursor", 2);
    if (!cursor_plot) {
      cursor_plot = chart->AddPlot(vtkChart::LINE);
      cursor_plot->SetInputData(cursor_table, 0, 1);
      cursor_plot->SetLegendVisibility(false);
      cursor_plot->SetSelectable(false);
      cursor_plot->SetColor(90, 90, 90, 255);
      cursor_plot->SetWidth(1.0f);
      cursor_plot->GetPen()->SetLineType(vtkPen::DOT_LINE);
    }
    cursor_plot->SetVisible(true);
    fill_table(cursor_table, {*cursor_x, *cursor_x}, {y_min, y_max});
  }
};

PlotChart::PlotChart() : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  d.view->GetScene()->AddItem(d.chart);
  d.chart->SetShowLegend(true);
  d.chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  d.chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  d.chart->GetTitleProperties()->SetFontSize(16);
  d.chart->GetTitleProperties()->BoldOn();
  for (int axis : {vtkAxis::LEFT, vtkAxis::BOTTOM}) {
    d.chart->GetAxis(axis)->GetTitleProperties()->SetFontSize(14);
    d.chart->GetAxis(axis)->GetTitleProperties()->BoldOff();
  }
}

PlotChart::~PlotChart() = default;

void PlotChart::set_data(const PlotData& data) {
  Impl& d = *impl_;
  // The same curves as before (count and lengths): refill their tables, keep the
  // plots. Anything else: new plots.
  bool same_shape = d.series.size() == data.curves.size();
  for (std::size_t i = 0; same_shape && i < data.curves.size(); ++i) {
    same_shape =
        d.series[i].table->GetNumberOfRows() == static_cast<vtkIdType>(data.curves[i].x.size());
  }
  if (!same_shape) d.rebuild(data);

  const std::vector<CurveStyle> styles = curve_styles(data);
  d.y_min = std::numeric_limits<double>::infinity();
  d.y_max = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < data.curves.size(); ++i) {
    const PlotCurve& curve = data.curves[i];
    if (curve.x.size() != curve.y.size()) {
      throw std::invalid_argument("the plot's curve '" + curve.label + "' has " +
                                  std::to_string(curve.x.size()) + " x values but " +
                                  std::to_string(curve.y.size()) + " y values");
    }
    Impl::Series& s = d.series[i];
    fill_table(s.table, curve.x, curve.y);
    s.plot->SetLabel(curve.label);
    const Rgb& c = kPalette[styles[i].color % kPaletteSize];
    const int variant = styles[i].variant;
    // Past the four dash patterns, snapshots also turn lighter.
    const int alpha = variant < kSnapshotLineTypeCount ? 255 : 140;
    s.plot->SetColor(c.r, c.g, c.b, static_cast<unsigned char>(alpha));
    s.plot->SetWidth(curve.snapshot ? 1.5f : 2.0f);
    s.plot->GetPen()->SetLineType(
        curve.snapshot ? kSnapshotLineTypes[variant % kSnapshotLineTypeCount] : vtkPen::SOLID_LINE);
    for (double y : curve.y) {
      if (!std::isfinite(y)) continue;
      d.y_min = std::min(d.y_min, y);
      d.y_max = std::max(d.y_max, y);
    }
  }
  if (!(d.y_min <= d.y_max)) d.y_min = 0.0, d.y_max = 1.0;
  if (d.y_min == d.y_max) d.y_min -= 0.5, d.y_max += 0.5;

  d.data = data;
  // The window's size now (the GUI's widget); a file's size is set by fit_legend.
  const int* size = d.view->GetRenderWindow()->GetSize();
  d.place_legend(size[0] > 0 ? size[0] : 800, size[1] > 0 ? size[1] : 600);

  d.chart->SetTitle(data.title);
  d.chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(data.x_label);
  d.chart->GetAxis(vtkAxis::LEFT)->SetTitle(data.y_label);
  d.update_cursor();
  d.chart->RecalculateBounds();
}

void PlotChart::set_cursor(std::optional<double> x) {
  impl_->cursor_x = x;
  impl_->update_cursor();
  impl_->chart->RecalculateBounds();
}

void PlotChart::fit_legend(int width, int height) {
  impl_->place_legend(width, height);
}

const LegendPlacement& PlotChart::legend_placement() const {
  return impl_->legend;
}

vtkContextView* PlotChart::view() {
  return impl_->view;
}
vtkChartXY* PlotChart::chart() {
  return impl_->chart;
}

int PlotChart::curve_count() const {
  return static_cast<int>(impl_->series.size());
}

}  // namespace reconsim::render
