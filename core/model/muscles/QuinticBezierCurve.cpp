#include "reconsim/model/muscles/QuinticBezierCurve.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace reconsim {

QuinticBezierCurve::Piece QuinticBezierCurve::corner(double x0, double y0, double dydx0, double x1,
                                                     double y1, double dydx1, double curviness) {
  // Where the two lines cross; lines of (nearly) equal slope meet half way.
  double xc = 0.5 * (x0 + x1);
  if (std::abs(dydx0 - dydx1) > std::sqrt(std::numeric_limits<double>::epsilon())) {
    xc = (y1 - y0 - x1 * dydx1 + x0 * dydx0) / (dydx0 - dydx1);
  }
  const double yc = (xc - x1) * dydx1 + y1;
  const double x0m = x0 + curviness * (xc - x0), y0m = y0 + curviness * (yc - y0);
  const double x1m = x1 + curviness * (xc - x1), y1m = y1 + curviness * (yc - y1);
  Piece p;
  p.x = {x0, x0m, x0m, x1m, x1m, x1};
  p.y = {y0, y0m, y0m, y1m, y1m, y1};
  return p;
}

QuinticBezierCurve::QuinticBezierCurve(std::vector<Piece> pieces, double slope_before,
                                       double slope_after)
    : pieces_(std::move(pieces)), slope_before_(slope_before), slope_after_(slope_after) {
  if (pieces_.empty()) throw std::invalid_argument("a Bezier curve needs at least one piece");
  for (const Piece& p : pieces_) {
    Table t;
    for (int k = 0; k <= kNodes; ++k) {
      const double u = static_cast<double>(k) / kNodes;
      t.x[k] = bezier(p.x, u);
      t.dxdu[k] = bezier_slope(p.x, u);
    }
    tables_.push_back(t);
  }
}

double QuinticBezierCurve::start_u(std::size_t piece, double x) const {
  const Table& t = tables_[piece];
  // x(u) is close to linear: guess the node interval from the span, then step.
  const double span = t.x[kNodes] - t.x[0];
  int k = span > 0 ? static_cast<int>((x - t.x[0]) / span * kNodes) : 0;
  k = std::clamp(k, 0, kNodes - 1);
  while (k > 0 && x < t.x[k]) --k;
  while (k + 1 < kNodes && !(x < t.x[k + 1])) ++k;
  const double h = 1.0 / kNodes;
  const double dx = t.x[k + 1] - t.x[k];
  if (!(dx > 0)) return (k + 0.5) * h;
  // The inverse of the cubic Hermite x(u) on the node interval, one Newton step
  // from the secant's guess: good to about a part in a million.
  double s = (x - t.x[k]) / dx;
  for (int i = 0; i < 1; ++i) {
    const double s2 = s * s, s3 = s2 * s;
    const double xs = (2 * s3 - 3 * s2 + 1) * t.x[k] + (s3 - 2 * s2 + s) * h * t.dxdu[k] +
                      (-2 * s3 + 3 * s2) * t.x[k + 1] + (s3 - s2) * h * t.dxdu[k + 1];
    const double ds = (6 * s2 - 6 * s) * t.x[k] + (3 * s2 - 4 * s + 1) * h * t.dxdu[k] +
                      (-6 * s2 + 6 * s) * t.x[k + 1] + (3 * s2 - 2 * s) * h * t.dxdu[k + 1];
    if (!(ds > 0)) break;
    s = std::clamp(s - (xs - x) / ds, 0.0, 1.0);
  }
  return (k + s) * h;
}

double QuinticBezierCurve::bezier(const std::array<double, 6>& p, double u) {
  // Bernstein form: sum of C(5,k) (1-u)^(5-k) u^k p_k.
  const double v = 1.0 - u;
  const double u2 = u * u, v2 = v * v;
  return v2 * v2 * v * p[0] + 5.0 * v2 * v2 * u * p[1] + 10.0 * v2 * v * u2 * p[2] +
         10.0 * v2 * u2 * u * p[3] + 5.0 * v * u2 * u2 * p[4] + u2 * u2 * u * p[5];
}

