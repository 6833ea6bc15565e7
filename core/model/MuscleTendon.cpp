#include "reconsim/model/MuscleTendon.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace reconsim {

MuscleTendonParameters MuscleTendonParameters::of(const Model& model, int muscle) {
  // Model::parameter() and Model::curve() resolved here with the muscle and the
  // default muscle looked up once, not once per value: this runs for every muscle
  // of every pose. The same inheritance: the muscle's own, else the default
  // muscle's, else the built-in value (parameters) or none (curves).
  const Muscle& own = model.muscles.at(muscle);
  const Muscle* inherited = model.default_muscle ? &*model.default_muscle : nullptr;
  auto parameter = [&](MuscleParameter which) {
    if (const auto& value = own.parameter(which)) return *value;
    if (inherited) {
      if (const auto& value = inherited->parameter(which)) return *value;
    }
    return Model::builtin_parameter(which);
  };
  auto curve = [&](MuscleCurve which) -> const ScalarFunction* {
    if (const auto& function = own.curve(which)) return &*function;
    if (inherited) {
      if (const auto& function = inherited->curve(which)) return &*function;
    }
    return nullptr;
  };
  MuscleTendonParameters p;
  p.max_force = parameter(MuscleParameter::MaxForce);
  p.optimal_fiber_length = parameter(MuscleParameter::OptimalFiberLength);
  p.tendon_slack_length = parameter(MuscleParameter::TendonSlackLength);
  p.pennation_angle = parameter(MuscleParameter::PennationAngle);
  p.activation = parameter(MuscleParameter::Activation);
  p.tendon_force_length = curve(MuscleCurve::TendonForceLength);
  p.active_force_length = curve(MuscleCurve::ActiveForceLength);
  p.passive_force_length = curve(MuscleCurve::PassiveForceLength);
  p.model = own.model ? own.model.get() : inherited ? inherited->model.get() : nullptr;
  return p;
}

namespace {

// Fibers and tendons only pull: where a curve's spline dips below zero (between
// far-apart knots, or extrapolated past its last knot) the force is zero, as
// SIMM's Delp 1990 muscle clamps active and passive forces at zero. The slope is
// found in the same look-up as the value. Inlined: it is called three times per
// evaluation of the residual, and a call's overhead is a good part of its cost.
#if defined(__GNUC__)
[[gnu::always_inline]]
#endif
inline double clamped_curve(const ScalarFunction* f, double x, double& slope, std::size_t& hint) {
  slope = 0.0;
  if (!f) return 0.0;
  const double value = f->value_and_derivative(x, slope, hint);
  if (value >= 0.0) return value;
  slope = 0.0;
  return 0.0;
}

// Everything about the fibers at one fiber length lM, with the thickness
// w = l0M sin(alpha0) held constant, and the residual of the equilibrium there.
struct Fibers {
  double length = 0.0;
  double projected = 0.0;  // lM cos(alpha), along the tendon
  double cos_alpha = 1.0;
  double active = 0.0;   // a fA, normalized by F0M, along the fibers
  double passive = 0.0;  // fP
  // Tendon force minus the fibers' force along the tendon, normalized by F0M:
  // positive while the fibers are too short, negative once they are too long.
  double residual = 0.0;
  double residual_slope = 0.0;  // d(residual)/d(lM)
};

class Solver {
 public:
  Solver(const MuscleTendonParameters& p, double lmt, EquilibriumGuess* guess)
      : p_(p),
        table_(guess),
        lmt_(lmt),
        // Many muscles have no pennation: no sin() for them.
        width_(p.pennation_angle != 0 ? p.optimal_fiber_length * std::sin(p.pennation_angle)
                                      : 0.0),
        a_(std::clamp(p.activation, 0.0, 1.0)),
        inverse_l0_(1.0 / p.optimal_fiber_length),
        inverse_ls_(1.0 / p.tendon_slack_length) {}

  // Three curve look-ups: active, passive and tendon, each value with its slope.
  Fibers fibers(double length) const {
    Fibers f;
    f.length = std::max(length, width_);
    f.projected = std::sqrt(std::max(f.length * f.length - width_ * width_, 0.0));
    const double inverse_length = f.length > 0 ? 1.0 / f.length : 0.0;
    f.cos_alpha = f.length > 0 ? f.projected * inverse_length : 1.0;
    const double normalized = f.length * inverse_l0_;
    double active_slope, passive_slope, tendon_slope;
    f.active = a_ * clamped_curve(p_.active_force_length, normalized, active_slope, active_hint_);
    f.passive = clamped_curve(p_.passive_force_length, normalized, passive_slope, passive_hint_);
    const double strain = (lmt_ - f.projected - p_.tendon_slack_length) * inverse_ls_;
    const double tendon =
        clamped_curve(p_.tendon_force_length, strain, tendon_slope, tendon_hint_);
    f.residual = tendon - (f.active + f.passive) * f.cos_alpha;

    const double inverse_projected = f.projected > 0 ? 1.0 / f.projected : 1e12;
    const double projected_rate = f.projected > 0 ? f.length * inverse_projected : 1e12;
    const double cos_rate = f.projected > 0 ? width_ * width_ * inverse_projected *
                                                  inverse_length * inverse_length
                                            : 1e12;
    const double tendon_rate = tendon_slope * (-projected_rate * inverse_ls_);
    const double fiber_rate = (a_ * active_slope + passive_slope) * inverse_l0_;
    f.residual_slope = tendon_rate - fiber_rate * f.cos_alpha - (f.active + f.passive) * cos_rate;
    return f;
  }

