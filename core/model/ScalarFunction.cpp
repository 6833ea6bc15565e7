#include "reconsim/model/ScalarFunction.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace reconsim {

namespace {

struct Coefficients {
  std::vector<double> b, c, d;
};

// Shortest text that reads back as the same double, for messages.
std::string format_number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string indexed(const char* name, std::size_t i) {
  return std::string(name) + "[" + std::to_string(i) + "]";
}

// Forsythe, Malcolm & Moler's `spline`, transcribed with 0-based indices. The tridiagonal system
// for sigma = s''/6 is set up with b = diagonal, d = off-diagonal, c = right-hand side, solved in
// place, and then turned into the polynomial coefficients. Kept literal (including the n == 3
// case) so results match SIMM and OpenSim bit for bit as far as the arithmetic order allows.
Coefficients fit_fmm_spline(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  Coefficients k{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0),
                 std::vector<double>(n, 0.0)};
  auto& b = k.b;
  auto& c = k.c;
  auto& d = k.d;
  if (n < 2) return k;
  if (n == 2) {
    b[0] = b[1] = (y[1] - y[0]) / (x[1] - x[0]);
    return k;
  }
  const std::size_t nm1 = n - 1;
  d[0] = x[1] - x[0];
  c[1] = (y[1] - y[0]) / d[0];
  for (std::size_t i = 1; i < nm1; ++i) {
    d[i] = x[i + 1] - x[i];
    b[i] = 2.0 * (d[i - 1] + d[i]);
    c[i + 1] = (y[i + 1] - y[i]) / d[i];
    c[i] = c[i + 1] - c[i];
  }
  // End conditions: third derivatives at x[0] and x[n-1] from divided differences.
  b[0] = -d[0];
  b[nm1] = -d[n - 2];
  c[0] = 0.0;
  c[nm1] = 0.0;
  if (n > 3) {
    c[0] = c[2] / (x[3] - x[1]) - c[1] / (x[2] - x[0]);
    c[nm1] = c[n - 2] / (x[nm1] - x[n - 3]) - c[n - 3] / (x[n - 2] - x[n - 4]);
    c[0] = c[0] * d[0] * d[0] / (x[3] - x[0]);
    c[nm1] = -c[nm1] * d[n - 2] * d[n - 2] / (x[nm1] - x[n - 4]);
  }
  // Forward elimination.
  for (std::size_t i = 1; i < n; ++i) {
    const double t = d[i - 1] / b[i - 1];
    b[i] = b[i] - t * d[i - 1];
    c[i] = c[i] - t * c[i - 1];
  }
  // Back substitution; c[i] is now sigma[i].
  c[nm1] = c[nm1] / b[nm1];
  for (std::size_t ib = 1; ib <= nm1; ++ib) {
    const std::size_t i = n - 1 - ib;
    c[i] = (c[i] - d[i] * c[i + 1]) / b[i];
  }
  // Polynomial coefficients.
  b[nm1] = (y[nm1] - y[n - 2]) / d[n - 2] + d[n - 2] * (c[n - 2] + 2.0 * c[nm1]);
  for (std::size_t i = 0; i < nm1; ++i) {
    b[i] = (y[i + 1] - y[i]) / d[i] - d[i] * (c[i + 1] + 2.0 * c[i]);
    d[i] = (c[i + 1] - c[i]) / d[i];
    c[i] = 3.0 * c[i];
  }
  c[nm1] = 3.0 * c[nm1];
  d[nm1] = d[n - 2];
  return k;
}

// Segment slopes; the last knot repeats the last segment's slope so extrapolation beyond it
// continues that segment (the same layout as the spline's b).
Coefficients fit_linear(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  Coefficients k{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0),
                 std::vector<double>(n, 0.0)};
  for (std::size_t i = 0; i + 1 < n; ++i) k.b[i] = (y[i + 1] - y[i]) / (x[i + 1] - x[i]);
  if (n >= 2) k.b[n - 1] = k.b[n - 2];
  return k;
}

