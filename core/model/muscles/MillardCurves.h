// The four curves of Millard (2012)'s muscle model, built from their parameters as
// OpenSim 4.6 builds them (ActiveForceLengthCurve, FiberForceLengthCurve,
// TendonForceLengthCurve and ForceVelocityCurve, through SmoothSegmentedFunctionFactory):
// quintic Bezier corners between straight lines placed by the parameters.
// Defaults are OpenSim's. Each builder throws std::invalid_argument, naming the
// parameter, where OpenSim refuses the parameters.
#pragma once

#include <optional>

#include "reconsim/model/muscles/QuinticBezierCurve.h"

namespace reconsim::millard {

// Normalized fiber length -> active force / F0M.
struct ActiveForceLength {
  double min_norm_active_fiber_length = 0.47 - 0.0259;
  double transition_norm_fiber_length = 0.6259;
  double max_norm_active_fiber_length = 1.8123;
  double shallow_ascending_slope = 0.8616;
  double minimum_value = 0.1;
};
QuinticBezierCurve active_force_length_curve(const ActiveForceLength& p);

// Normalized fiber length -> passive force / F0M. The three optional parameters are
// set together or not at all (then from the strains, as OpenSim does).
struct FiberForceLength {
  double strain_at_zero_force = 0.0;
  double strain_at_one_norm_force = 0.7;
  std::optional<double> stiffness_at_low_force;
  std::optional<double> stiffness_at_one_norm_force;
  std::optional<double> curviness;
};
QuinticBezierCurve fiber_force_length_curve(const FiberForceLength& p);

// Normalized tendon length (tendon length / slack length, 1 at slack) -> force / F0M.
struct TendonForceLength {
  double strain_at_one_norm_force = 0.049;
  std::optional<double> stiffness_at_one_norm_force;
  std::optional<double> norm_force_at_toe_end;
  std::optional<double> curviness;
};
QuinticBezierCurve tendon_force_length_curve(const TendonForceLength& p);

// Fiber velocity / (vmax l0M), shortening negative -> force multiplier (1 at rest).
struct ForceVelocity {
  double concentric_slope_at_vmax = 0.0;
  double concentric_slope_near_vmax = 0.25;
  double isometric_slope = 5.0;
  double eccentric_slope_at_vmax = 0.0;
  double eccentric_slope_near_vmax = 0.15;
  double max_eccentric_velocity_force_multiplier = 1.4;
  double concentric_curviness = 0.6;
  double eccentric_curviness = 0.9;
};
QuinticBezierCurve force_velocity_curve(const ForceVelocity& p);

}  // namespace reconsim::millard
