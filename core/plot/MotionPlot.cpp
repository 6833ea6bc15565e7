#include "reconsim/plot/MotionPlot.h"

#include <filesystem>
#include <optional>

namespace reconsim {

namespace {

std::string series_label(const std::string& quantity) {
  const std::optional<MotionQuantity> q = parse_motion_quantity(quantity);
  if (!q) return quantity;
  switch (q->kind) {
    case MotionQuantity::Kind::Engine:
      return quantity_label(q->engine);
    case MotionQuantity::Kind::LengthNormalized:
      return "normalized muscle-tendon length";
    case MotionQuantity::Kind::Velocity:
      return "muscle-tendon velocity";
    case MotionQuantity::Kind::VelocityNormalized:
      return "normalized muscle-tendon velocity";
  }
  return quantity;
}

}  // namespace

PlotData motion_plot_data(const MotionSeries& series, const std::string& motion_name) {
  PlotData data;
  const std::string label = series_label(series.quantity);
  data.title = label + " along " + std::filesystem::path(motion_name).filename().string();
  data.x_label = "time (s)";
  data.y_label = label + (series.unit.empty() ? "" : " (" + series.unit + ")");
  for (std::size_t c = 0; c < series.labels.size(); ++c) {
    PlotCurve curve;
    curve.label = series.labels[c];
    curve.x = series.time;
    curve.y = series.values[c];
    data.curves.push_back(std::move(curve));
  }
  return data;
}

}  // namespace reconsim