// y0 + dx * slope, but exactly y0 for a flat end so that an infinite x gives y0, not NaN.
double extrapolate(double y0, double dx, double slope) {
  return slope == 0.0 ? y0 : y0 + dx * slope;
}

}  // namespace

const char* to_string(FunctionKind kind) {
  switch (kind) {
    case FunctionKind::NaturalCubicSpline:
      return "natural_cubic_spline";
    case FunctionKind::Linear:
      return "linear";
    case FunctionKind::Step:
      return "step";
  }
  return "unknown";
}

ScalarFunction::ScalarFunction() : ScalarFunction(FunctionKind::Linear, {0.0, 1.0}, {0.0, 0.0}) {}

ScalarFunction::ScalarFunction(FunctionKind kind, std::vector<double> x, std::vector<double> y)
    : kind_(kind) {
  set_points(std::move(x), std::move(y));
}

std::optional<std::pair<std::size_t, std::string>> ScalarFunction::find_problem(
    const std::vector<double>& x, const std::vector<double>& y) {
  using Problem = std::pair<std::size_t, std::string>;
  if (x.size() != y.size()) {
    return Problem{std::min(x.size(), y.size()), "x and y differ in length (" +
                                                     std::to_string(x.size()) + " x values, " +
                                                     std::to_string(y.size()) + " y values)"};
  }
  if (x.size() < 2) {
    return Problem{0, "at least 2 points are needed (got " + std::to_string(x.size()) + ")"};
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) return Problem{i, indexed("x", i) + " is not a finite number"};
    if (!std::isfinite(y[i])) return Problem{i, indexed("y", i) + " is not a finite number"};
    if (i == 0) continue;
    if (!(x[i] > x[i - 1])) {
      return Problem{i, "x values must increase strictly (" + indexed("x", i) + "=" +
                            format_number(x[i]) + " after " + indexed("x", i - 1) + "=" +
                            format_number(x[i - 1]) + ")"};
    }
    // Finite knots can still overflow the slope (huge values, or x's a denormal apart).
    const double slope = (y[i] - y[i - 1]) / (x[i] - x[i - 1]);
    if (!std::isfinite(x[i] - x[i - 1]) || !std::isfinite(slope)) {
      return Problem{i, "the slope between " + indexed("x", i - 1) + " and " + indexed("x", i) +
                            " is not a finite number (values too large or too close together)"};
    }
  }
  // The spline's solve multiplies and divides further; check it stays finite, whichever kind is
  // wanted, so that a set of knots is usable for every kind.
  const Coefficients k = fit_fmm_spline(x, y);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(k.b[i]) || !std::isfinite(k.c[i]) || !std::isfinite(k.d[i])) {
      return Problem{i, "the spline through the points near " + indexed("x", i) +
                            " overflows (values too large)"};
    }
  }
  return std::nullopt;
}

void ScalarFunction::fit() {
  Coefficients k;
  switch (kind_) {
    case FunctionKind::NaturalCubicSpline:
      k = fit_fmm_spline(x_, y_);
      break;
    case FunctionKind::Linear:
      k = fit_linear(x_, y_);
      break;
    case FunctionKind::Step:
      k = Coefficients{std::vector<double>(x_.size(), 0.0), std::vector<double>(x_.size(), 0.0),
                       std::vector<double>(x_.size(), 0.0)};
      break;
  }
  b_ = std::move(k.b);
  c_ = std::move(k.c);
  d_ = std::move(k.d);
  pieces_.resize(x_.size());
  for (std::size_t i = 0; i < x_.size(); ++i) pieces_[i] = {x_[i], y_[i], b_[i], c_[i], d_[i]};
}

// The i with x[i] <= x < x[i+1], for x[0] <= x < x[n-1]; clamped to a valid segment so that a
// NaN argument still indexes in range (and yields NaN).
std::size_t ScalarFunction::segment_containing(double x) const {
  const auto after = std::upper_bound(x_.begin(), x_.end(), x);
  const std::size_t i = after == x_.begin() ? 0 : static_cast<std::size_t>(after - x_.begin()) - 1;
  return std::min(i, x_.size() - 2);
}

