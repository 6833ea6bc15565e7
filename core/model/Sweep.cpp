#include "reconsim/model/Sweep.h"

#include <cmath>
#include <stdexcept>

#include "reconsim/model/MusclePath.h"

namespace reconsim {

namespace {

struct QuantityName {
  Quantity quantity;
  const char* name;
};

const QuantityName kQuantityNames[] = {
    {Quantity::MuscleTendonLength, "muscle_tendon_length"},
    {Quantity::FiberLength, "fiber_length"},
    {Quantity::NormalizedFiberLength, "normalized_fiber_length"},
    {Quantity::TendonStretch, "tendon_stretch"},
    {Quantity::TendonStrain, "tendon_strain"},
    {Quantity::TendonForce, "tendon_force"},
    {Quantity::ActiveForce, "active_force"},
    {Quantity::PassiveForce, "passive_force"},
    {Quantity::MomentArm, "moment_arm"},
    {Quantity::Moment, "moment"},
    {Quantity::ActiveMoment, "active_moment"},
};

constexpr std::size_t kMaxSweepPoints = 1000000;

std::vector<double> sample_points(double from, double to, double step) {
  if (!std::isfinite(from) || !std::isfinite(to) || !std::isfinite(step)) {
    throw std::invalid_argument("the sweep's range and step must be finite numbers");
  }
  if (from > to) throw std::invalid_argument("the sweep's range runs backwards (from > to)");
  if (!(step > 0)) throw std::invalid_argument("the sweep's step must be greater than zero");
  const double count = std::floor((to - from) / step + 1e-9);
  if (count + 2 > static_cast<double>(kMaxSweepPoints)) {
    throw std::invalid_argument("the sweep has too many points (limit 1000000)");
  }
  std::vector<double> x;
  x.reserve(static_cast<std::size_t>(count) + 2);
  // Multiplying rather than accumulating keeps the points exact multiples of the step.
  for (std::size_t i = 0; i <= static_cast<std::size_t>(count); ++i) x.push_back(from + i * step);
  if (to - x.back() > 1e-9 * std::max(step, std::abs(to))) {
    x.push_back(to);
  } else {
    x.back() = to;  // the last multiple is `to` but for rounding (either side): make it exact
  }
  return x;
}

void check_request(const Model& model, const State& pose, const SweepRequest& r) {
  const int coordinates = static_cast<int>(model.coordinates.size());
  if (r.coordinate < 0 || r.coordinate >= coordinates) {
    throw std::invalid_argument("the sweep's coordinate does not exist");
  }
  if (r.moment_coordinate >= coordinates) {
    throw std::invalid_argument("the moment coordinate does not exist");
  }
  if (pose.q.size() != model.coordinates.size()) {
    throw std::invalid_argument("the pose was made for another model");
  }
  if (r.muscles.empty()) throw std::invalid_argument("the sweep names no muscles");
  for (int m : r.muscles) {
    if (m < 0 || m >= static_cast<int>(model.muscles.size())) {
      throw std::invalid_argument("the sweep names a muscle that does not exist");
    }
  }
}

// The summed value at the state, counting only members with the requested sign
// for moments.
double summed_value(const State& state, const SweepRequest& r, int moment_coordinate) {
  if (r.quantity == Quantity::Moment || r.quantity == Quantity::ActiveMoment) {
    const ForcePart part =
        r.quantity == Quantity::Moment ? ForcePart::ActivePlusPassive : ForcePart::Active;
    return total_moment(state, r.muscles, moment_coordinate, part, r.direction);
  }
  double sum = 0.0;
  for (int m : r.muscles) sum += quantity_value(state, m, r.quantity, moment_coordinate);
  return sum;
}

}  // namespace

const char* to_string(Quantity q) {
  for (const QuantityName& n : kQuantityNames) {
    if (n.quantity == q) return n.name;
  }
  return "?";
}

std::optional<Quantity> parse_quantity(const std::string& name) {
  for (const QuantityName& n : kQuantityNames) {
    if (name == n.name) return n.quantity;
  }
  return std::nullopt;
}

const std::vector<Quantity>& all_quantities() {
  static const std::vector<Quantity> all = [] {
    std::vector<Quantity> q;
    for (const QuantityName& n : kQuantityNames) q.push_back(n.quantity);
    return q;
  }();
  return all;
}

double quantity_value(const State& state, int muscle, Quantity q, int moment_coordinate) {
  const MuscleTendonEquilibrium& e = state.muscles[muscle];
  switch (q) {
    case Quantity::MuscleTendonLength:
      return e.muscle_tendon_length;
    case Quantity::FiberLength:
      return e.fiber_length;
    case Quantity::NormalizedFiberLength:
      return e.normalized_fiber_length;
    case Quantity::TendonStretch:
      return e.tendon_stretch;
    case Quantity::TendonStrain:
      return e.tendon_strain;
    case Quantity::TendonForce:
      return e.tendon_force;
    case Quantity::ActiveForce:
      return e.active_tendon_force();
    case Quantity::PassiveForce:
      return e.passive_tendon_force();
    case Quantity::MomentArm:
      return state.moment_arm(muscle, moment_coordinate);
    case Quantity::Moment:
      return muscle_moment(state, muscle, moment_coordinate);
    case Quantity::ActiveMoment:
      return muscle_moment(state, muscle, moment_coordinate, ForcePart::Active);
  }
  return 0.0;
}

SweepResult sweep(const Model& model, const State& pose, const SweepRequest& request) {
  check_request(model, pose, request);
  const int moment_coordinate =
      request.moment_coordinate >= 0 ? request.moment_coordinate : request.coordinate;
  SweepResult result;
  result.x = sample_points(request.from, request.to, request.step);
  result.curves.assign(request.sum ? 1 : request.muscles.size(),
                       std::vector<double>(result.x.size()));
  // Muscles whose length does not depend on the swept coordinate are solved once.
  State state = pose;
  std::vector<int> changing;
  std::vector<int> constant;
  for (int m : request.muscles) {
    (muscle_depends_on(model, m, request.coordinate, state) ? changing : constant).push_back(m);
  }
  for (std::size_t i = 0; i < result.x.size(); ++i) {
    state.q = pose.q;
    state.q[request.coordinate] = result.x[i];
    evaluate_muscles(model, i == 0 ? request.muscles : changing, state);
    if (request.sum) {
      result.curves[0][i] = summed_value(state, request, moment_coordinate);
    } else {
      for (std::size_t m = 0; m < request.muscles.size(); ++m) {
        result.curves[m][i] =
            quantity_value(state, request.muscles[m], request.quantity, moment_coordinate);
      }
    }
  }
  return result;
}

GridResult grid(const Model& model, const State& pose, const SweepRequest& request,
                int second_coordinate, double second_from, double second_to, double second_step) {
  check_request(model, pose, request);
  if (second_coordinate < 0 || second_coordinate >= static_cast<int>(model.coordinates.size()) ||
      second_coordinate == request.coordinate) {
    throw std::invalid_argument(
        "the grid's second coordinate must exist and differ from the first");
  }
  const int moment_coordinate =
      request.moment_coordinate >= 0 ? request.moment_coordinate : request.coordinate;
  GridResult result;
  result.x = sample_points(request.from, request.to, request.step);
  result.y = sample_points(second_from, second_to, second_step);
  if (static_cast<double>(result.x.size()) * static_cast<double>(result.y.size()) >
      static_cast<double>(kMaxSweepPoints)) {
    throw std::invalid_argument("the grid has too many points (limit 1000000)");
  }
  result.values.resize(result.x.size() * result.y.size());
  State state = pose;
  for (std::size_t i = 0; i < result.x.size(); ++i) {
    for (std::size_t j = 0; j < result.y.size(); ++j) {
      state.q = pose.q;
      state.q[request.coordinate] = result.x[i];
      state.q[second_coordinate] = result.y[j];
      evaluate_muscles(model, request.muscles, state);
      result.values[i * result.y.size() + j] = summed_value(state, request, moment_coordinate);
    }
  }
  return result;
}

Peak peak_of(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.empty() || x.size() != y.size()) {
    throw std::invalid_argument("a peak needs a curve with as many x as y values");
  }
  Peak p{x[0], y[0], 0};
  for (std::size_t i = 1; i < y.size(); ++i) {
    if (y[i] > p.value) p = {x[i], y[i], i};
  }
  return p;
}

