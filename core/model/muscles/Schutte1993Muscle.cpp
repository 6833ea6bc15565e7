#include "reconsim/model/muscles/Schutte1993Muscle.h"

#include <algorithm>
#include <cmath>

#include "reconsim/model/MuscleTendon.h"

namespace reconsim {

namespace {

const char* const kNames[] = {"time_scale", "activation1", "activation2", "damping"};
const double kDefaults[] = {0.1, 7.667, 1.459854, 0.1};

constexpr double kRoundoff = 2e-13;      // SIMM's ROUNDOFF_ERROR
constexpr double kForceError = 0.01;     // N: where OpenSim's iteration stops
constexpr int kMaxIterations = 100;

double curve(const ScalarFunction* f, double x) { return f ? f->value(x) : 0.0; }

// The pennation of fibers of constant thickness; 90 degrees where they are no
// longer than the thickness.
double pennation(double fiber, double l0, double alpha0) {
  if (fiber < kRoundoff) return 0.0;
  const double s = l0 * std::sin(alpha0) / fiber;
  if (s <= -1.0 || s >= 1.0) return M_PI / 2;
  return std::asin(s);
}

}  // namespace

Schutte1993Muscle::Schutte1993Muscle(MuscleModelProperties properties)
    : properties_(std::move(properties)) {}

std::shared_ptr<const MuscleModel> Schutte1993Muscle::from_properties(
    const MuscleModelProperties& props) {
  MuscleModelProperties kept;
  for (int i = 0; i < 4; ++i) kept.emplace_back(kNames[i], property_or(props, kNames[i], kDefaults[i]));
  return std::make_shared<Schutte1993Muscle>(kept);
}

ScalarFunction Schutte1993Muscle::sampled_curve(MuscleCurve) const { return ScalarFunction(); }

MuscleTendonEquilibrium Schutte1993Muscle::solve_isometric(const MuscleTendonParameters& p,
                                                           double lmt, double) const {
  const double l0 = p.optimal_fiber_length, ls = p.tendon_slack_length, f0 = p.max_force;
  const double alpha0 = p.pennation_angle, a = p.activation;
  const double width = l0 * std::sin(alpha0);
  auto active = [&](double fiber) { return std::max(curve(p.active_force_length, fiber / l0), 0.0); };
  auto passive = [&](double fiber) {
    return std::max(curve(p.passive_force_length, fiber / l0), 0.0);
  };
  auto tendon = [&](double tl) {  // normalized
    const double strain = tl / ls - 1.0;
    return strain < 0.0 ? 0.0 : curve(p.tendon_force_length, strain);
  };

  MuscleTendonEquilibrium e;
  e.muscle_tendon_length = lmt;
  double fiber = 0.0;
  if (l0 < kRoundoff) {
    fiber = 0.0;
  } else if (lmt < ls) {  // slack: the fibers stand across the muscle's thickness
    fiber = width;
  } else {
    // From the optimal length, or the fibers that leave the tendon just slack.
    fiber = l0;
    double c = std::cos(pennation(fiber, l0, alpha0));
    double tl = lmt - fiber * c;
    if (tl < ls) {
      tl = ls;
      c = std::cos(std::atan(width / (lmt - tl)));
      fiber = std::max((lmt - tl) / c, width);
    }
    // Steps sized by estimated stiffnesses while the error keeps its sign, and by
    // interpolating between the last two fiber lengths once it changes sign.
    double error = 0.0, old_fiber = std::nan("");
    for (int i = 0; i < kMaxIterations; ++i) {
      const double act = active(fiber) * a;
      const double pas = passive(fiber);
      const double fiber_force = (act + pas) * f0 * c;
      const double strain = tl / ls - 1.0;
      const double tendon_force = tendon(tl) * f0;
      double old_error = error;
      error = tendon_force - fiber_force;
      if (std::abs(error) <= kForceError) break;
      if (i == 0) old_error = error;
      if ((error >= 0) != (old_error >= 0)) {
        const double percent = std::abs(error) / (std::abs(error) + std::abs(old_error));
        const double previous = old_fiber;
        old_fiber = fiber;
        fiber += percent * (previous - fiber);
      } else {
        // A tendon too compliant for the step is stiffened by the force the
        // fibers pull (SIMM's tendon of 1200 / 32 F0M / lsT at full stress).
        double tendon_stiffness =
            (strain < 0.0 ? 0.0 : curve(p.tendon_force_length, strain)) * f0 / ls;
        const double min_tendon_stiffness = (act + pas) * 1200.0 * f0 / (32.0 * ls);
        tendon_stiffness = std::max(tendon_stiffness, min_tendon_stiffness);
        // (The curves' values, unclamped and without activation, as OpenSim has it.)
        const double fiber_stiffness = f0 / l0 * (curve(p.active_force_length, fiber / l0) +
                                                  curve(p.passive_force_length, fiber / l0));
        double change = std::abs(error / (fiber_stiffness / c + tendon_stiffness));
        if (std::abs(change / l0) > 0.5) change = 0.5 * l0;
        old_fiber = fiber;
        fiber += error > 0.0 ? change : -change;
      }
      c = std::cos(pennation(fiber, l0, alpha0));
      tl = lmt - fiber * c;
      if (tl < ls) {
        tl = ls;
        c = std::cos(std::atan(width / (lmt - tl)));
        fiber = (lmt - tl) / c;
      }
    }
  }
  // What OpenSim reports: the forces at the fiber length the iteration left.
  const double alpha = pennation(fiber, l0, alpha0);
  const double c = std::cos(alpha);
  e.fiber_length = fiber;
  e.normalized_fiber_length = l0 > 0 ? fiber / l0 : 0.0;
  e.pennation_angle = alpha;
  e.tendon_length = lmt - fiber * c;
  e.tendon_stretch = e.tendon_length - ls;
  e.tendon_strain = e.tendon_stretch / ls;
  if (l0 >= kRoundoff && lmt >= ls) {
    e.tendon_force = f0 * tendon(e.tendon_length);
    e.passive_fiber_force = f0 * passive(fiber);
    e.active_fiber_force = f0 * active(fiber) * a;
  }
  e.slack = e.tendon_force == 0.0;
  return e;
}

}  // namespace reconsim
