#include "reconsim/plot/PlotLegend.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace reconsim {

namespace {

struct Extent {
  double x_min = std::numeric_limits<double>::infinity();
  double x_max = -std::numeric_limits<double>::infinity();
  double y_min = std::numeric_limits<double>::infinity();
  double y_max = -std::numeric_limits<double>::infinity();
};

Extent extent_of(const PlotData& data) {
  Extent e;
  for (const PlotCurve& curve : data.curves) {
    const std::size_t n = std::min(curve.x.size(), curve.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(curve.x[i]) || !std::isfinite(curve.y[i])) continue;
      e.x_min = std::min(e.x_min, curve.x[i]);
      e.x_max = std::max(e.x_max, curve.x[i]);
      e.y_min = std::min(e.y_min, curve.y[i]);
      e.y_max = std::max(e.y_max, curve.y[i]);
    }
  }
  // A flat curve sits in the middle of its axis, as the chart draws it.
  if (e.x_min == e.x_max) e.x_min -= 0.5, e.x_max += 0.5;
  if (e.y_min == e.y_max) e.y_min -= 0.5, e.y_max += 0.5;
  return e;
}

// Whether the segment a-b meets the box (Liang-Barsky clipping).
bool segment_meets(double ax, double ay, double bx, double by, const PlotBox& box) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = bx - ax, dy = by - ay;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {ax - box.x0, box.x1 - ax, ay - box.y0, box.y1 - ay};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;  // parallel to this edge and outside it
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0.0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

LegendSize estimate_legend_size(const PlotData& data, int width, int height) {
  // VTK's chart: about 60 pixels of axis labels on the left and 20 on the right,
  // 45 for the title and 55 for the x axis; a legend row is about 18 pixels, a
  // label character 7.5, the line sample and padding 45.
  const double area_width = std::max(1, width - 80);
  const double area_height = std::max(1, height - 100);
  std::size_t longest = 0;
  int rows = 0;
  for (const PlotCurve& curve : data.curves) {
    longest = std::max(longest, curve.label.size());
    ++rows;
  }
  LegendSize size;
  size.width = std::min(1.0, (45.0 + 7.5 * static_cast<double>(longest)) / area_width);
  size.height = std::min(1.0, (12.0 + 18.0 * rows) / area_height);
  return size;
}

PlotBox legend_box(LegendPosition position, const LegendSize& size) {
  const double w = std::clamp(size.width, 0.0, 1.0);
  const double h = std::clamp(size.height, 0.0, 1.0);
  PlotBox box;
  switch (position) {
    case LegendPosition::TopRight:
    case LegendPosition::BottomRight:
      box.x0 = 1.0 - w, box.x1 = 1.0;
      break;
    case LegendPosition::TopLeft:
    case LegendPosition::BottomLeft:
      box.x0 = 0.0, box.x1 = w;
      break;
    case LegendPosition::TopCenter:
    case LegendPosition::BottomCenter:
      box.x0 = 0.5 - w / 2, box.x1 = 0.5 + w / 2;
      break;
  }
  const bool top = position == LegendPosition::TopRight || position == LegendPosition::TopLeft ||
                   position == LegendPosition::TopCenter;
  box.y0 = top ? 1.0 - h : 0.0;
  box.y1 = top ? 1.0 : h;
  return box;
}

int curve_pieces_in(const PlotData& data, const PlotBox& box) {
  const Extent e = extent_of(data);
  if (!(e.x_min <= e.x_max)) return 0;  // nothing finite to cover
  const double sx = 1.0 / (e.x_max - e.x_min), sy = 1.0 / (e.y_max - e.y_min);
  int pieces = 0;
  for (const PlotCurve& curve : data.curves) {
    const std::size_t n = std::min(curve.x.size(), curve.y.size());
    bool have_previous = false;
    double px = 0.0, py = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(curve.x[i]) || !std::isfinite(curve.y[i])) {
        have_previous = false;  // the chart breaks the line there too
        continue;
      }
      const double x = (curve.x[i] - e.x_min) * sx, y = (curve.y[i] - e.y_min) * sy;
      if (have_previous ? segment_meets(px, py, x, y, box) : segment_meets(x, y, x, y, box)) {
        ++pieces;
      }
      px = x, py = y;
      have_previous = true;
    }
  }
  return pieces;
}

LegendPlacement place_legend(const PlotData& data, const LegendSize& size) {
  LegendPlacement best;
  bool first = true;
  for (const LegendPosition position :
       {LegendPosition::TopRight, LegendPosition::TopLeft, LegendPosition::BottomRight,
        LegendPosition::BottomLeft, LegendPosition::TopCenter, LegendPosition::BottomCenter}) {
    const PlotBox box = legend_box(position, size);
    const int covered = curve_pieces_in(data, box);
    if (first || covered < best.covered) best = {position, box, covered};
    first = false;
    if (best.covered == 0) break;
  }
  return best;
}

}  // namespace reconsim
