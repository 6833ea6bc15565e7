#include "reconsim/plot/MotionSeries.h"

#include <cmath>
#include <stdexcept>

#include "reconsim/io/Csv.h"
#include "reconsim/io/NumberFormat.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/model/NameSuggestion.h"
#include "reconsim/plot/PlotData.h"

namespace reconsim {

namespace {

using Kind = MotionQuantity::Kind;

struct NamedKind {
  const char* name;
  Kind kind;
};
// The motion-only quantities (the engine's muscle_tendon_length is the first name).
constexpr NamedKind kMotionKinds[] = {
    {"muscle_tendon_length_normalized", Kind::LengthNormalized},
    {"muscle_tendon_velocity", Kind::Velocity},
    {"muscle_tendon_velocity_normalized", Kind::VelocityNormalized},
};

// The names before Lua API 0.5.0 (docs/glossary.md): one concept, one name.
struct Renamed {
  const char* old_name;
  const char* new_name;
};
constexpr Renamed kRenamed[] = {
    {"mt_length", "muscle_tendon_length"},
    {"mt_length_normalized", "muscle_tendon_length_normalized"},
    {"mt_velocity", "muscle_tendon_velocity"},
    {"mt_velocity_normalized", "muscle_tendon_velocity_normalized"},
};

bool uses_moment_coordinate(const MotionQuantity& q) {
  return q.kind == Kind::Engine &&
         (q.engine == Quantity::MomentArm || q.engine == Quantity::Moment ||
          q.engine == Quantity::ActiveMoment);
}

bool needs_reference_length(const MotionQuantity& q) {
  return q.kind == Kind::LengthNormalized || q.kind == Kind::VelocityNormalized;
}

bool needs_velocity(const MotionQuantity& q) {
  return q.kind == Kind::Velocity || q.kind == Kind::VelocityNormalized;
}

// dq/dt at every frame: the derivative of the quadratic through three neighbouring frames
// (second order for uneven steps too), one-sided at the ends; a straight line for two frames.
std::vector<double> time_derivative(const std::vector<double>& t, const std::vector<double>& q) {
  const std::size_t n = t.size();
  std::vector<double> d(n, 0.0);
  if (n < 2) return d;
  if (n == 2) {
    d[0] = d[1] = (q[1] - q[0]) / (t[1] - t[0]);
    return d;
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h1 = t[i] - t[i - 1], h2 = t[i + 1] - t[i];
    d[i] = -h2 / (h1 * (h1 + h2)) * q[i - 1] + (h2 - h1) / (h1 * h2) * q[i] +
           h1 / (h2 * (h1 + h2)) * q[i + 1];
  }
  {
    const double h1 = t[1] - t[0], h2 = t[2] - t[1];
    d[0] = -(2 * h1 + h2) / (h1 * (h1 + h2)) * q[0] + (h1 + h2) / (h1 * h2) * q[1] -
           h1 / (h2 * (h1 + h2)) * q[2];
  }
  {
    const double h1 = t[n - 2] - t[n - 3], h2 = t[n - 1] - t[n - 2];
    d[n - 1] = h2 / (h1 * (h1 + h2)) * q[n - 3] - (h1 + h2) / (h1 * h2) * q[n - 2] +
               (h1 + 2 * h2) / (h2 * (h1 + h2)) * q[n - 1];
  }
  return d;
}

}  // namespace

std::optional<MotionQuantity> parse_motion_quantity(const std::string& name) {
  for (const NamedKind& k : kMotionKinds) {
    if (name == k.name) return MotionQuantity{k.kind, Quantity::MuscleTendonLength};
  }
  if (const std::optional<Quantity> q = parse_quantity(name)) {
    return MotionQuantity{Kind::Engine, *q};
  }
  return std::nullopt;
}

std::string to_string(const MotionQuantity& q) {
  if (q.kind == Kind::Engine) {
    return reconsim::to_string(q.engine);
  }
  for (const NamedKind& k : kMotionKinds) {
    if (q.kind == k.kind) return k.name;
  }
  return "?";
}

std::vector<std::string> motion_quantity_names() {
  std::vector<std::string> names = {reconsim::to_string(Quantity::MuscleTendonLength)};
  for (const NamedKind& k : kMotionKinds) names.push_back(k.name);
  for (Quantity q : all_quantities()) {
    if (q != Quantity::MuscleTendonLength) names.push_back(reconsim::to_string(q));
  }
  return names;
}

std::string renamed_motion_quantity(const std::string& name) {
  for (const Renamed& r : kRenamed) {
    if (name == r.old_name) return r.new_name;
  }
  return "";
}

std::string unknown_motion_quantity_message(const std::string& name) {
  const std::string renamed = renamed_motion_quantity(name);
  if (!renamed.empty()) return "quantity '" + name + "' is now '" + renamed + "'";
  std::string known;
  for (const std::string& n : motion_quantity_names()) known += (known.empty() ? "" : ", ") + n;
  return "unknown quantity '" + name + "' (known: " + known + ")";
}

std::string motion_quantity_unit(const MotionQuantity& q) {
  switch (q.kind) {
    case Kind::Engine:
      return quantity_unit(q.engine);
    case Kind::LengthNormalized:
      return "";
    case Kind::Velocity:
      return "m/s";
    case Kind::VelocityNormalized:
      return "1/s";
  }
  return "";
}

MotionSeries compute_motion_series(const Model& model, const State& pose, const Motion& motion,
                                   const ResolvedMapping& mapping, const MotionSeriesSpec& spec) {
  if (pose.q.size() != model.coordinates.size()) {
    throw std::invalid_argument("the pose was made for another model");
  }
  const std::size_t frames = motion.frame_count();
  if (frames == 0) throw std::invalid_argument("the motion has no frames");
  if (motion.rows.size() != frames)
    throw std::invalid_argument("the motion's rows and times differ");
  for (const ResolvedMap& map : mapping.maps) {
    if (map.column < 0 || map.column >= static_cast<int>(motion.names.size()) ||
        map.coordinate < 0 || map.coordinate >= static_cast<int>(model.coordinates.size())) {
      throw std::invalid_argument(
          "the coordinate mapping was resolved for another model or motion");
    }
  }
  std::vector<int> muscles;
  if (spec.muscles.empty()) {
    for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) muscles.push_back(m);
  }
  for (const std::string& name : spec.muscles) {
    const int m = model.find_muscle(name);
    if (m < 0) throw std::invalid_argument(unknown_name_message(model, ModelNameKind::Muscle, name));
    muscles.push_back(m);
  }
  if (muscles.empty()) throw std::invalid_argument("the model has no muscles");
  int moment_coordinate = -1;
  if (uses_moment_coordinate(spec.quantity)) {
    if (spec.moment_coordinate.empty()) {
      throw std::invalid_argument(to_string(spec.quantity) +
                                  " along a motion needs the coordinate it is about");
    }
    moment_coordinate = model.find_coordinate(spec.moment_coordinate);
    if (moment_coordinate < 0) {
      throw std::invalid_argument(
          unknown_name_message(model, ModelNameKind::Coordinate, spec.moment_coordinate));
    }
  }