double ScalarFunction::value(double x) const {
  const std::size_t last = x_.size() - 1;
  if (kind_ == FunctionKind::Step) {
    if (x < x_[0]) return y_[0];
    if (x >= x_[last]) return y_[last];
    return y_[segment_containing(x)];
  }
  if (x < x_[0]) return extrapolate(y_[0], x - x_[0], b_[0]);
  if (x >= x_[last]) return extrapolate(y_[last], x - x_[last], b_[last]);
  const std::size_t i = segment_containing(x);
  const double dx = x - x_[i];
  return y_[i] + dx * (b_[i] + dx * (c_[i] + dx * d_[i]));
}

double ScalarFunction::derivative(double x) const {
  if (kind_ == FunctionKind::Step) return 0.0;
  const std::size_t last = x_.size() - 1;
  if (x < x_[0]) return b_[0];
  if (x >= x_[last]) return b_[last];
  const std::size_t i = segment_containing(x);
  const double dx = x - x_[i];
  return b_[i] + dx * (2.0 * c_[i] + 3.0 * dx * d_[i]);
}

double ScalarFunction::value_and_derivative(double x, double& slope) const {
  std::size_t hint = 0;
  return value_and_derivative(x, slope, hint);
}

void ScalarFunction::set_points(std::vector<double> x, std::vector<double> y) {
  if (const auto problem = find_problem(x, y)) throw std::invalid_argument(problem->second);
  x_ = std::move(x);
  y_ = std::move(y);
  fit();
}

void ScalarFunction::set_point(std::size_t i, double x, double y) {
  if (i >= size()) {
    throw std::out_of_range("point " + std::to_string(i) + " does not exist (the function has " +
                            std::to_string(size()) + " points)");
  }
  std::vector<double> new_x = x_;
  std::vector<double> new_y = y_;
  new_x[i] = x;
  new_y[i] = y;
  set_points(std::move(new_x), std::move(new_y));
}

void ScalarFunction::insert_point(double x, double y) {
  // Insert before the first knot with a larger x; an equal x is then rejected by validation.
  const std::size_t at =
      static_cast<std::size_t>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin());
  std::vector<double> new_x = x_;
  std::vector<double> new_y = y_;
  new_x.insert(new_x.begin() + static_cast<std::ptrdiff_t>(at), x);
  new_y.insert(new_y.begin() + static_cast<std::ptrdiff_t>(at), y);
  set_points(std::move(new_x), std::move(new_y));
}

void ScalarFunction::remove_point(std::size_t i) {
  if (i >= size()) {
    throw std::out_of_range("point " + std::to_string(i) + " does not exist (the function has " +
                            std::to_string(size()) + " points)");
  }
  if (size() <= 2) throw std::invalid_argument("at least 2 points are needed");
  std::vector<double> new_x = x_;
  std::vector<double> new_y = y_;
  new_x.erase(new_x.begin() + static_cast<std::ptrdiff_t>(i));
  new_y.erase(new_y.begin() + static_cast<std::ptrdiff_t>(i));
  set_points(std::move(new_x), std::move(new_y));
}

void ScalarFunction::scale(double x_scale, double y_scale) {
  if (!(x_scale > 0.0) || !std::isfinite(x_scale)) {
    throw std::invalid_argument("the x scale must be a finite number > 0 (got " +
                                format_number(x_scale) + ")");
  }
  if (!std::isfinite(y_scale)) {
    throw std::invalid_argument("the y scale must be a finite number (got " +
                                format_number(y_scale) + ")");
  }
  std::vector<double> new_x = x_;
  std::vector<double> new_y = y_;
  for (double& v : new_x) v *= x_scale;
  for (double& v : new_y) v *= y_scale;
  set_points(std::move(new_x), std::move(new_y));
}

bool ScalarFunction::operator==(const ScalarFunction& other) const {
  return kind_ == other.kind_ && x_ == other.x_ && y_ == other.y_;
}

}  // namespace reconsim
