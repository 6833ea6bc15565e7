#include "reconsim/plot/PlotData.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "reconsim/io/Csv.h"
#include "reconsim/io/NumberFormat.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/model/MusclePath.h"
#include "reconsim/model/NameSuggestion.h"
#include "reconsim/model/Units.h"

namespace reconsim {

namespace {

// One curve to compute: a muscle alone, or a group's sum.
struct CurvePlan {
  std::string label;
  std::vector<int> muscles;
  bool sum = false;
  int direction = 0;  // for summed moments: only members with this sign
};

struct PlotPlan {
  int coordinate = -1;
  int moment_coordinate = -1;
  std::vector<CurvePlan> curves;
  std::vector<int> changing;  // muscles whose length depends on the swept coordinate
  std::vector<int> needed;    // every plotted muscle, once
};

// The angle in degrees as the user would type it: the shortest decimal that
// converts back to exactly `radians` (-30, not -29.999999999999996). from_chars:
// independent of the locale, like format_scaled.
double display_degrees(double radians) {
  const std::string text = format_scaled(radians, kDegreesPerRadian);
  double degrees = radians_to_degrees(radians);
  std::from_chars(text.data(), text.data() + text.size(), degrees);
  return degrees;
}

bool is_moment(Quantity q) {
  return q == Quantity::Moment || q == Quantity::ActiveMoment;
}
bool uses_moment_coordinate(Quantity q) {
  return is_moment(q) || q == Quantity::MomentArm;
}

int require_coordinate(const Model& model, const std::string& name, const char* what) {
  if (name.empty()) throw std::invalid_argument(std::string("the plot names no ") + what);
  const int c = model.find_coordinate(name);
  if (c < 0) {
    std::string known;
    for (const Coordinate& k : model.coordinates) known += (known.empty() ? "" : ", ") + k.name;
    throw std::invalid_argument(std::string("the plot's ") + what + " '" + name +
                                "' is not a coordinate of the model (known: " + known + ")");
  }
  return c;
}

PlotPlan plan_plot(const Model& model, const State& pose, const PlotSpec& spec) {
  PlotPlan plan;
  plan.coordinate = require_coordinate(model, spec.coordinate, "coordinate");
  plan.moment_coordinate =
      spec.moment_coordinate.empty()
          ? plan.coordinate
          : require_coordinate(model, spec.moment_coordinate, "moment coordinate");
  if (pose.q.size() != model.coordinates.size()) {
    throw std::invalid_argument("the plot's pose was made for another model");
  }
  if (!std::isfinite(spec.from) || !std::isfinite(spec.to)) {
    throw std::invalid_argument("the plot's range must be finite numbers");
  }
  if (!(spec.from < spec.to)) {
    throw std::invalid_argument("the plot's range is empty or runs backwards (from >= to)");
  }
  if (spec.points < 2 || spec.points > kMaxPlotPoints) {
    throw std::invalid_argument("the plot needs 2 to " + std::to_string(kMaxPlotPoints) +
                                " points, not " + std::to_string(spec.points));
  }
  std::vector<bool> plotted(model.muscles.size(), false);
  auto add_muscle_curve = [&](int m) {
    if (plotted[m]) return;
    plotted[m] = true;
    plan.curves.push_back({model.muscles[m].name, {m}, false, 0});
  };
  std::vector<int> summed;  // with sum_muscles: the listed muscles, each once
  for (const std::string& name : spec.muscles) {
    const int m = model.find_muscle(name);
    if (m < 0) {
      throw std::invalid_argument("the plot names an " +
                                  unknown_name_message(model, ModelNameKind::Muscle, name));
    }
    if (!spec.sum_muscles) {
      add_muscle_curve(m);
    } else if (std::find(summed.begin(), summed.end(), m) == summed.end()) {
      summed.push_back(m);
    }
  }
  if (!summed.empty()) {
    std::string label;
    for (int m : summed) label += (label.empty() ? "" : " + ") + model.muscles[m].name;
    plan.curves.push_back({label, summed, true, 0});
  }
  for (const std::string& name : spec.groups) {
    const int g = model.find_group(name);
    if (g < 0) {
      throw std::invalid_argument("the plot names an " +
                                  unknown_name_message(model, ModelNameKind::Group, name));
    }
    const MuscleGroup& group = model.groups[g];
    if (group.muscles.empty()) {
      throw std::invalid_argument("the plot's muscle group '" + name + "' has no muscles");
    }
    if (spec.group_members) {
      for (int m : group.muscles) add_muscle_curve(m);
      continue;
    }
    CurvePlan curve{name, group.muscles, true, 0};
    // As Model:moment and sweep(): a group's moment counts only the members that
    // act in the direction its name says (hip_ext: the hip extensors' extension).
    int coordinate = -1;
    if (is_moment(spec.quantity)) group_direction(model, name, coordinate, curve.direction);
    plan.curves.push_back(std::move(curve));
  }
  if (plan.curves.empty()) throw std::invalid_argument("the plot names no muscles or groups");

  std::vector<bool> needed(model.muscles.size(), false);
  for (const CurvePlan& c : plan.curves) {
    for (int m : c.muscles) needed[m] = true;
  }
  for (std::size_t m = 0; m < needed.size(); ++m) {
    if (!needed[m]) continue;
    const int index = static_cast<int>(m);
    plan.needed.push_back(index);
    if (muscle_depends_on(model, index, plan.coordinate, pose)) plan.changing.push_back(index);
  }
  return plan;
}

double summed_value(const State& state, const CurvePlan& curve, Quantity q, int moment_coordinate) {
  if (is_moment(q)) {
    const ForcePart part = q == Quantity::Moment ? ForcePart::ActivePlusPassive : ForcePart::Active;
    return total_moment(state, curve.muscles, moment_coordinate, part, curve.direction);
  }
  double sum = 0.0;
  for (int m : curve.muscles) sum += quantity_value(state, m, q, moment_coordinate);
  return sum;
}

// The plot's labels, into `data`.
void label_plot(const Model& model, const PlotSpec& spec, const PlotPlan& plan, PlotData& data) {
  const Coordinate& swept = model.coordinates[plan.coordinate];
  const bool degrees = swept.kind == CoordinateKind::Rotational;
  data.x_label = swept.name + (degrees ? " (deg)" : " (m)");
  const std::string unit = quantity_unit(spec.quantity);
  data.y_label = quantity_label(spec.quantity) + (unit.empty() ? "" : " (" + unit + ")");
  data.title = quantity_label(spec.quantity);
  if (uses_moment_coordinate(spec.quantity)) {
    data.title += " about " + model.coordinates[plan.moment_coordinate].name;
  }
  if (!uses_moment_coordinate(spec.quantity) || plan.moment_coordinate != plan.coordinate) {
    data.title += " over " + swept.name;
  }
}

// The live curves of `spec` into data.curves[0, plan.curves.size()), reusing
// their storage; `state` is scratch (its vectors keep their capacity).
void compute_into(const Model& model, const State& pose, const PlotSpec& spec, const PlotPlan& plan,
                  State& state, PlotData& data) {
  const std::size_t points = static_cast<std::size_t>(spec.points);
  const bool degrees = model.coordinates[plan.coordinate].kind == CoordinateKind::Rotational;
  for (std::size_t c = 0; c < plan.curves.size(); ++c) {
    PlotCurve& curve = data.curves[c];
    curve.label = plan.curves[c].label;
    curve.snapshot = false;
    curve.x.resize(points);
    curve.y.resize(points);
  }
  // The points as sweep() takes them with step (to - from) / (points - 1): exact
  // multiples of the step from `from`, the last one exactly `to`.
  const double step = (spec.to - spec.from) / static_cast<double>(points - 1);
  state = pose;
  for (std::size_t i = 0; i < points; ++i) {
    const double x = i + 1 == points ? spec.to : spec.from + static_cast<double>(i) * step;
    state.q = pose.q;
    state.q[plan.coordinate] = x;
    // Muscles that the swept coordinate does not move are solved once.
    evaluate_muscles(model, i == 0 ? plan.needed : plan.changing, state);
    const double shown = degrees ? display_degrees(x) : x;
    for (std::size_t c = 0; c < plan.curves.size(); ++c) {
      const CurvePlan& curve = plan.curves[c];
      data.curves[c].x[i] = shown;
      data.curves[c].y[i] =
          curve.sum
              ? summed_value(state, curve, spec.quantity, plan.moment_coordinate)
              : quantity_value(state, curve.muscles[0], spec.quantity, plan.moment_coordinate);
    }
  }
}

}  // namespace

std::string quantity_label(Quantity q) {
  switch (q) {
    case Quantity::MuscleTendonLength:
      return "muscle-tendon length";
    case Quantity::FiberLength:
      return "fiber length";
    case Quantity::NormalizedFiberLength:
      return "normalized fiber length";
    case Quantity::TendonStretch:
      return "tendon stretch";
    case Quantity::TendonStrain:
      return "tendon strain";
    case Quantity::TendonForce:
      return "tendon force";
    case Quantity::ActiveForce:
      return "active force";
    case Quantity::PassiveForce:
      return "passive force";
    case Quantity::MomentArm:
      return "moment arm";
    case Quantity::Moment:
      return "moment";
    case Quantity::ActiveMoment:
      return "active moment";
  }
  return to_string(q);
}

std::string quantity_unit(Quantity q) {
  switch (q) {
    case Quantity::MuscleTendonLength:
    case Quantity::FiberLength:
    case Quantity::TendonStretch:
    case Quantity::MomentArm:
      return "m";
    case Quantity::NormalizedFiberLength:
    case Quantity::TendonStrain:
      return "";
    case Quantity::TendonForce:
    case Quantity::ActiveForce:
    case Quantity::PassiveForce:
      return "N";
    case Quantity::Moment:
    case Quantity::ActiveMoment:
      return "N m";
  }
  return "";
}

PlotData compute_plot(const Model& model, const State& pose, const PlotSpec& spec) {
  const PlotPlan plan = plan_plot(model, pose, spec);
  PlotData data;
  label_plot(model, spec, plan, data);
  data.curves.resize(plan.curves.size());
  State state;
  compute_into(model, pose, spec, plan, state, data);
  return data;
}

Plot::Plot(PlotSpec spec) : spec_(std::move(spec)) {}

void Plot::set_spec(PlotSpec spec) {
  spec_ = std::move(spec);
  data_.curves.erase(data_.curves.begin(),
                     data_.curves.begin() + static_cast<std::ptrdiff_t>(live_count_));
  live_count_ = 0;
}

void Plot::update(const Model& model, const State& pose) {
  const PlotPlan plan = plan_plot(model, pose, spec_);  // throws before anything changes
  label_plot(model, spec_, plan, data_);
  const std::size_t wanted = plan.curves.size();
  // Keep the live curves' storage when their count is unchanged (the usual case:
  // an edit or a pose change); otherwise make room before the snapshots.
  if (wanted > live_count_) {
    data_.curves.insert(data_.curves.begin() + static_cast<std::ptrdiff_t>(live_count_),
                        wanted - live_count_, PlotCurve{});
  } else if (wanted < live_count_) {
    data_.curves.erase(data_.curves.begin() + static_cast<std::ptrdiff_t>(wanted),
                       data_.curves.begin() + static_cast<std::ptrdiff_t>(live_count_));
  }
  live_count_ = wanted;
  compute_into(model, pose, spec_, plan, scratch_, data_);
}

void Plot::snapshot(const std::string& name) {
  PlotData live;
  live.curves.assign(data_.curves.begin(),
                     data_.curves.begin() + static_cast<std::ptrdiff_t>(live_count_));
  add_snapshots(live, name);
}

void Plot::add_snapshots(const PlotData& data, const std::string& name) {
  // A newer snapshot of the same name replaces the older one.
  std::vector<PlotCurve> kept(data_.curves.begin(),
                              data_.curves.begin() + static_cast<std::ptrdiff_t>(live_count_));
  std::vector<std::string> kept_names;
  for (std::size_t i = 0; i < snapshot_names_.size(); ++i) {
    if (snapshot_names_[i] == name) continue;
    kept.push_back(data_.curves[live_count_ + i]);
    kept_names.push_back(snapshot_names_[i]);
  }
  for (const PlotCurve& curve : data.curves) {
    PlotCurve copy = curve;
    copy.label = curve.label + " (" + name + ")";
    copy.snapshot = true;
    kept.push_back(std::move(copy));
    kept_names.push_back(name);
  }
  data_.curves = std::move(kept);
  snapshot_names_ = std::move(kept_names);
}

void Plot::clear_snapshots() {
  data_.curves.resize(live_count_);
  snapshot_names_.clear();
}

std::string plot_csv(const PlotData& data) {
  const std::vector<PlotCurve>& curves = data.curves;
  bool shared_x = true;
  for (const PlotCurve& c : curves) {
    if (c.x.size() != c.y.size()) {
      throw std::invalid_argument("the plot's curve '" + c.label + "' has " +
                                  std::to_string(c.x.size()) + " x values but " +
                                  std::to_string(c.y.size()) + " y values");
    }
    if (c.x != curves.front().x) shared_x = false;
  }
  std::string out;
  std::size_t rows = 0;
  if (shared_x) {
    out += csv_field(data.x_label);
    for (const PlotCurve& c : curves) out += "," + csv_field(c.label);
  } else {
    // Curves of different ranges (a snapshot before the range changed): an x
    // column for each.
    for (std::size_t i = 0; i < curves.size(); ++i) {
      out += (i ? "," : "") + csv_field(data.x_label + " [" + curves[i].label + "]") + "," +
             csv_field(curves[i].label);
    }
  }
  out += "\n";
  for (const PlotCurve& c : curves) rows = std::max(rows, c.x.size());
  for (std::size_t r = 0; r < rows; ++r) {
    if (shared_x) {
      out += format_number(curves.front().x[r]);
      for (const PlotCurve& c : curves) out += "," + format_number(c.y[r]);
    } else {
      for (std::size_t i = 0; i < curves.size(); ++i) {
        if (i) out += ",";
        if (r < curves[i].x.size()) {
          out += format_number(curves[i].x[r]) + "," + format_number(curves[i].y[r]);
        } else {
          out += ",";  // this curve has fewer points
        }
      }
    }
    out += "\n";
  }
  return out;
}

}  // namespace reconsim
