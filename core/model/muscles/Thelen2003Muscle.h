// Thelen (2003)'s muscle as OpenSim 4.6's Thelen2003Muscle computes it at rest:
// its analytic curves (a Gaussian active force-length curve, an exponential
// passive one, and a tendon with an exponential toe up to 0.33 F0M and then
// linear), fibers of constant thickness up to a maximum pennation (the shortest
// fiber is the one at that angle), and an elastic tendon.
#pragma once

#include <cmath>
#include <memory>

#include "reconsim/model/muscles/MuscleModel.h"

namespace reconsim {

struct Thelen2003Parameters {  // OpenSim's defaults
  double fmax_tendon_strain = 0.04;    // FmaxTendonStrain
  double fmax_muscle_strain = 0.6;     // FmaxMuscleStrain
  double kshape_active = 0.45;         // KshapeActive
  double kshape_passive = 5.0;         // KshapePassive
  double af = 0.25;                    // Af
  double flen = 1.4;                   // Flen
  double fv_linear_extrap_threshold = 0.95;
  double maximum_pennation_angle = std::acos(0.1);
  double minimum_activation = 0.01;
};

class Thelen2003Muscle : public MuscleModel {
 public:
  static constexpr const char* kKind = "Thelen2003Muscle";
  // Throws std::invalid_argument on parameters out of range.
  explicit Thelen2003Muscle(const Thelen2003Parameters& p);
  static std::shared_ptr<const MuscleModel> from_properties(const MuscleModelProperties& props);

  const char* kind() const override { return kKind; }
  MuscleModelProperties properties() const override;
  using MuscleModel::solve_isometric;
  MuscleTendonEquilibrium solve_isometric(const MuscleTendonParameters& p, double lmt,
                                          double fiber_length_guess) const override;
  ScalarFunction sampled_curve(MuscleCurve curve) const override;

  const Thelen2003Parameters& parameters() const { return p_; }
  // The curves, each with its slope: fiber length / l0M -> force / F0M, and
  // tendon length / lsT -> force / F0M.
  double active_force_length(double lm_n, double& slope) const;
  double passive_force_length(double lm_n, double& slope) const;
  double tendon_force_length(double lt_n, double& slope) const;
  // The strain where the tendon's toe ends (its force is 0.33 F0M there).
  double toe_strain() const { return toe_strain_; }

 private:
  Thelen2003Parameters p_;
  double toe_strain_ = 0.0, linear_stiffness_ = 0.0;
};

}  // namespace reconsim