  // fibers(high) where `high` is the fiber length that leaves the tendon just
  // slack: the tendon's force is its curve at zero strain, and the slope is not
  // needed (this only tells whether the fibers pull there and how hard).
  Fibers fibers_at_tendon_slack(double high) const {
    Fibers f;
    f.length = std::max(high, width_);
    f.projected = std::sqrt(std::max(f.length * f.length - width_ * width_, 0.0));
    f.cos_alpha = f.length > 0 ? f.projected / f.length : 1.0;
    const double normalized = f.length * inverse_l0_;
    double slope;
    f.active = a_ * clamped_curve(p_.active_force_length, normalized, slope, active_hint_);
    f.passive = clamped_curve(p_.passive_force_length, normalized, slope, passive_hint_);
    const double tendon = clamped_curve(p_.tendon_force_length, 0.0, slope, tendon_hint_);
    f.residual = tendon - (f.active + f.passive) * f.cos_alpha;
    return f;
  }

  MuscleTendonEquilibrium solve() const {
    const double ls = p_.tendon_slack_length;
    if (lmt_ <= ls) {
      // Slack: only the geometry of the fully pennate fibers is reported (no
      // force anywhere), so the curves need not be looked up.
      Fibers fully_pennate;
      fully_pennate.length = width_;
      fully_pennate.projected = 0.0;
      return result(fully_pennate, /*slack=*/true, 0);
    }
    // The fiber length at which the tendon is just slack: no shorter fibers than
    // `low` (fully pennate), no longer than `high` (zero tendon strain).
    const double low = width_;
    const double high = std::sqrt((lmt_ - ls) * (lmt_ - ls) + width_ * width_);
    if (!p_.tendon_force_length) return result(fibers(high), false, 0);  // a rigid tendon

    EquilibriumGuess::Start start;
    const bool tabled = table_ && table_->start_at(p_, lmt_, start);
    if (tabled) {
      active_hint_ = start.slack_pieces[0];
      passive_hint_ = start.slack_pieces[1];
    }
    const Fibers f_high = fibers_at_tendon_slack(high);
    if (f_high.residual >= 0) return result(f_high, false, 0);  // no fiber force at slack

    // The guess: the tendon stretched by the force the fibers would pull with a
    // rigid tendon, on a tendon that reaches F0M at 3.3% strain (Zajac's generic
    // tendon, Appendix A's curve).
    double guess = -1.0;
    if (tabled) {
      guess = start.fiber_length;
      active_hint_ = start.pieces[0];
      passive_hint_ = start.pieces[1];
      tendon_hint_ = start.pieces[2];
    } else {
      const double rigid_force = (f_high.active + f_high.passive) * f_high.cos_alpha;
      const double guess_projected = std::max(lmt_ - ls * (1.0 + 0.033 * rigid_force), 0.0);
      guess = std::sqrt(guess_projected * guess_projected + width_ * width_);
    }

    // Normally the tendon pulls even at full pennation, so residual(low) > 0 and
    // [low, high] brackets the root. Checking that costs a curve look-up (all
    // three without pennation), and iterate() does it only when it must: an
    // iterate with a positive residual brackets the root just as well, and
    // Newton's first step usually gives one (the tendon curve is convex, so from
    // the guess's side, too long, the step overshoots to too short).
    Fibers f;
    int iterations = 0;
    if (iterate(low, high, /*a_is_checked=*/false, guess, high, f, iterations)) {
      return result(f, false, iterations);
    }

    // The tendon carries nothing even at full pennation: its curve falls back to
    // zero at large strains (a spline overshooting between far-apart knots, as
    // SOLSTIF's does). Bracket the root nearest slack instead, stretching the
    // tendon from slack in doubling strains.
    double a = low, b = high;
    bool bracketed = false;
    for (double strain = 1e-6; strain < (lmt_ - ls) / ls; strain *= 2.0) {
      const double projected = lmt_ - ls * (1.0 + strain);
      const double x = std::sqrt(projected * projected + width_ * width_);
      if (fibers(x).residual > 0) {
        a = x;
        bracketed = true;
        break;
      }
      b = x;
    }
    if (!bracketed) return result(fibers(low), false, 0);
    iterations = 0;
    iterate(a, b, /*a_is_checked=*/true, guess, high, f, iterations);
    return result(f, false, iterations);
  }