std::optional<double> parameter_change_for_force_drop(const Model& model, const State& pose,
                                                      int muscle, MuscleParameter parameter,
                                                      double fraction, ForcePart part) {
  if (parameter != MuscleParameter::TendonSlackLength &&
      parameter != MuscleParameter::OptimalFiberLength) {
    throw std::invalid_argument("only tendon slack length and optimal fiber length are searched");
  }
  if (!(fraction > 0 && fraction < 1)) {
    throw std::invalid_argument("the force drop must be a fraction between 0 and 1");
  }
  if (muscle < 0 || muscle >= static_cast<int>(model.muscles.size())) {
    throw std::invalid_argument("no such muscle");
  }
  Model changed = model;
  State state = pose;
  const double original = model.parameter(muscle, parameter);
  auto force_with = [&](double value) {
    changed.muscles[muscle].parameter(parameter) = value;
    state.q = pose.q;
    evaluate_muscles(changed, {muscle}, state);
    const MuscleTendonEquilibrium& e = state.muscles[muscle];
    return part == ForcePart::Active    ? e.active_tendon_force()
           : part == ForcePart::Passive ? e.passive_tendon_force()
                                        : e.tendon_force;
  };
  const double target = (1.0 - fraction) * force_with(original);
  if (!(target > 0)) return std::nullopt;  // no force to lower

  // Walk outwards in small steps both ways; bisect the first crossing found.
  const double step = original * 0.0025;
  std::optional<double> best;
  for (double sign : {+1.0, -1.0}) {
    double inside = 0.0;  // a change that keeps the force above the target
    for (int k = 1; k <= 200; ++k) {
      const double change = sign * k * step;
      if (original + change <= 0) break;
      if (force_with(original + change) > target) {
        inside = change;
        continue;
      }
      double outside = change;
      for (int i = 0; i < 60; ++i) {
        const double middle = 0.5 * (inside + outside);
        (force_with(original + middle) > target ? inside : outside) = middle;
      }
      const double found = 0.5 * (inside + outside);
      if (!best || std::abs(found) < std::abs(*best)) best = found;
      break;
    }
  }
  return best;
}

}  // namespace reconsim
