#include "reconsim/model/muscles/Millard2012Muscle.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "reconsim/model/MuscleTendon.h"
#include "reconsim/model/muscles/CompliantEquilibrium.h"
#include "reconsim/model/muscles/FixedWidthPennation.h"

namespace reconsim {

namespace {

// The property names, in the order properties() gives them.
constexpr const char* kActive = "ActiveForceLengthCurve.";
constexpr const char* kPassive = "FiberForceLengthCurve.";
constexpr const char* kTendon = "TendonForceLengthCurve.";
constexpr const char* kVelocity = "ForceVelocityCurve.";

std::string key(const char* prefix, const char* name) { return std::string(prefix) + name; }

std::optional<double> optional_property(const MuscleModelProperties& props,
                                        const std::string& name) {
  if (!has_property(props, name)) return std::nullopt;
  return property_or(props, name, 0.0);
}

// Samples of a curve at `n` + 1 evenly spaced points of [from, to], shifted in x.
ScalarFunction sampled(const QuinticBezierCurve& curve, double from, double to, int n,
                       double shift = 0.0) {
  std::vector<double> x, y;
  for (int i = 0; i <= n; ++i) {
    const double at = from + (to - from) * i / n;
    x.push_back(at - shift);
    y.push_back(curve.value(at));
  }
  return ScalarFunction(FunctionKind::NaturalCubicSpline, x, y);
}

}  // namespace

Millard2012Muscle::Millard2012Muscle(const Millard2012Parameters& p)
    : p_(p),
      active_(millard::active_force_length_curve(p.active)),
      passive_(millard::fiber_force_length_curve(p.passive)),
      tendon_(millard::tendon_force_length_curve(p.tendon)),
      force_velocity_(millard::force_velocity_curve(p.force_velocity)) {
  if (!(p.maximum_pennation_angle >= 0 && p.maximum_pennation_angle <= M_PI / 2)) {
    throw std::invalid_argument("maximum_pennation_angle must be in [0, pi/2]");
  }
  if (!(p.minimum_activation >= 0 && p.minimum_activation < 1)) {
    throw std::invalid_argument("minimum_activation must be in [0, 1)");
  }
  if (!(p.fiber_damping >= 0)) throw std::invalid_argument("fiber_damping must be >= 0");
}

std::shared_ptr<const MuscleModel> Millard2012Muscle::from_properties(
    const MuscleModelProperties& props) {
  Millard2012Parameters p;
  auto get = [&](const char* prefix, const char* name, double& value) {
    value = property_or(props, key(prefix, name), value);
  };
  get(kActive, "min_norm_active_fiber_length", p.active.min_norm_active_fiber_length);
  get(kActive, "transition_norm_fiber_length", p.active.transition_norm_fiber_length);
  get(kActive, "max_norm_active_fiber_length", p.active.max_norm_active_fiber_length);
  get(kActive, "shallow_ascending_slope", p.active.shallow_ascending_slope);
  get(kActive, "minimum_value", p.active.minimum_value);
  get(kPassive, "strain_at_zero_force", p.passive.strain_at_zero_force);
  get(kPassive, "strain_at_one_norm_force", p.passive.strain_at_one_norm_force);
  p.passive.stiffness_at_low_force = optional_property(props, key(kPassive, "stiffness_at_low_force"));
  p.passive.stiffness_at_one_norm_force =
      optional_property(props, key(kPassive, "stiffness_at_one_norm_force"));
  p.passive.curviness = optional_property(props, key(kPassive, "curviness"));
  get(kTendon, "strain_at_one_norm_force", p.tendon.strain_at_one_norm_force);
  p.tendon.stiffness_at_one_norm_force =
      optional_property(props, key(kTendon, "stiffness_at_one_norm_force"));
  p.tendon.norm_force_at_toe_end = optional_property(props, key(kTendon, "norm_force_at_toe_end"));
  p.tendon.curviness = optional_property(props, key(kTendon, "curviness"));
  get(kVelocity, "concentric_slope_at_vmax", p.force_velocity.concentric_slope_at_vmax);
  get(kVelocity, "concentric_slope_near_vmax", p.force_velocity.concentric_slope_near_vmax);
  get(kVelocity, "isometric_slope", p.force_velocity.isometric_slope);
  get(kVelocity, "eccentric_slope_at_vmax", p.force_velocity.eccentric_slope_at_vmax);
  get(kVelocity, "eccentric_slope_near_vmax", p.force_velocity.eccentric_slope_near_vmax);
  get(kVelocity, "max_eccentric_velocity_force_multiplier",
      p.force_velocity.max_eccentric_velocity_force_multiplier);
  get(kVelocity, "concentric_curviness", p.force_velocity.concentric_curviness);
  get(kVelocity, "eccentric_curviness", p.force_velocity.eccentric_curviness);
  p.ignore_tendon_compliance =
      property_or(props, "ignore_tendon_compliance", p.ignore_tendon_compliance ? 1 : 0) != 0;
  p.fiber_damping = property_or(props, "fiber_damping", p.fiber_damping);
  p.maximum_pennation_angle = property_or(props, "maximum_pennation_angle", p.maximum_pennation_angle);
  p.minimum_activation = property_or(props, "minimum_activation", p.minimum_activation);
  return std::make_shared<Millard2012Muscle>(p);
}

MuscleModelProperties Millard2012Muscle::properties() const {
  MuscleModelProperties out = {
      {"ignore_tendon_compliance", p_.ignore_tendon_compliance ? 1.0 : 0.0},
      {"fiber_damping", p_.fiber_damping},
      {"maximum_pennation_angle", p_.maximum_pennation_angle},
      {"minimum_activation", p_.minimum_activation},
      {key(kActive, "min_norm_active_fiber_length"), p_.active.min_norm_active_fiber_length},
      {key(kActive, "transition_norm_fiber_length"), p_.active.transition_norm_fiber_length},
      {key(kActive, "max_norm_active_fiber_length"), p_.active.max_norm_active_fiber_length},
      {key(kActive, "shallow_ascending_slope"), p_.active.shallow_ascending_slope},
      {key(kActive, "minimum_value"), p_.active.minimum_value},
      {key(kVelocity, "concentric_slope_at_vmax"), p_.force_velocity.concentric_slope_at_vmax},
      {key(kVelocity, "concentric_slope_near_vmax"), p_.force_velocity.concentric_slope_near_vmax},
      {key(kVelocity, "isometric_slope"), p_.force_velocity.isometric_slope},
      {key(kVelocity, "eccentric_slope_at_vmax"), p_.force_velocity.eccentric_slope_at_vmax},
      {key(kVelocity, "eccentric_slope_near_vmax"), p_.force_velocity.eccentric_slope_near_vmax},
      {key(kVelocity, "max_eccentric_velocity_force_multiplier"),
       p_.force_velocity.max_eccentric_velocity_force_multiplier},
      {key(kVelocity, "concentric_curviness"), p_.force_velocity.concentric_curviness},
      {key(kVelocity, "eccentric_curviness"), p_.force_velocity.eccentric_curviness},
      {key(kPassive, "strain_at_zero_force"), p_.passive.strain_at_zero_force},
      {key(kPassive, "strain_at_one_norm_force"), p_.passive.strain_at_one_norm_force}};
  auto optional = [&](const char* prefix, const char* name, const std::optional<double>& v) {
    if (v) out.emplace_back(key(prefix, name), *v);
  };
  optional(kPassive, "stiffness_at_low_force", p_.passive.stiffness_at_low_force);
  optional(kPassive, "stiffness_at_one_norm_force", p_.passive.stiffness_at_one_norm_force);
  optional(kPassive, "curviness", p_.passive.curviness);
  out.emplace_back(key(kTendon, "strain_at_one_norm_force"), p_.tendon.strain_at_one_norm_force);
  optional(kTendon, "stiffness_at_one_norm_force", p_.tendon.stiffness_at_one_norm_force);
  optional(kTendon, "norm_force_at_toe_end", p_.tendon.norm_force_at_toe_end);
  optional(kTendon, "curviness", p_.tendon.curviness);
  return out;
}

double Millard2012Muscle::minimum_fiber_length(double l0, double alpha0) const {
  const FixedWidthPennation pennation(l0, alpha0, p_.maximum_pennation_angle);
  // Never below SimTK's SignificantReal (eps^(7/8)), as OpenSim.
  return std::max(std::pow(std::numeric_limits<double>::epsilon(), 0.875),
                  std::max(p_.active.min_norm_active_fiber_length * l0,
                           pennation.minimum_fiber_length()));
}

MuscleTendonEquilibrium Millard2012Muscle::solve_isometric(const MuscleTendonParameters& p, double lmt,
                                                           double fiber_length_guess) const {
  const double l0 = p.optimal_fiber_length, ls = p.tendon_slack_length, f0 = p.max_force;
  const FixedWidthPennation pennation(l0, p.pennation_angle, p_.maximum_pennation_angle);
  const double minimum = minimum_fiber_length(l0, p.pennation_angle);
  const double a = std::clamp(p.activation, p_.minimum_activation, 1.0);
  auto fibers = [&](double lm_n, double& slope) {
    double as, ps;
    const double active = active_.value_and_slope(lm_n, as);
    const double passive = passive_.value_and_slope(lm_n, ps);
    slope = a * as + ps;
    return a * active + passive;
  };

  MuscleTendonEquilibrium e;
  e.muscle_tendon_length = lmt;
  double lm = 0.0;
  bool at_minimum = false;
  if (p_.ignore_tendon_compliance) {
    lm = std::max(pennation.fiber_length(lmt, ls), minimum);
    at_minimum = lm <= minimum;
  } else {
    auto tendon = [&](double lt_n, double& slope) { return tendon_.value_and_slope(lt_n, slope); };
    const CompliantSolution s = solve_compliant(pennation, l0, ls, lmt, minimum, f0, fiber_length_guess, 200, fibers, tendon);
    lm = s.fiber_length;
    at_minimum = s.at_minimum || lm <= minimum;
    e.iterations = s.iterations;
  }
  const double alpha = pennation.angle(lm);
  const double c = std::cos(alpha);
  e.fiber_length = lm;
  e.normalized_fiber_length = lm / l0;
  e.pennation_angle = alpha;
  e.tendon_length = lmt - lm * c;
  e.tendon_stretch = e.tendon_length - ls;
  e.tendon_strain = e.tendon_stretch / ls;
  e.fiber_at_minimum = at_minimum;
  if (!at_minimum) {  // a clamped fiber carries nothing
    e.active_fiber_force = f0 * a * active_.value(e.normalized_fiber_length);
    e.passive_fiber_force = f0 * passive_.value(e.normalized_fiber_length);
  }
  e.tendon_force = p_.ignore_tendon_compliance
                       ? (e.active_fiber_force + e.passive_fiber_force) * c
                       : f0 * tendon_.value(e.tendon_length / ls);
  e.slack = e.tendon_force == 0.0;
  return e;
}

ScalarFunction Millard2012Muscle::sampled_curve(MuscleCurve curve) const {
  switch (curve) {
    case MuscleCurve::TendonForceLength:  // x: strain = lT / lsT - 1
      return sampled(tendon_, 1.0 - 0.01, tendon_.x_end() + 0.5 * (tendon_.x_end() - 1.0), 120, 1.0);
    case MuscleCurve::ActiveForceLength:
      return sampled(active_, active_.x_begin() - 0.1, active_.x_end() + 0.1, 120);
    case MuscleCurve::PassiveForceLength:
      return sampled(passive_, passive_.x_begin() - 0.1, passive_.x_end() + 0.2, 120);
    case MuscleCurve::ForceVelocity:
      return sampled(force_velocity_, -1.0, 1.0, 120);
  }
  return ScalarFunction();
}

}  // namespace reconsim
