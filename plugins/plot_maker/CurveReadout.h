// What the plot maker's cursor reads: each curve's value at one x, by linear
// interpolation between the curve's samples (the chart draws straight lines
// between them, so this is the value under the cursor).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "reconsim/plot/PlotData.h"

namespace reconsim::plot_maker {

// The curve's y at x (display units, as PlotCurve::x), exactly a sample's y at a
// sample's x; nullopt outside the curve's x range or for a curve without samples.
// The curve's x values must be increasing (compute_plot's are).
std::optional<double> value_at(const PlotCurve& curve, double x);

struct CurveReading {
  std::string label;
  std::optional<double> y;  // SI, as PlotCurve::y
};

// Every curve of `data` at x, in the order of data.curves.
std::vector<CurveReading> read_curves(const PlotData& data, double x);

// One line of text for the readout: "knee_angle (deg) = -30.0 | moment (N m): SOL 12.35,
// SOL (before) 11.8"; a curve that does not reach x shows "-".
std::string format_readout(const PlotData& data, double x);

}  // namespace reconsim::plot_maker
