#include "CurveReadout.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace reconsim::plot_maker {

std::optional<double> value_at(const PlotCurve& curve, double x) {
  const std::size_t n = std::min(curve.x.size(), curve.y.size());
  if (n == 0 || !std::isfinite(x) || x < curve.x.front() || x > curve.x[n - 1]) return std::nullopt;
  const auto end = curve.x.begin() + static_cast<std::ptrdiff_t>(n);
  const auto above = std::lower_bound(curve.x.begin(), end, x);  // first sample >= x
  const std::size_t k = static_cast<std::size_t>(above - curve.x.begin());
  if (curve.x[k] == x || k == 0) return curve.y[k];
  const double x0 = curve.x[k - 1], x1 = curve.x[k];
  const double t = (x - x0) / (x1 - x0);
  return curve.y[k - 1] + t * (curve.y[k] - curve.y[k - 1]);
}

std::vector<CurveReading> read_curves(const PlotData& data, double x) {
  std::vector<CurveReading> readings;
  readings.reserve(data.curves.size());
  for (const PlotCurve& curve : data.curves) readings.push_back({curve.label, value_at(curve, x)});
  return readings;
}

namespace {
std::string short_number(double value, int digits) {
  std::ostringstream text;
  text.precision(digits);
  text << value;
  return text.str();
}
}  // namespace

std::string format_readout(const PlotData& data, double x) {
  std::string text = data.x_label + " = " + short_number(x, 4);
  if (data.curves.empty()) return text;
  text += " | " + data.y_label + ":";
  bool first = true;
  for (const CurveReading& reading : read_curves(data, x)) {
    text += first ? " " : ", ";
    first = false;
    text += reading.label + " " + (reading.y ? short_number(*reading.y, 5) : std::string("-"));
  }
  return text;
}

}  // namespace reconsim::plot_maker