  MotionSeries series;
  series.quantity = to_string(spec.quantity);
  series.unit = motion_quantity_unit(spec.quantity);
  series.time = motion.time;
  for (int m : muscles) series.labels.push_back(model.muscles[m].name);
  series.values.assign(muscles.size(), std::vector<double>(frames, 0.0));

  // The coordinates as the model takes them, frame by frame, and their rates.
  const std::size_t driven = mapping.maps.size();
  series.coordinate_values.assign(driven, std::vector<double>(frames, 0.0));
  series.clamped_frames.assign(driven, 0);
  for (std::size_t k = 0; k < driven; ++k) {
    const ResolvedMap& map = mapping.maps[k];
    series.coordinates.push_back(model.coordinates[map.coordinate].name);
    for (std::size_t f = 0; f < frames; ++f) {
      const double value = mapping.coordinate_value(model, motion, map, f);
      series.coordinate_values[k][f] = value;
      if (value != map.unclamped(motion, f)) ++series.clamped_frames[k];
    }
  }
  std::vector<std::vector<double>> rates;
  if (needs_velocity(spec.quantity)) {
    for (std::size_t k = 0; k < driven; ++k) {
      rates.push_back(time_derivative(motion.time, series.coordinate_values[k]));
    }
  }

  // The anatomical position's lengths, for the normalized quantities.
  std::vector<double> reference(model.muscles.size(), 0.0);
  if (needs_reference_length(spec.quantity)) {
    State anatomical(model);
    evaluate_muscles(model, muscles, anatomical);
    for (int m : muscles) {
      reference[m] = anatomical.muscles[m].muscle_tendon_length;
      if (!(reference[m] > 0)) {
        throw std::invalid_argument("muscle '" + model.muscles[m].name +
                                    "' has no length at the anatomical position to normalize by");
      }
    }
  }

  State state = pose;
  for (std::size_t f = 0; f < frames; ++f) {
    for (std::size_t k = 0; k < driven; ++k) {
      state.q[mapping.maps[k].coordinate] = series.coordinate_values[k][f];
    }
    evaluate_muscles(model, muscles, state);
    for (std::size_t c = 0; c < muscles.size(); ++c) {
      const int m = muscles[c];
      double value = 0.0;
      switch (spec.quantity.kind) {
        case Kind::Engine:
          value = quantity_value(state, m, spec.quantity.engine, moment_coordinate);
          break;
        case Kind::LengthNormalized:
          value = state.muscles[m].muscle_tendon_length / reference[m];
          break;
        case Kind::Velocity:
        case Kind::VelocityNormalized: {
          // dL/dt = sum dL/dq dq/dt, and the moment arm is -dL/dq.
          double rate = 0.0;
          for (std::size_t k = 0; k < driven; ++k) {
            rate -= state.moment_arm(m, mapping.maps[k].coordinate) * rates[k][f];
          }
          value = spec.quantity.kind == Kind::Velocity ? rate : rate / reference[m];
          break;
        }
      }
      series.values[c][f] = value;
    }
  }
  return series;
}

std::string motion_series_csv(const MotionSeries& series) {
  std::string out = "time (s)";
  for (const std::string& label : series.labels) out += "," + csv_field(label);
  out += "\n";
  for (std::size_t f = 0; f < series.time.size(); ++f) {
    out += format_number(series.time[f]);
    for (const std::vector<double>& curve : series.values) out += "," + format_number(curve[f]);
    out += "\n";
  }
  return out;
}

Motion motion_series_to_motion(const MotionSeries& series) {
  Motion motion;
  motion.header = {series.quantity, "version=1",
                   "Units are S.I. units (second, meters, Newtons, ...): " +
                       (series.unit.empty() ? std::string("a ratio") : series.unit)};
  motion.names = series.labels;
  motion.time = series.time;
  motion.in_degrees = false;
  motion.rows.assign(series.time.size(), std::vector<double>(series.labels.size(), 0.0));
  for (std::size_t c = 0; c < series.values.size(); ++c) {
    for (std::size_t f = 0; f < series.time.size(); ++f) motion.rows[f][c] = series.values[c][f];
  }
  return motion;
}

}  // namespace reconsim