 private:
  // The residual at `low`, fully pennate. With a thickness the fibers there pull
  // nothing along the tendon, so it is the tendon's force alone.
  double low_residual() const {
    if (width_ > 0) {
      double slope;
      std::size_t hint = 0;
      const double ls = p_.tendon_slack_length;
      return clamped_curve(p_.tendon_force_length, (lmt_ - ls) / ls, slope, hint);
    }
    return fibers(width_).residual;
  }

  // Newton steps on the curves' slopes from `x` (clamped into [a, b]), kept
  // inside the bracket, which always holds the root: residual(a) > 0 >
  // residual(b). residual(b) < 0 is known; residual(a) > 0 is assumed until an
  // iterate with a positive residual replaces `a`, or checked (low_residual())
  // when a bisection or the answer depends on it. Returns false, with `f` and
  // `iterations` meaningless, if the check fails; otherwise `f` is the answer.
  bool iterate(double a, double b, bool a_is_checked, double x, double high, Fibers& f,
               int& iterations) const {
    x = std::clamp(x, a, b);
    double step = b - a, previous_step = step;
    f = fibers(x);
    double r = f.residual;
    constexpr double kForceTolerance = 1e-10;  // of F0M: micronewtons
    for (; iterations < 200 && std::abs(r) > kForceTolerance; ++iterations) {
      if (r > 0) {
        a = x;
        a_is_checked = true;
      } else {
        b = x;
      }
      if (b - a <= 1e-15 * high) break;
      const double slope = f.residual_slope;
      const double newton = slope != 0 ? x - r / slope : a - 1.0;
      // Newton where it stays inside the bracket and converges fast enough;
      // otherwise halve the bracket (Numerical Recipes' rtsafe).
      if (newton <= a || newton >= b || std::abs(2.0 * r) > std::abs(previous_step * slope)) {
        if (!a_is_checked) {
          if (low_residual() <= 0) return false;
          a_is_checked = true;
        }
        previous_step = step;
        step = 0.5 * (b - a);
        x = a + step;
      } else {
        previous_step = step;
        step = newton - x;
        x = newton;
      }
      f = fibers(x);
      r = f.residual;
    }
    // Converged without ever seeing the fibers too short: a root, but the one
    // wanted only if the tendon does pull at full pennation.
    return a_is_checked || low_residual() > 0;
  }

  MuscleTendonEquilibrium result(const Fibers& f, bool slack, int iterations) const {
    MuscleTendonEquilibrium e;
    const double ls = p_.tendon_slack_length;
    e.muscle_tendon_length = lmt_;
    e.fiber_length = f.length;
    e.normalized_fiber_length = f.length * inverse_l0_;
    // From the thickness and the projection, not acos(cos alpha), which loses the
    // angle's digits when it is small (long fibers).
    // (0 without thickness, as atan2 gives, without its cost; atan where the
    // projection is positive, which is half the cost of atan2 and the same angle.)
    e.pennation_angle = width_ == 0         ? 0.0
                        : f.projected > 0.0 ? std::atan(width_ / f.projected)
                                            : std::atan2(width_, f.projected);
    e.slack = slack;
    e.iterations = iterations;
    if (slack) {
      e.tendon_length = std::max(lmt_ - f.projected, 0.0);
      e.tendon_stretch = e.tendon_length - ls;
      e.tendon_strain = e.tendon_stretch / ls;
      return e;  // no force anywhere
    }
    e.tendon_length = lmt_ - f.projected;
    e.tendon_stretch = e.tendon_length - ls;
    e.tendon_strain = e.tendon_stretch / ls;
    e.active_fiber_force = p_.max_force * f.active;
    e.passive_fiber_force = p_.max_force * f.passive;
    // At equilibrium the tendon carries what the fibers pull along it; taking the
    // fibers' side keeps a rigid tendon and the bracket ends consistent.
    e.tendon_force = (e.active_fiber_force + e.passive_fiber_force) * f.cos_alpha;
    return e;
  }

  const MuscleTendonParameters& p_;
  EquilibriumGuess* table_;
  double lmt_;
  double width_;
  double a_;
  double inverse_l0_;
  double inverse_ls_;
  // The curve pieces of the last evaluation: Newton's steps stay close.
  mutable std::size_t active_hint_ = 0, passive_hint_ = 0, tendon_hint_ = 0;
};

}  // namespace

