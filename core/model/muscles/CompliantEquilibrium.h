// The static equilibrium of fibers of constant thickness in series with an elastic
// tendon, shared by the models that have one (Millard 2012, Thelen 2003):
//   fiber force along the tendon  =  tendon force,
// found as a root of r(lM) = F(lM) cos(alpha) - T(lT) with lT = lMT - lM cos(alpha).
// r rises with lM (longer fibers, shorter tendon), from the shortest fiber to the
// fiber that leaves the tendon just slack, where r >= 0. It is solved as OpenSim
// solves it (Newton's steps from the tendon stretched by 1%, to a force error of
// 1e-8 F0M), so that where r is nearly flat (fibers about to go slack) or has
// more than one root the same fiber length is found; where OpenSim's steps would
// not converge, Newton's steps kept inside that bracket finish the job. From a
// guess (a pose's table) plain Newton steps are taken first, and kept where they
// give OpenSim's answer to a nanometre.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "reconsim/model/muscles/FixedWidthPennation.h"

namespace reconsim {

struct CompliantSolution {
  double fiber_length = 0.0;
  // The fibers pull harder than the tendon even at their shortest: they stay there
  // (OpenSim's clamped fiber state).
  bool at_minimum = false;
  int iterations = 0;
};

// `fibers(lM / l0M, slope)`: the fibers' force / F0M and its slope in lM / l0M;
// `tendon(lT / lsT, slope)`: the tendon's, in lT / lsT. `max_force` sets the
// tolerance (1e-8 F0M, OpenSim's) and `max_iterations` how long OpenSim looks.
template <class Fibers, class Tendon>
CompliantSolution solve_compliant(const FixedWidthPennation& pennation, double l0, double ls,
                                  double lmt, double minimum, double max_force, double guess,
                                  int max_iterations, const Fibers& fibers,
                                  const Tendon& tendon) {
  const double eps = std::numeric_limits<double>::epsilon();
  const double significant = std::pow(eps, 0.875);  // SimTK's SignificantReal
  const double h = pennation.height();
  // r and dr/dlM, normalized by F0M. The slope takes the angle as asin(h / lM)
  // everywhere, as OpenSim's does, also where the angle is held at its maximum.
  auto residual = [&](double lm, double& slope) {
    const double alpha = pennation.angle(lm);
    const double c = std::cos(alpha), sn = std::sin(alpha);
    double dalpha = 0.0;
    if (pennation.pennated() && lm > h) dalpha = -h / (lm * lm * std::sqrt(1.0 - h * h / (lm * lm)));
    double fs = 0.0, ts = 0.0;
    const double f = fibers(lm / l0, fs);
    const double t = tendon((lmt - lm * c) / ls, ts);
    const double tendon_rate = -c + lm * sn * dalpha;  // dlT/dlM
    slope = fs / l0 * c - f * sn * dalpha - ts / ls * tendon_rate;
    return f * c - t;
  };
  CompliantSolution s;
  double slope = 0.0;

  const double tolerance = std::max(1e-8 * max_force, significant * 10) / max_force;

  // From a guess: Newton's steps to the root itself. OpenSim stops anywhere its
  // force error is below `tolerance`, so within tolerance / r' of the root; where r
  // is steep enough for that to be under a nanometre, the root is its answer.
  // Where r is flatter, or the steps wander, OpenSim's own iteration below decides.
  if (guess > minimum) {
    double x = guess, r = residual(x, slope);
    for (int i = 0; i < 6 && std::abs(r) > 1e-14; ++i) {
      if (!(slope > 0)) break;
      x -= r / slope;
      if (!(x > minimum)) break;
      r = residual(x, slope);
      s.iterations = i + 1;
    }
    constexpr double kAgreement = 1e-9;  // m
    if (std::abs(r) <= 1e-14 && x > minimum && slope * kAgreement > tolerance &&
        std::abs(x - guess) < 0.2 * l0) {
      s.fiber_length = x;
      return s;
    }
    s.iterations = 0;
  }

  // OpenSim's iteration: Newton's steps from the tendon stretched 1%, each step
  // halved until the error falls, the fibers kept no shorter than `minimum`.
  double x = std::max(pennation.fiber_length(lmt, 1.01 * ls), minimum);
  double r = residual(x, slope);
  double r_previous = r, x_previous = x;
  int iterations = 0;
  while (std::abs(r) > tolerance && iterations < max_iterations) {
    const double direction = slope;
    double fraction = 1.0;
    while (std::abs(r) >= std::abs(r_previous)) {
      const double delta = -fraction * r_previous / direction;
      if (std::abs(delta) > significant) {
        x = x_previous + delta;
      } else {  // stalled: step back the other way, once
        x = x_previous - (delta > 0 ? 1.0 : delta < 0 ? -1.0 : 0.0) * std::sqrt(eps);
        fraction = 0.0;
      }
      if (x < minimum) x = minimum;
      r = residual(x, slope);
      if (fraction <= std::sqrt(eps)) break;
      fraction *= 0.5;
    }
    r_previous = r;  // `slope` is already the slope at x
    x_previous = x;
    ++iterations;
  }
  s.iterations = iterations;
  if (std::abs(r) <= tolerance || x <= minimum) {
    s.fiber_length = x <= minimum ? minimum : x;
    s.at_minimum = x <= minimum;
    return s;
  }

  // OpenSim gives up here. Keep Newton's steps inside the bracket from the
  // shortest fiber to the fiber that leaves the tendon just slack instead.
  const double slack_along = std::max(lmt - ls, 0.0);
  const double high = std::sqrt(slack_along * slack_along + h * h);
  if (!(high > minimum) || residual(minimum, slope) >= 0.0) {
    s.fiber_length = minimum;
    s.at_minimum = true;
    return s;
  }
  double a = minimum, b = high;
  r = residual(b, slope);
  if (r <= 0.0) {  // no fiber force even with the tendon just slack
    s.fiber_length = b;
    return s;
  }
  x = std::clamp(x, a, b);
  if (!(x > a && x < b)) x = 0.5 * (a + b);
  r = residual(x, slope);
  double step = b - a, previous = step;
  for (int i = 0; i < 200 && std::abs(r) > 1e-13; ++i, ++s.iterations) {
    if (r < 0) {
      a = x;
    } else {
      b = x;
    }
    if (b - a <= 1e-15 * b) break;
    const double newton = slope != 0 ? x - r / slope : a - 1.0;
    if (newton <= a || newton >= b || std::abs(2.0 * r) > std::abs(previous * slope)) {
      previous = step;
      step = 0.5 * (b - a);
      x = a + step;
    } else {
      previous = step;
      step = newton - x;
      x = newton;
    }
    r = residual(x, slope);
  }
  s.fiber_length = x;
  return s;
}

}  // namespace reconsim
