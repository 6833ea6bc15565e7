#include "reconsim/model/muscles/MillardCurves.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace reconsim::millard {

namespace {

using Piece = QuinticBezierCurve::Piece;

// A curviness of 0..1 as the fraction along each line of the corner's middle points.
double scaled(double curviness) { return 0.1 + 0.8 * curviness; }

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

void require_curviness(double c, const char* curve) {
  require(c >= 0.0 && c <= 1.0, std::string(curve) + ": curviness must be in [0, 1]");
}

}  // namespace

QuinticBezierCurve active_force_length_curve(const ActiveForceLength& p) {
  const double x0 = p.min_norm_active_fiber_length, x1 = p.transition_norm_fiber_length;
  const double x2 = 1.0, x3 = p.max_norm_active_fiber_length;
  const double low = p.minimum_value, plateau = p.shallow_ascending_slope;
  const double root_eps = std::sqrt(std::numeric_limits<double>::epsilon());
  require(x0 >= 0 && x1 > x0 + root_eps && x2 > x1 + root_eps && x3 > x2 + root_eps,
          "ActiveForceLengthCurve: 0 <= min_norm_active_fiber_length < "
          "transition_norm_fiber_length < 1 < max_norm_active_fiber_length must hold");
  require(low >= 0, "ActiveForceLengthCurve: minimum_value must be >= 0");
  require(plateau >= 0 && plateau < (1 - low) / (x2 - x1),
          "ActiveForceLengthCurve: shallow_ascending_slope must be >= 0 and below "
          "(1 - minimum_value) / (1 - transition_norm_fiber_length)");
  const double c = scaled(1.0);  // OpenSim fixes this curve's curviness at 1
  // Five corners: the steep ascending limb, the shallow ascending limb, the
  // plateau's shoulder, and the descending limb in two. The shoulder is widened
  // by 5% of the optimal length on each side of it.
  const double shoulder = 0.05 * x2;
  const double xs = x2 - shoulder;
  const double y1 = 1 - plateau * (xs - x1);
  const double slope01 = 1.25 * y1 / (x1 - x0);
  const double x01 = x0 + 0.5 * (x1 - x0), y01 = 0.5 * y1;
  const double x1s = x1 + 0.5 * (xs - x1), y1s = y1 + 0.5 * (1 - y1);
  const double x23 = (x2 + shoulder) + 0.5 * (x3 - (x2 + shoulder)), y23 = 0.5;
  const double slope23 = -1.0 / ((x3 - shoulder) - (x2 + shoulder));
  std::vector<Piece> pieces = {
      QuinticBezierCurve::corner(x0, low, 0.0, x01, y01, slope01, c),
      QuinticBezierCurve::corner(x01, y01, slope01, x1s, y1s, plateau, c),
      QuinticBezierCurve::corner(x1s, y1s, plateau, x2, 1.0, 0.0, c),
      QuinticBezierCurve::corner(x2, 1.0, 0.0, x23, y23, slope23, c),
      QuinticBezierCurve::corner(x23, y23, slope23, x3, low, 0.0, c)};
  return QuinticBezierCurve(std::move(pieces), 0.0, 0.0);
}

QuinticBezierCurve fiber_force_length_curve(const FiberForceLength& p) {
  const double e0 = p.strain_at_zero_force, e1 = p.strain_at_one_norm_force;
  require(e1 > e0, "FiberForceLengthCurve: strain_at_one_norm_force must exceed "
                   "strain_at_zero_force");
  const bool any = p.stiffness_at_low_force || p.stiffness_at_one_norm_force || p.curviness;
  const bool all = p.stiffness_at_low_force && p.stiffness_at_one_norm_force && p.curviness;
  require(all || !any, "FiberForceLengthCurve: stiffness_at_low_force, "
                       "stiffness_at_one_norm_force and curviness are set together or not at all");
  // Unset: OpenSim's fit to Thelen's curve and Winters et al.'s data.
  const double k_iso = all ? *p.stiffness_at_one_norm_force : 2.0 / (e1 - e0);
  const double k_low = all ? *p.stiffness_at_low_force : 0.2;
  const double curviness = all ? *p.curviness : 0.75;
  require(k_iso > 1.0 / (e1 - e0), "FiberForceLengthCurve: stiffness_at_one_norm_force must "
                                   "exceed 1 / (strain_at_one_norm_force - strain_at_zero_force)");
  require(k_low > 0.0 && k_low < 1.0 / (e1 - e0),
          "FiberForceLengthCurve: stiffness_at_low_force must be in (0, 1 / (strain_at_one_norm_"
          "force - strain_at_zero_force))");
  require_curviness(curviness, "FiberForceLengthCurve");
  const double c = scaled(curviness);
  const double x_zero = 1 + e0, x_iso = 1 + e1;
  const double dx = std::min(0.1 / k_iso, 0.1 * (x_iso - x_zero));
  const double x_low = x_zero + dx;
  const double x_foot = x_zero + 0.5 * (x_low - x_zero);
  const double y_low = k_low * (x_low - x_foot);
  std::vector<Piece> pieces = {QuinticBezierCurve::corner(x_zero, 0.0, 0.0, x_low, y_low, k_low, c),
                               QuinticBezierCurve::corner(x_low, y_low, k_low, x_iso, 1.0, k_iso, c)};
  return QuinticBezierCurve(std::move(pieces), 0.0, k_iso);
}

