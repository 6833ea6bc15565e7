// Thelen (2003)'s muscle curves, as OpenSim's Thelen2003Muscle computes them
// (OpenSim/Actuators/Thelen2003Muscle.cpp: calcfal, calcfpe, calcfse, calcdlceN),
// and their samples as natural cubic splines for our muscle model. Internal to the
// .osim reader; the analytic forms are public so tests can check the samples.
#pragma once

#include "reconsim/model/ScalarFunction.h"

namespace reconsim::osim {

struct ThelenParameters {  // OpenSim's defaults
  double fmax_tendon_strain = 0.04;
  double fmax_muscle_strain = 0.6;
  double kshape_active = 0.45;
  double kshape_passive = 5.0;
  double af = 0.25;
  double flen = 1.4;
  double fv_linear_extrap_threshold = 0.95;
};

// Normalized fiber length -> active force / F0M: exp(-(l - 1)^2 / KshapeActive).
double thelen_active_force_length(const ThelenParameters& p, double normalized_length);
// Normalized fiber length -> passive force / F0M (zero up to the optimal length).
double thelen_passive_force_length(const ThelenParameters& p, double normalized_length);
// Tendon strain -> force / F0M: exponential toe to 0.33 F0M, then linear.
double thelen_tendon_force_length(const ThelenParameters& p, double strain);
// Force / F0M at full activation and optimal length -> fiber velocity / (vmax l0M)
// (negative shortening); Thelen's equations 6 and 7.
double thelen_normalized_velocity(const ThelenParameters& p, double force);

// The samples: knots dense where the curves bend (the toe, near the optimal length),
// held at zero by repeated zero knots where the force is zero.
ScalarFunction thelen_active_curve(const ThelenParameters& p);
ScalarFunction thelen_passive_curve(const ThelenParameters& p);
ScalarFunction thelen_tendon_curve(const ThelenParameters& p);
// x: fiber velocity / (vmax l0M), y: force / F0M.
ScalarFunction thelen_force_velocity_curve(const ThelenParameters& p);

}  // namespace reconsim::osim
