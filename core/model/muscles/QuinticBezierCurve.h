// A curve made of quintic Bezier pieces joined end to end, the form of every curve of
// Millard (2012)'s muscle model (OpenSim's SmoothSegmentedFunction). Each piece is a
// "corner": a smooth bend between two straight lines, with control points
// (x0, m0, m0, m1, m1, x1) in x and likewise in y. The curve is evaluated at x by
// solving x(u) = x for the Bezier parameter u, and continues as straight lines
// beyond its ends.
#pragma once

#include <array>
#include <vector>

namespace reconsim {

class QuinticBezierCurve {
 public:
  struct Piece {
    std::array<double, 6> x{}, y{};
  };

  // The corner from (x0, y0) with slope dydx0 to (x1, y1) with slope dydx1: the
  // middle control points lie on the two lines, a fraction `curviness` (0..1) of the
  // way from each end to where the lines cross.
  static Piece corner(double x0, double y0, double dydx0, double x1, double y1, double dydx1,
                      double curviness);

  QuinticBezierCurve() = default;
  // Pieces in increasing x, each starting where the previous one ends. Beyond the
  // first piece the curve is the line through its start with slope `slope_before`,
  // beyond the last the line through its end with `slope_after`.
  QuinticBezierCurve(std::vector<Piece> pieces, double slope_before, double slope_after);

  double value(double x) const;
  double slope(double x) const;  // dy/dx
  // value() and slope() with one solve for u.
  double value_and_slope(double x, double& slope) const;

  double x_begin() const { return pieces_.front().x[0]; }
  double x_end() const { return pieces_.back().x[5]; }
  double y_begin() const { return pieces_.front().y[0]; }
  double y_end() const { return pieces_.back().y[5]; }
  const std::vector<Piece>& pieces() const { return pieces_; }

  // The Bezier polynomial of six control points and its first derivative in u.
  static double bezier(const std::array<double, 6>& p, double u);
  static double bezier_slope(const std::array<double, 6>& p, double u);
  // The u in [0, 1] where the piece's x(u) equals x (x within the piece), from `u`.
  static double solve_u(const Piece& piece, double x, double u = -1.0);

 private:
  // Where each piece's x(u) is at u = k / kNodes, and its slope there: where the
  // solve for u starts (cubic Hermite between the two nodes around x), so that
  // one or two Newton steps reach it.
  static constexpr int kNodes = 16;
  struct Table {
    std::array<double, kNodes + 1> x{}, dxdu{};
  };
  double start_u(std::size_t piece, double x) const;

  std::vector<Piece> pieces_;
  std::vector<Table> tables_;
  double slope_before_ = 0.0, slope_after_ = 0.0;
};

}  // namespace reconsim
