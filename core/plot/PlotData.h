// The data of section 3.3's plot maker (Figure 4.23: curves before and after
// surgery): one muscle quantity over a range of one coordinate, the other
// coordinates at the current pose, one curve per muscle, per group (its sum) or
// per group member. No VTK and no Qt: the charts (render/PlotChart.h), the
// files (render/PlotFiles.h), Lua's rs.plot and the GUI plot maker all draw this.
#pragma once

#include <string>
#include <vector>

#include "reconsim/model/Model.h"
#include "reconsim/model/State.h"
#include "reconsim/model/Sweep.h"

namespace reconsim {

struct PlotSpec {
  Quantity quantity = Quantity::Moment;  // core/model/Sweep.h
  std::string coordinate;                // the independent coordinate, by name
  double from = 0.0, to = 0.0;           // SI (radians or metres), from < to
  int points = 100;                      // 2..kMaxPlotPoints, evenly spaced, both ends included
  std::string moment_coordinate;         // moment arms and moments about it; empty: coordinate
  std::vector<std::string> muscles;      // one curve each, or with sum_muscles one in all
  // The muscles as one summed curve, labelled "A + B + C": a group of the script's
  // own choosing. Moments count every listed muscle, as Model:moment with a list does.
  bool sum_muscles = false;
  // One summed curve each (for moments only the members in the group's named
  // direction count, as Model:moment and sweep() do), or with group_members one
  // curve per member (muscles already plotted are not repeated).
  std::vector<std::string> groups;
  bool group_members = false;
};

constexpr int kMaxPlotPoints = 100000;

struct PlotCurve {
  std::string label;  // the muscle or group name; a snapshot: "SOL (pre)"
  // Display units: degrees for rotational coordinates (the shortest decimal that
  // converts back to the exact radians, so -30 and not -29.999999999999996),
  // metres otherwise.
  std::vector<double> x;
  std::vector<double> y;  // exactly as the engine gives it, SI (m, N, N m)
  bool snapshot = false;
};

struct PlotData {
  std::string title;    // "moment about knee_angle"
  std::string x_label;  // with units: "knee_angle (deg)"
  std::string y_label;  // "moment arm (m)", "moment (N m)", "tendon force (N)"
  std::vector<PlotCurve> curves;
};

// The y-axis name and unit of a quantity: {"moment arm", "m"}, {"normalized fiber
// length", ""} (a ratio has no unit), ...
std::string quantity_label(Quantity q);
std::string quantity_unit(Quantity q);

// Throws std::invalid_argument with a message a user understands for an unknown
// coordinate, muscle or group, a range with from >= to (or not finite), points
// out of 2..kMaxPlotPoints, or nothing to plot. The x values are the
// coordinate's values from + (to - from) * k / (points - 1); a clamped coordinate
// is not clamped here (the range is the caller's).
PlotData compute_plot(const Model& model, const State& pose, const PlotSpec& spec);

// A plot that keeps curves: snapshot() the live curves before surgery, edit the
// model, update(), and both are drawn together.
class Plot {
 public:
  explicit Plot(PlotSpec spec = {});

  const PlotSpec& spec() const { return spec_; }
  void set_spec(PlotSpec spec);  // snapshots are kept; the live curves are cleared until update()

  // Recomputes the live curves (throws like compute_plot; the old data stay then).
  void update(const Model& model, const State& pose);
  // Copies the live curves as snapshots labelled "LABEL (name)". A snapshot of the
  // same name replaces the older one.
  void snapshot(const std::string& name);
  void clear_snapshots();
  // Adds curves computed elsewhere (e.g. by a script before surgery) as snapshots,
  // labelled "LABEL (name)".
  void add_snapshots(const PlotData& data, const std::string& name);

  const PlotData& data() const { return data_; }  // live curves, then snapshots
  std::size_t live_curve_count() const { return live_count_; }

 private:
  PlotSpec spec_;
  PlotData data_;
  std::size_t live_count_ = 0;
  std::vector<std::string> snapshot_names_;  // per snapshot curve, the name it was taken with
  // Scratch reused between updates so that update() allocates little.
  State scratch_;
};

// Comma-separated values: a header row (the x label, then each curve's label,
// quoted when needed), then one row per point; numbers in the shortest form that
// reads back bit-exactly (format_number). Curves of different x (snapshots of an
// older range) get their own x column: "x (LABEL)".
std::string plot_csv(const PlotData& data);

}  // namespace reconsim