double QuinticBezierCurve::bezier_slope(const std::array<double, 6>& p, double u) {
  // 5 times the quartic Bezier of the control points' differences.
  const double v = 1.0 - u;
  const double u2 = u * u, v2 = v * v;
  return 5.0 * (v2 * v2 * (p[1] - p[0]) + 4.0 * v2 * v * u * (p[2] - p[1]) +
                6.0 * v2 * u2 * (p[3] - p[2]) + 4.0 * v * u2 * u * (p[4] - p[3]) +
                u2 * u2 * (p[5] - p[4]));
}

namespace {

// The Bezier polynomial and its slope in u at once (the powers shared).
inline double bezier_and_slope(const std::array<double, 6>& p, double u, double& slope) {
  const double v = 1.0 - u;
  const double u2 = u * u, v2 = v * v, u3 = u2 * u, v3 = v2 * v;
  slope = 5.0 * (v2 * v2 * (p[1] - p[0]) + 4.0 * v3 * u * (p[2] - p[1]) +
                 6.0 * v2 * u2 * (p[3] - p[2]) + 4.0 * v * u3 * (p[4] - p[3]) +
                 u2 * u2 * (p[5] - p[4]));
  return v2 * v3 * p[0] + 5.0 * v2 * v2 * u * p[1] + 10.0 * v3 * u2 * p[2] +
         10.0 * v2 * u3 * p[3] + 5.0 * v * u2 * u2 * p[4] + u2 * u3 * p[5];
}

}  // namespace

double QuinticBezierCurve::solve_u(const Piece& piece, double x, double start) {
  // x(u) rises monotonically (the control points do), so Newton's steps kept inside
  // a bracket that halves when they leave it find u to the last bits.
  const double x0 = piece.x[0], x5 = piece.x[5];
  if (x <= x0) return 0.0;
  if (x >= x5) return 1.0;
  double lo = 0.0, hi = 1.0;
  double u = start >= 0.0 && start <= 1.0 ? start : (x - x0) / (x5 - x0);
  const double tolerance =
      4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(x), std::abs(x5 - x0));
  for (int i = 0; i < 100; ++i) {
    double d;
    const double f = bezier_and_slope(piece.x, u, d) - x;
    if (std::abs(f) <= tolerance) break;
    if (f < 0) {
      lo = u;
    } else {
      hi = u;
    }
    if (hi - lo <= 4.0 * std::numeric_limits<double>::epsilon()) break;
    double next = d > 0 ? u - f / d : lo - 1.0;
    if (!(next > lo && next < hi)) {
      next = 0.5 * (lo + hi);
    } else if (std::abs(next - u) < 1e-9) {
      // Newton's error after a step this small is of its square: below the last bit.
      return next;
    }
    u = next;
  }
  return u;
}

double QuinticBezierCurve::value_and_slope(double x, double& slope) const {
  if (x < x_begin()) {
    slope = slope_before_;
    return y_begin() + slope_before_ * (x - x_begin());
  }
  if (x > x_end()) {
    slope = slope_after_;
    return y_end() + slope_after_ * (x - x_end());
  }
  // The first piece whose span [x0, x5) holds x; the curve's very end is the last's.
  std::size_t i = 0;
  while (i + 1 < pieces_.size() && !(x < pieces_[i].x[5])) ++i;
  const Piece& p = pieces_[i];
  const double u = solve_u(p, x, start_u(i, x));
  const double dx = bezier_slope(p.x, u);
  double dy;
  const double y = bezier_and_slope(p.y, u, dy);
  slope = dx != 0 ? dy / dx : 0.0;
  return y;
}

double QuinticBezierCurve::value(double x) const {
  double slope;
  return value_and_slope(x, slope);
}

double QuinticBezierCurve::slope(double x) const {
  double slope;
  value_and_slope(x, slope);
  return slope;
}

}  // namespace reconsim
