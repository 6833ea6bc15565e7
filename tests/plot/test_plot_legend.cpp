// Where the plot's legend goes (plot/PlotLegend.h): the part of the plot area the
// curves leave free, checked on the layout, not on pixels. And a custom sum of
// muscles (PlotSpec::sum_muscles) is the sum of their curves.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/ShippedModel.h"
#include "reconsim/model/Units.h"
#include "reconsim/plot/PlotData.h"
#include "reconsim/plot/PlotLegend.h"

namespace reconsim {
namespace {

PlotCurve curve(const std::string& label, std::vector<double> x, std::vector<double> y) {
  PlotCurve c;
  c.label = label;
  c.x = std::move(x);
  c.y = std::move(y);
  return c;
}

// A line from (0, 0) to (1, 1) sampled at n points.
PlotCurve rising(int n) {
  std::vector<double> x, y;
  for (int i = 0; i < n; ++i) {
    x.push_back(i / double(n - 1));
    y.push_back(i / double(n - 1));
  }
  return curve("rising", x, y);
}

const LegendSize kSize{0.3, 0.2};

TEST(PlotLegend, BoxesSitInTheirCorners) {
  const PlotBox tr = legend_box(LegendPosition::TopRight, kSize);
  EXPECT_DOUBLE_EQ(tr.x0, 0.7);
  EXPECT_DOUBLE_EQ(tr.x1, 1.0);
  EXPECT_DOUBLE_EQ(tr.y0, 0.8);
  EXPECT_DOUBLE_EQ(tr.y1, 1.0);
  const PlotBox bl = legend_box(LegendPosition::BottomLeft, kSize);
  EXPECT_DOUBLE_EQ(bl.x0, 0.0);
  EXPECT_DOUBLE_EQ(bl.y1, 0.2);
  const PlotBox bc = legend_box(LegendPosition::BottomCenter, kSize);
  EXPECT_DOUBLE_EQ(bc.x0, 0.35);
  EXPECT_DOUBLE_EQ(bc.x1, 0.65);
}

TEST(PlotLegend, ARisingCurveLeavesTheTopLeftFree) {
  PlotData data;
  data.curves = {rising(50)};
  // Top right (the default) is where the curve ends: the legend moves.
  EXPECT_GT(curve_pieces_in(data, legend_box(LegendPosition::TopRight, kSize)), 0);
  const LegendPlacement placed = place_legend(data, kSize);
  EXPECT_EQ(placed.position, LegendPosition::TopLeft);
  EXPECT_EQ(placed.covered, 0);
}

TEST(PlotLegend, TheLineBetweenPointsCountsNotOnlyThePoints) {
  // Two points only, far apart: the straight line between them crosses the middle.
  PlotData data;
  data.curves = {curve("two", {0, 1}, {0, 1})};
  EXPECT_GT(curve_pieces_in(data, PlotBox{0.45, 0.45, 0.55, 0.55}), 0);
  EXPECT_EQ(curve_pieces_in(data, PlotBox{0.0, 0.8, 0.2, 1.0}), 0);
}

TEST(PlotLegend, TheDefaultCornerStaysWhenItIsFree) {
  PlotData data;
  data.curves = {curve("falling", {0, 0.5, 1}, {1, 0.5, 0})};  // from top left to bottom right
  const LegendPlacement placed = place_legend(data, kSize);
  EXPECT_EQ(placed.position, LegendPosition::TopRight);
  EXPECT_EQ(placed.covered, 0);
}

TEST(PlotLegend, WhenEveryCornerIsCoveredTheLeastCoveredWins) {
  // A curve through all four corners and the middles of the top and bottom.
  PlotData data;
  data.curves = {curve("zigzag", {0, 0.5, 1, 0, 0.5, 1}, {0, 0, 0, 1, 1, 1}),
                 curve("more at the top right", {0.9, 0.95, 1.0}, {0.95, 0.97, 1.0})};
  const LegendPlacement placed = place_legend(data, kSize);
  EXPECT_NE(placed.position, LegendPosition::TopRight);
  for (LegendPosition p : {LegendPosition::TopRight, LegendPosition::TopLeft,
                           LegendPosition::BottomRight, LegendPosition::BottomLeft,
                           LegendPosition::TopCenter, LegendPosition::BottomCenter}) {
    EXPECT_LE(placed.covered, curve_pieces_in(data, legend_box(p, kSize)));
  }
}

TEST(PlotLegend, SizeGrowsWithCurvesAndLabels) {
  PlotData one, many;
  one.curves = {curve("SOL", {0, 1}, {0, 1})};
  for (int i = 0; i < 8; ++i) many.curves.push_back(curve("SEMIMEM + SEMITEN + BIFEMLH", {0, 1}, {0, 1}));
  const LegendSize small = estimate_legend_size(one, 800, 600);
  const LegendSize big = estimate_legend_size(many, 800, 600);
  EXPECT_GT(big.width, small.width);
  EXPECT_GT(big.height, small.height);
  EXPECT_LE(estimate_legend_size(many, 100, 100).height, 1.0);
}

// The shipped model's plots: the legend lands where it hides no curve.
TEST(PlotLegend, ShippedPlotsGetAFreeCorner) {
  const Model& model = test::lower_limb();
  State pose(model);
  for (const auto& [quantity, coordinate, muscles] :
       std::vector<std::tuple<Quantity, std::string, std::vector<std::string>>>{
           {Quantity::Moment, "ankle_angle", {"SOL", "MEDGAS", "TIBANT"}},
           {Quantity::MomentArm, "knee_angle", {"RF", "VASLAT", "BIFEMLH", "SEMIMEM"}},
           {Quantity::MuscleTendonLength, "hip_flexion", {"PSOAS", "GMAX1", "RF"}}}) {
    PlotSpec spec;
    spec.quantity = quantity;
    spec.coordinate = coordinate;
    const Coordinate& c = model.coordinates[model.find_coordinate(coordinate)];
    spec.from = c.range_min;
    spec.to = c.range_max;
    spec.muscles = muscles;
    const PlotData data = compute_plot(model, pose, spec);
    const LegendPlacement placed = place_legend(data, estimate_legend_size(data, 800, 600));
    EXPECT_EQ(placed.covered, 0) << coordinate << ": the legend covers the curves";
    EXPECT_EQ(curve_pieces_in(data, placed.box), 0);
  }
}

TEST(PlotSum, ACustomSumIsTheSumOfItsMusclesCurves) {
  const Model& model = test::lower_limb();
  State pose(model);
  pose.q[model.find_coordinate("knee_angle")] = degrees_to_radians(-20);
  for (Quantity quantity : {Quantity::Moment, Quantity::MuscleTendonLength, Quantity::TendonForce}) {
    PlotSpec spec;
    spec.quantity = quantity;
    spec.coordinate = "ankle_angle";
    spec.from = degrees_to_radians(-20);
    spec.to = degrees_to_radians(30);
    spec.points = 21;
    spec.muscles = {"SOL", "MEDGAS", "LATGAS", "SOL"};  // a repeat counts once
    const PlotData each = compute_plot(model, pose, spec);
    spec.sum_muscles = true;
    const PlotData summed = compute_plot(model, pose, spec);
    ASSERT_EQ(each.curves.size(), 3u);
    ASSERT_EQ(summed.curves.size(), 1u);
    EXPECT_EQ(summed.curves[0].label, "SOL + MEDGAS + LATGAS");
    EXPECT_EQ(summed.curves[0].x, each.curves[0].x);
    for (std::size_t i = 0; i < summed.curves[0].y.size(); ++i) {
      const double sum = each.curves[0].y[i] + each.curves[1].y[i] + each.curves[2].y[i];
      EXPECT_NEAR(summed.curves[0].y[i], sum, 1e-12 * std::max(1.0, std::abs(sum)))
          << to_string(quantity) << " at point " << i;
    }
  }
}

}  // namespace
}  // namespace reconsim