QuinticBezierCurve tendon_force_length_curve(const TendonForceLength& p) {
  const double e_iso = p.strain_at_one_norm_force;
  require(e_iso > 0, "TendonForceLengthCurve: strain_at_one_norm_force must be > 0");
  const bool any = p.stiffness_at_one_norm_force || p.norm_force_at_toe_end || p.curviness;
  const bool all = p.stiffness_at_one_norm_force && p.norm_force_at_toe_end && p.curviness;
  require(all || !any, "TendonForceLengthCurve: stiffness_at_one_norm_force, "
                       "norm_force_at_toe_end and curviness are set together or not at all");
  // Unset: OpenSim's values, which agree with in-vivo tendon data.
  const double k_iso = all ? *p.stiffness_at_one_norm_force : 1.375 / e_iso;
  const double f_toe = all ? *p.norm_force_at_toe_end : 2.0 / 3.0;
  const double curviness = all ? *p.curviness : 0.5;
  require(f_toe > 0 && f_toe < 1, "TendonForceLengthCurve: norm_force_at_toe_end must be in (0, 1)");
  require(k_iso > 1 / e_iso, "TendonForceLengthCurve: stiffness_at_one_norm_force must exceed "
                             "1 / strain_at_one_norm_force");
  require_curviness(curviness, "TendonForceLengthCurve");
  const double c = scaled(curviness);
  const double x_iso = 1.0 + e_iso;
  // The toe ends where the linear part, through (x_iso, 1) with slope k_iso, reaches f_toe.
  const double x_toe = (f_toe - 1) / k_iso + x_iso;
  // The toe's bend: a line from a foot a tenth of the way to the toe's end, to the
  // linear part at half the toe force, and a corner either side of its midpoint.
  const double x_foot = 1.0 + (x_toe - 1.0) / 10.0;
  const double y_mid = 0.5 * f_toe;
  const double x_mid = (y_mid - 1) / k_iso + x_iso;
  const double slope_mid = y_mid / (x_mid - x_foot);
  const double x_ctrl = x_foot + 0.5 * (x_mid - x_foot);
  const double y_ctrl = slope_mid * (x_ctrl - x_foot);
  std::vector<Piece> pieces = {
      QuinticBezierCurve::corner(1.0, 0.0, 0.0, x_ctrl, y_ctrl, slope_mid, c),
      QuinticBezierCurve::corner(x_ctrl, y_ctrl, slope_mid, x_toe, f_toe, k_iso, c)};
  return QuinticBezierCurve(std::move(pieces), 0.0, k_iso);
}

QuinticBezierCurve force_velocity_curve(const ForceVelocity& p) {
  const double f_max = p.max_eccentric_velocity_force_multiplier;
  const double dc = p.concentric_slope_at_vmax, dnc = p.concentric_slope_near_vmax;
  const double de = p.eccentric_slope_at_vmax, dne = p.eccentric_slope_near_vmax;
  const double diso = p.isometric_slope;
  require(f_max > 1, "ForceVelocityCurve: max_eccentric_velocity_force_multiplier must be > 1");
  require(dc >= 0 && dc < 1, "ForceVelocityCurve: concentric_slope_at_vmax must be in [0, 1)");
  require(dnc > dc && dnc <= 1, "ForceVelocityCurve: concentric_slope_near_vmax must be in "
                                "(concentric_slope_at_vmax, 1]");
  require(diso > 1, "ForceVelocityCurve: isometric_slope must be > 1");
  require(de >= 0 && de < f_max - 1, "ForceVelocityCurve: eccentric_slope_at_vmax must be in "
                                     "[0, max_eccentric_velocity_force_multiplier - 1)");
  require(dne >= de && dne < f_max - 1,
          "ForceVelocityCurve: eccentric_slope_near_vmax must be in [eccentric_slope_at_vmax, "
          "max_eccentric_velocity_force_multiplier - 1)");
  require_curviness(p.concentric_curviness, "ForceVelocityCurve concentric");
  require_curviness(p.eccentric_curviness, "ForceVelocityCurve eccentric");
  const double cc = scaled(p.concentric_curviness), ce = scaled(p.eccentric_curviness);
  // Points a tenth of vmax from either end, reached with the mean of the two slopes.
  const double x_near_c = -0.9, y_near_c = 0.5 * dnc * (x_near_c + 1) + 0.5 * dc * (x_near_c + 1);
  const double x_near_e = 0.9;
  const double y_near_e = f_max + 0.5 * dne * (x_near_e - 1) + 0.5 * de * (x_near_e - 1);
  std::vector<Piece> pieces = {
      QuinticBezierCurve::corner(-1.0, 0.0, dc, x_near_c, y_near_c, dnc, cc),
      QuinticBezierCurve::corner(x_near_c, y_near_c, dnc, 0.0, 1.0, diso, cc),
      QuinticBezierCurve::corner(0.0, 1.0, diso, x_near_e, y_near_e, dne, ce),
      QuinticBezierCurve::corner(x_near_e, y_near_e, dne, 1.0, f_max, de, ce)};
  return QuinticBezierCurve(std::move(pieces), dc, de);
}

}  // namespace reconsim::millard
