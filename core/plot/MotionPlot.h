// A quantity of the muscles along a motion as a plot over time, the same for
// `reconsim motion --plot`, `reconsim animate --motion` and rs.motion{plot = ...}.
#pragma once

#include <string>

#include "reconsim/plot/MotionSeries.h"
#include "reconsim/plot/PlotData.h"

namespace reconsim {

// The curves of a series over time (seconds on x), ready for render::write_plot.
PlotData motion_plot_data(const MotionSeries& series, const std::string& motion_name);

}  // namespace reconsim
