#include "reconsim/model/muscles/Thelen2003Muscle.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "reconsim/model/MuscleTendon.h"
#include "reconsim/model/muscles/CompliantEquilibrium.h"
#include "reconsim/model/muscles/FixedWidthPennation.h"

namespace reconsim {

namespace {

const char* const kNames[] = {"FmaxTendonStrain", "FmaxMuscleStrain", "KshapeActive",
                              "KshapePassive",    "Af",               "Flen",
                              "fv_linear_extrap_threshold", "maximum_pennation_angle",
                              "minimum_activation"};

double* field(Thelen2003Parameters& p, int i) {
  double* fields[] = {&p.fmax_tendon_strain, &p.fmax_muscle_strain,
                      &p.kshape_active,      &p.kshape_passive,
                      &p.af,                 &p.flen,
                      &p.fv_linear_extrap_threshold, &p.maximum_pennation_angle,
                      &p.minimum_activation};
  return fields[i];
}

constexpr double kToeForce = 0.33;  // force / F0M where the toe ends
constexpr double kToeShape = 3.0;

}  // namespace

Thelen2003Muscle::Thelen2003Muscle(const Thelen2003Parameters& p) : p_(p) {
  if (!(p.fmax_tendon_strain > 0) || !(p.fmax_muscle_strain > 0) || !(p.kshape_active > 0) ||
      !(p.kshape_passive > 0) || !(p.af > 0) || !(p.flen > 1)) {
    throw std::invalid_argument(
        "Thelen curve parameters out of range (strains, shapes and Af must be > 0, Flen > 1)");
  }
  if (!(p.maximum_pennation_angle >= 0 && p.maximum_pennation_angle <= M_PI / 2)) {
    throw std::invalid_argument("maximum_pennation_angle must be in [0, pi/2]");
  }
  if (!(p.minimum_activation >= 0 && p.minimum_activation < 1)) {
    throw std::invalid_argument("minimum_activation must be in [0, 1)");
  }
  // The toe's end: where the exponential toe and the line meet with equal slope
  // (Thelen 2003's tendon, as OpenSim writes it).
  const double e3 = std::exp(3.0);
  toe_strain_ = 99.0 * p.fmax_tendon_strain * e3 / (166.0 * e3 - 67.0);
  linear_stiffness_ = 0.67 / (p.fmax_tendon_strain - toe_strain_);
}

std::shared_ptr<const MuscleModel> Thelen2003Muscle::from_properties(
    const MuscleModelProperties& props) {
  Thelen2003Parameters p;
  for (int i = 0; i < 9; ++i) *field(p, i) = property_or(props, kNames[i], *field(p, i));
  return std::make_shared<Thelen2003Muscle>(p);
}

MuscleModelProperties Thelen2003Muscle::properties() const {
  MuscleModelProperties out;
  Thelen2003Parameters p = p_;
  for (int i = 0; i < 9; ++i) out.emplace_back(kNames[i], *field(p, i));
  return out;
}

double Thelen2003Muscle::active_force_length(double lm_n, double& slope) const {
  const double d = lm_n - 1.0;
  const double f = std::exp(-d * d / p_.kshape_active);
  slope = -2.0 * d / p_.kshape_active * f;
  return f;
}

double Thelen2003Muscle::passive_force_length(double lm_n, double& slope) const {
  slope = 0.0;
  if (!(lm_n > 1.0)) return 0.0;
  const double k = p_.kshape_passive / p_.fmax_muscle_strain;
  const double e = std::exp(k * (lm_n - 1.0));
  const double scale = 1.0 / (std::exp(p_.kshape_passive) - 1.0);
  slope = k * e * scale;
  return (e - 1.0) * scale;
}

double Thelen2003Muscle::tendon_force_length(double lt_n, double& slope) const {
  const double x = lt_n - 1.0;
  if (x > toe_strain_) {
    slope = linear_stiffness_;
    return linear_stiffness_ * (x - toe_strain_) + kToeForce;
  }
  if (x > 0.0) {
    const double scale = kToeForce / (std::exp(kToeShape) - 1.0);
    const double e = std::exp(kToeShape * x / toe_strain_);
    slope = scale * e * kToeShape / toe_strain_;
    return scale * (e - 1.0);
  }
  slope = 0.0;
  return 0.0;
}

MuscleTendonEquilibrium Thelen2003Muscle::solve_isometric(const MuscleTendonParameters& p, double lmt,
                                                           double fiber_length_guess) const {
  const double l0 = p.optimal_fiber_length, ls = p.tendon_slack_length, f0 = p.max_force;
  const FixedWidthPennation pennation(l0, p.pennation_angle, p_.maximum_pennation_angle);
  const double minimum = pennation.minimum_fiber_length();
  const double a = std::clamp(p.activation, p_.minimum_activation, 1.0);
  auto fibers = [&](double lm_n, double& slope) {
    double as, ps;
    const double active = active_force_length(lm_n, as);
    const double passive = passive_force_length(lm_n, ps);
    slope = a * as + ps;
    return a * active + passive;
  };
  auto tendon = [&](double lt_n, double& slope) { return tendon_force_length(lt_n, slope); };
  const CompliantSolution s = solve_compliant(pennation, l0, ls, lmt, minimum, f0, fiber_length_guess, 20, fibers, tendon);

  MuscleTendonEquilibrium e;
  e.muscle_tendon_length = lmt;
  e.iterations = s.iterations;
  const double lm = s.fiber_length;
  const double alpha = pennation.angle(lm);
  const double c = std::cos(alpha);
  e.fiber_length = lm;
  e.normalized_fiber_length = lm / l0;
  e.pennation_angle = alpha;
  e.tendon_length = lmt - lm * c;
  e.tendon_stretch = e.tendon_length - ls;
  e.tendon_strain = e.tendon_stretch / ls;
  e.fiber_at_minimum = s.at_minimum;
  double slope;
  // A clamped fiber's active force is zero; its passive force is still reported.
  e.passive_fiber_force = f0 * passive_force_length(e.normalized_fiber_length, slope);
  e.tendon_force = f0 * tendon_force_length(e.tendon_length / ls, slope);
  if (!s.at_minimum) {
    // At equilibrium the active part is what the tendon carries beyond the passive
    // fibers (OpenSim derives its force-velocity multiplier so).
    e.active_fiber_force = c > 0 ? e.tendon_force / c - e.passive_fiber_force : 0.0;
  }
  e.slack = e.tendon_force == 0.0;
  return e;
}

ScalarFunction Thelen2003Muscle::sampled_curve(MuscleCurve curve) const {
  std::vector<double> x, y;
  double slope;
  switch (curve) {
    case MuscleCurve::TendonForceLength:
      for (int i = 0; i <= 120; ++i) {
        const double strain = -0.01 + (2.0 * p_.fmax_tendon_strain + 0.01) * i / 120;
        x.push_back(strain);
        y.push_back(tendon_force_length(1.0 + strain, slope));
      }
      break;
    case MuscleCurve::ActiveForceLength:
      for (int i = 0; i <= 120; ++i) {
        x.push_back(3.0 * i / 120);
        y.push_back(active_force_length(x.back(), slope));
      }
      break;
    case MuscleCurve::PassiveForceLength:
      for (int i = 0; i <= 120; ++i) {
        x.push_back(0.5 + 1.5 * i / 120);
        y.push_back(passive_force_length(x.back(), slope));
      }
      break;
    case MuscleCurve::ForceVelocity:
      for (int i = 0; i <= 120; ++i) {  // Thelen's equations 6 and 7 at full activation
        const double f = p_.fv_linear_extrap_threshold * p_.flen * i / 120;
        const double b = f <= 1.0 ? 1.0 + f / p_.af
                                  : (2.0 + 2.0 / p_.af) * (p_.flen - f) / (p_.flen - 1.0);
        x.push_back((f - 1.0) / b);
        y.push_back(f);
      }
      break;
  }
  return ScalarFunction(FunctionKind::NaturalCubicSpline, x, y);
}

}  // namespace reconsim
