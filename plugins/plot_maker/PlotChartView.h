// The plot maker's chart: render::PlotChart's vtkContextView drawn in a
// QVTKOpenGLNativeWidget (VTK's own chart interaction: drag to pan, wheel to
// zoom, tooltips on the lines), and the mapping between the widget's pixels and
// the chart's x axis, so that hovering or clicking can read the curves there.
#pragma once

#include <vtkNew.h>

#include <QWidget>
#include <optional>

#include "reconsim/render/PlotChart.h"

class QVTKOpenGLNativeWidget;
class vtkGenericOpenGLRenderWindow;

namespace reconsim::plot_maker {

class PlotChartView : public QWidget {
  Q_OBJECT

 public:
  explicit PlotChartView(QWidget* parent = nullptr);
  ~PlotChartView() override;

  render::PlotChart& chart() { return chart_; }
  QVTKOpenGLNativeWidget* view() const { return view_; }

  // Draws the chart now (one render of the window).
  void render();

  // The chart's x value (display units) under `position` (widget coordinates of
  // view()), nullopt outside the plot area or before the chart was first drawn.
  std::optional<double> xAt(const QPoint& position) const;
  // Where x is drawn, halfway up the plot area (widget coordinates of view()).
  std::optional<QPointF> positionOf(double x) const;

 signals:
  // The pointer moved over the plot area (x of the chart), or left it.
  void hovered(double x);
  void left();
  // A click without a drag in the plot area (a drag pans the chart).
  void clicked(double x);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  struct PlotArea {
    double left, right, bottom, top;  // scene pixels (device pixels from the bottom left)
    double xMin, xMax;                // the x axis's range there
  };
  std::optional<PlotArea> plotArea() const;

  render::PlotChart chart_;
  vtkNew<vtkGenericOpenGLRenderWindow> window_;
  QVTKOpenGLNativeWidget* view_;
  QPoint pressPosition_;
};

}  // namespace reconsim::plot_maker
