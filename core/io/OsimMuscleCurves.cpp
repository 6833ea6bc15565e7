#include "reconsim/io/OsimMuscleCurves.h"

#include <cmath>
#include <vector>

namespace reconsim::osim {

double thelen_active_force_length(const ThelenParameters& p, double l) {
  return std::exp(-(l - 1.0) * (l - 1.0) / p.kshape_active);
}

double thelen_passive_force_length(const ThelenParameters& p, double l) {
  if (l <= 1.0) return 0.0;
  return (std::exp(p.kshape_passive * (l - 1.0) / p.fmax_muscle_strain) - 1.0) /
         (std::exp(p.kshape_passive) - 1.0);
}

namespace {
struct TendonToe {
  double e_toe, k_lin;
};
TendonToe tendon_toe(const ThelenParameters& p) {
  const double e3 = std::exp(3.0);
  const double e_toe = 99.0 * p.fmax_tendon_strain * e3 / (166.0 * e3 - 67.0);
  return {e_toe, 0.67 / (p.fmax_tendon_strain - e_toe)};
}
}  // namespace

double thelen_tendon_force_length(const ThelenParameters& p, double x) {
  const double k_toe = 3.0, f_toe = 0.33;
  const TendonToe t = tendon_toe(p);
  if (x > t.e_toe) return t.k_lin * (x - t.e_toe) + f_toe;
  if (x > 0.0) return f_toe / (std::exp(k_toe) - 1.0) * (std::exp(k_toe * x / t.e_toe) - 1.0);
  return 0.0;
}

double thelen_normalized_velocity(const ThelenParameters& p, double fm) {
  // a = 1 and fal = 1 in calcdlceN: concentric below 1, eccentric above.
  const double b =
      fm <= 1.0 ? 1.0 + fm / p.af : (2.0 + 2.0 / p.af) * (p.flen - fm) / (p.flen - 1.0);
  return (fm - 1.0) / b;
}

ScalarFunction thelen_active_curve(const ThelenParameters& p) {
  std::vector<double> x, y;
  for (int i = 0; i <= 60; ++i) {  // 0 to 3 optimal lengths, every 0.05
    x.push_back(0.05 * i);
    y.push_back(thelen_active_force_length(p, x.back()));
  }
  return ScalarFunction(FunctionKind::NaturalCubicSpline, x, y);
}

ScalarFunction thelen_passive_curve(const ThelenParameters& p) {
  std::vector<double> x{-5.0, 0.5, 0.998, 0.999, 1.0}, y(5, 0.0);
  for (int i = 1; i <= 50; ++i) {  // to 2 optimal lengths, every 0.02
    x.push_back(1.0 + 0.02 * i);
    y.push_back(thelen_passive_force_length(p, x.back()));
  }
  return ScalarFunction(FunctionKind::NaturalCubicSpline, x, y);
}

ScalarFunction thelen_tendon_curve(const ThelenParameters& p) {
  const TendonToe t = tendon_toe(p);
  std::vector<double> x{-1.0, -0.002, -0.001, 0.0}, y(4, 0.0);
  const int toe_steps = 32;
  const double h = t.e_toe / toe_steps;
  for (int i = 1; i <= toe_steps; ++i) {
    x.push_back(h * i);
    y.push_back(thelen_tendon_force_length(p, x.back()));
  }
  // The linear part: the toe's curvature stops at its end, which makes a spline
  // ring; knots at the toe's spacing, then ever wider, damp it within a few knots.
  for (double step = h, at = t.e_toe + h; at < t.e_toe + 0.2; step *= 1.5, at += step) {
    x.push_back(at);
    y.push_back(thelen_tendon_force_length(p, at));
  }
  return ScalarFunction(FunctionKind::NaturalCubicSpline, x, y);
}

ScalarFunction thelen_force_velocity_curve(const ThelenParameters& p) {
  std::vector<double> x, y;
  const double top = p.fv_linear_extrap_threshold * p.flen;
  for (int i = 0; i <= 20; ++i) {  // shortening: force 0 .. 1
    const double f = 0.05 * i;
    x.push_back(thelen_normalized_velocity(p, f));
    y.push_back(f);
  }
  for (int i = 1; i <= 10; ++i) {  // lengthening: force 1 .. the extrapolation threshold
    const double f = 1.0 + (top - 1.0) * i / 10.0;
    x.push_back(thelen_normalized_velocity(p, f));
    y.push_back(f);
  }
  return ScalarFunction(FunctionKind::NaturalCubicSpline, x, y);
}

}  // namespace reconsim::osim
