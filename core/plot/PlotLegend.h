// Where a plot's legend goes: the corner (or top or bottom middle) of the plot
// area that the curves cross least, so the legend never hides the curves when
// there is room for it. Pure geometry on PlotData, no VTK: the chart
// (render/PlotChart.h) places its legend with it, and tests check the layout
// without drawing.
#pragma once

#include <string>

#include "reconsim/plot/PlotData.h"

namespace reconsim {

enum class LegendPosition { TopRight, TopLeft, BottomRight, BottomLeft, TopCenter, BottomCenter };

// A rectangle in the plot area's unit square: x and y run 0..1 across the curves'
// extent (min to max of their finite values), y upwards.
struct PlotBox {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
};

// The legend's size as fractions of the plot area, for a chart of `width` x
// `height` pixels: one row per curve, as wide as the longest label (VTK's 12 pt
// legend font), with a margin. At most the whole area.
struct LegendSize {
  double width = 0.0, height = 0.0;
};
LegendSize estimate_legend_size(const PlotData& data, int width, int height);

// The legend's box at `position`.
PlotBox legend_box(LegendPosition position, const LegendSize& size);

// How many pieces of the curves (a point, or the line between two points) lie in
// or cross `box`.
int curve_pieces_in(const PlotData& data, const PlotBox& box);

struct LegendPlacement {
  LegendPosition position = LegendPosition::TopRight;
  PlotBox box;
  int covered = 0;  // curve_pieces_in(data, box): 0 when the legend hides nothing
};

// The position whose box the curves cross least; among equals, in the order of
// LegendPosition (top right first, where readers look for a legend).
LegendPlacement place_legend(const PlotData& data, const LegendSize& size);

}  // namespace reconsim
