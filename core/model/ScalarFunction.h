// A function of one variable defined by knots (x[i], y[i]): SIMM's kinematic functions (a joint
// translation or rotation as a function of a generalized coordinate) and its muscle curves
// (force-length, tendon force-strain) are all of this type.
//
// NaturalCubicSpline is exactly the spline of Forsythe, Malcolm & Moler (Computer Methods for
// Mathematical Computations, 1977, routines `spline` and `seval`), which SIMM (Delp 1990) and
// OpenSim's SimmSpline use, so a model read from SIMM files evaluates to the same numbers:
//   * n >= 4: the third derivative at each end matches the third divided difference of the four
//     end knots (so a cubic polynomial is reproduced exactly);
//   * n == 3: FMM's code sets the end right-hand sides to zero, which makes the third derivative
//     zero: the result is the parabola through the three knots;
//   * n == 2: the straight line.
// Beyond the end knots all kinds extrapolate linearly with the end slope (as SimmSpline does),
// except Step, which holds its end values.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace reconsim {

enum class FunctionKind { NaturalCubicSpline, Linear, Step };

// "natural_cubic_spline", "linear", "step".
const char* to_string(FunctionKind kind);

class ScalarFunction {
 public:
  // A constant-zero linear function through (0,0) and (1,0).
  ScalarFunction();
  // Throws std::invalid_argument (with find_problem()'s message) if the knots are unusable.
  ScalarFunction(FunctionKind kind, std::vector<double> x, std::vector<double> y);

  // nullopt if the knots are usable; otherwise the 0-based index of the first bad knot and a
  // message for the user. Readers call this to report the problem at the knot's line.
  static std::optional<std::pair<std::size_t, std::string>> find_problem(
      const std::vector<double>& x, const std::vector<double>& y);

  FunctionKind kind() const { return kind_; }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  std::size_t size() const { return x_.size(); }

  // O(log n), no heap allocation: called in the inner loops of kinematics and muscle models.
  double value(double x) const;
  // dy/dx of the piece containing x (exact, not a finite difference); 0 for Step.
  double derivative(double x) const;
  // value() and derivative() with one look-up of the piece, for solvers that need both.
  double value_and_derivative(double x, double& slope) const;
  // The same, trying the piece `hint` first and leaving there the piece used: a
  // solver that evaluates one curve at nearby points finds its piece at once.
  // Inline: it is the inner loop of the muscle-tendon equilibrium.
  double value_and_derivative(double x, double& slope, std::size_t& hint) const {
    const std::size_t last = pieces_.size() - 1;
    if (kind_ != FunctionKind::Step && x >= pieces_[0].x && x < pieces_[last].x) {
      std::size_t i = hint < last ? hint : 0;
      if (x < pieces_[i].x || x >= pieces_[i + 1].x) {
        // Newton's next iterate is usually in the same piece or a neighbour.
        if (i + 2 <= last && x >= pieces_[i + 1].x && x < pieces_[i + 2].x) {
          ++i;
        } else if (i > 0 && x >= pieces_[i - 1].x && x < pieces_[i].x) {
          --i;
        } else {
          i = segment_containing(x);
        }
      }
      hint = i;
      const Piece& p = pieces_[i];
      const double dx = x - p.x;
      slope = p.b + dx * (2.0 * p.c + 3.0 * dx * p.d);
      return p.y + dx * (p.b + dx * (p.c + dx * p.d));
    }
    slope = derivative(x);  // steps and beyond the ends
    return value(x);
  }

  // Editing (the joint editor moves, adds and deletes knots). Each validates the new knots,
  // throws std::invalid_argument (std::out_of_range for a bad index) and leaves the function
  // unchanged on failure, and refits on success.
  void set_points(std::vector<double> x, std::vector<double> y);
  void set_point(std::size_t i, double x, double y);
  void insert_point(double x, double y);  // at its place in x order
  void remove_point(std::size_t i);       // throws if fewer than 2 knots would remain

  // Unit conversion (e.g. degrees to radians): multiplies every x by x_scale (> 0) and every y by
  // y_scale, so that new.value(x) == old.value(x / x_scale) * y_scale.
  void scale(double x_scale, double y_scale);

  // Same kind and exactly the same knots.
  bool operator==(const ScalarFunction& other) const;
  bool operator!=(const ScalarFunction& other) const { return !(*this == other); }

 private:
  void fit();
  std::size_t segment_containing(double x) const;

  FunctionKind kind_ = FunctionKind::Linear;
  std::vector<double> x_;
  std::vector<double> y_;
  // s(x) = y[i] + dx*(b[i] + dx*(c[i] + dx*d[i])), dx = x - x[i], on [x[i], x[i+1]), stored as
  // FMM does (n entries each; b[n-1] is the slope at the last knot). Linear uses b only; Step
  // uses none (all zero).
  std::vector<double> b_;
  std::vector<double> c_;
  std::vector<double> d_;
  // The same knots and coefficients side by side, one piece per knot: the solver's
  // look-ups read one place in memory instead of five arrays.
  struct Piece {
    double x, y, b, c, d;
  };
  std::vector<Piece> pieces_;
};

}  // namespace reconsim
