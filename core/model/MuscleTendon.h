// The isometric Hill-type muscle-tendon model of section 3.2.4 and Figure 3.2
// (Zajac 1989): fibers at a pennation angle in series with an elastic tendon.
#pragma once

#include <cmath>

#include "model/Model.h"

namespace reconsim {

// One muscle's parameters with inheritance resolved (SI units).
struct MuscleTendonParameters {
  double max_force = 0.0;             // F0M, N
  double optimal_fiber_length = 0.0;  // l0M, m
  double tendon_slack_length = 0.0;   // lsT, m
  double pennation_angle = 0.0;       // alpha at l0M, rad
  double activation = 1.0;            // 0..1
  const ScalarFunction* tendon_force_length = nullptr;   // strain -> F/F0M; none: rigid
  const ScalarFunction* active_force_length = nullptr;   // lM/l0M -> F/F0M; none: 0
  const ScalarFunction* passive_force_length = nullptr;  // lM/l0M -> F/F0M; none: 0

  static MuscleTendonParameters of(const Model& model, int muscle);
};

// The equilibrium of fibers and tendon at one muscle-tendon length.
struct MuscleTendonEquilibrium {
  double muscle_tendon_length = 0.0;     // lMT, m
  double fiber_length = 0.0;             // lM, m
  double normalized_fiber_length = 0.0;  // lM / l0M
  double pennation_angle = 0.0;          // alpha, rad
  double tendon_length = 0.0;            // lT, m
  double tendon_stretch = 0.0;           // lT - lsT, m
  double tendon_strain = 0.0;            // (lT - lsT) / lsT
  double tendon_force = 0.0;             // FT, N
  double active_fiber_force = 0.0;       // a F0M fA(lM / l0M), along the fibers, N
  double passive_fiber_force = 0.0;      // F0M fP(lM / l0M), along the fibers, N
  bool slack = false;  // lMT is too short for the tendon to carry force
  int iterations = 0;  // of the solver

  // The parts of the tendon force that the active and the passive fibers carry.
  double active_tendon_force() const { return active_fiber_force * std::cos(pennation_angle); }
  double passive_tendon_force() const { return passive_fiber_force * std::cos(pennation_angle); }
};

// Solves FT = FM cos(alpha) with lMT = lT + lM cos(alpha) and lM sin(alpha) =
// l0M sin(alpha0) (constant thickness). Newton steps on the curves' slopes, as the
// dissertation does, kept inside a bracket that always holds the root, so the
// answer is always finite. Allocates nothing.
MuscleTendonEquilibrium solve_isometric(const MuscleTendonParameters& parameters,
                                        double muscle_tendon_length);

}  // namespace reconsim