MuscleTendonEquilibrium solve_isometric(const MuscleTendonParameters& parameters,
                                        double muscle_tendon_length,
                                        EquilibriumGuess* guess) {
  if (parameters.model) {
    // The table's fiber length is only where the model starts looking.
    EquilibriumGuess::Start start;
    const bool tabled = guess && guess->start_at(parameters, muscle_tendon_length, start);
    return parameters.model->solve_isometric(parameters, muscle_tendon_length,
                                             tabled ? start.fiber_length : -1.0);
  }
  return Solver(parameters, muscle_tendon_length, guess).solve();
}

void EquilibriumGuess::reset(const MuscleTendonParameters& p) {
  l0_ = p.optimal_fiber_length;
  ls_ = p.tendon_slack_length;
  alpha0_ = p.pennation_angle;
  activation_ = p.activation;
  curves_[0] = p.tendon_force_length;
  curves_[1] = p.active_force_length;
  curves_[2] = p.passive_force_length;
  model_ = p.model;
  step_ = kSpan * l0_ / (kNodes - 1);
  inverse_step_ = step_ > 0 ? 1.0 / step_ : 0.0;
  solved_ = 0;
}

void EquilibriumGuess::build(const MuscleTendonParameters& p) {
  reset(p);
  for (int i = 0; i < kNodes; ++i) solve_sample(p, i);
}

void EquilibriumGuess::solve_sample(const MuscleTendonParameters& p, int i) {
  static_assert(kNodes <= 64, "one bit per sample");
  const double lmt = ls_ + i * step_;
  const MuscleTendonEquilibrium e = solve_isometric(p, lmt);
  fiber_[i] = e.fiber_length;
  // The slope from the implicit function theorem on the residual r(lM, lMT) = 0:
  // dlM/dlMT = -(dr/dlMT) / (dr/dlM), with dr/dlMT = fT'(strain) / lsT. Where the
  // solver did not iterate (slack, a rigid tendon, fibers that do not pull at
  // slack) the fibers take up the whole length beyond the tendon's slack length.
  const double w = l0_ * std::sin(alpha0_);
  const double slack_fiber = std::sqrt((lmt - ls_) * (lmt - ls_) + w * w);
  slope_[i] = e.slack ? 0.0 : slack_fiber > 0 ? (lmt - ls_) / slack_fiber : 1.0;
  if (!e.slack && e.iterations > 0 && p.tendon_force_length) {
    const Fibers f = Solver(p, lmt, nullptr).fibers(e.fiber_length);
    double tendon_slope;
    std::size_t hint = 0;
    clamped_curve(p.tendon_force_length, e.tendon_strain, tendon_slope, hint);
    const double slope = -(tendon_slope / ls_) / f.residual_slope;
    if (std::isfinite(slope)) slope_[i] = slope;
  }
  // The curves' pieces there (value_and_derivative leaves the piece it used in
  // the hint; beyond a curve's ends the hint stays 0).
  auto piece = [](const ScalarFunction* f, double x) -> std::uint16_t {
    if (!f) return 0;
    double slope;
    std::size_t hint = 0;
    f->value_and_derivative(x, slope, hint);
    return static_cast<std::uint16_t>(std::min<std::size_t>(hint, 0xffff));
  };
  pieces_[0][i] = piece(p.active_force_length, e.normalized_fiber_length);
  pieces_[1][i] = piece(p.passive_force_length, e.normalized_fiber_length);
  pieces_[2][i] = piece(p.tendon_force_length, e.tendon_strain);
  slack_pieces_[0][i] = piece(p.active_force_length, slack_fiber / l0_);
  slack_pieces_[1][i] = piece(p.passive_force_length, slack_fiber / l0_);
  solved_ |= std::uint64_t{1} << i;
}

bool EquilibriumGuess::start_at(const MuscleTendonParameters& p, double lmt, Start& start) {
  const double t = (lmt - ls_) * inverse_step_;
  if (!(t >= 0.0) || !(t < kNodes - 1)) return false;
  const int i = static_cast<int>(t);
  if (!(solved_ >> i & 1)) solve_sample(p, i);
  if (!(solved_ >> (i + 1) & 1)) solve_sample(p, i + 1);
  const double u = t - i, u2 = u * u, u3 = u2 * u;
  start.fiber_length = (2 * u3 - 3 * u2 + 1) * fiber_[i] + (u3 - 2 * u2 + u) * step_ * slope_[i] +
                       (-2 * u3 + 3 * u2) * fiber_[i + 1] + (u3 - u2) * step_ * slope_[i + 1];
  const int nearest = u < 0.5 ? i : i + 1;
  for (int c = 0; c < 3; ++c) start.pieces[c] = pieces_[c][nearest];
  for (int c = 0; c < 2; ++c) start.slack_pieces[c] = slack_pieces_[c][nearest];
  return true;
}

}  // namespace reconsim
