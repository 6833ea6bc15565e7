// Millard, Uchida, Seth and Delp (2013)'s equilibrium muscle, as OpenSim 4.6's
// Millard2012EquilibriumMuscle computes it at rest: quintic Bezier curves
// (MillardCurves.h), fibers of constant thickness up to a maximum pennation, the
// shortest fiber the longer of the active curve's start and the fiber at that
// maximum, and a compliant or (ignore_tendon_compliance) rigid tendon. At zero
// fiber velocity the force-velocity multiplier is 1 and the damping force 0.
#pragma once

#include <cmath>
#include <memory>

#include "reconsim/model/muscles/MillardCurves.h"
#include "reconsim/model/muscles/MuscleModel.h"

namespace reconsim {

struct Millard2012Parameters {
  millard::ActiveForceLength active;
  millard::FiberForceLength passive;
  millard::TendonForceLength tendon;
  millard::ForceVelocity force_velocity;
  bool ignore_tendon_compliance = false;
  double fiber_damping = 0.1;
  double maximum_pennation_angle = std::acos(0.1);
  double minimum_activation = 0.01;
};

class Millard2012Muscle : public MuscleModel {
 public:
  static constexpr const char* kKind = "Millard2012EquilibriumMuscle";
  // Throws std::invalid_argument where OpenSim refuses the parameters.
  explicit Millard2012Muscle(const Millard2012Parameters& p);
  static std::shared_ptr<const MuscleModel> from_properties(const MuscleModelProperties& props);

  const char* kind() const override { return kKind; }
  MuscleModelProperties properties() const override;
  using MuscleModel::solve_isometric;
  MuscleTendonEquilibrium solve_isometric(const MuscleTendonParameters& p, double lmt,
                                          double fiber_length_guess) const override;
  ScalarFunction sampled_curve(MuscleCurve curve) const override;

  const Millard2012Parameters& parameters() const { return p_; }
  const QuinticBezierCurve& active_curve() const { return active_; }
  const QuinticBezierCurve& passive_curve() const { return passive_; }
  const QuinticBezierCurve& tendon_curve() const { return tendon_; }  // of lT / lsT
  const QuinticBezierCurve& force_velocity_curve() const { return force_velocity_; }
  // The shortest fiber for a muscle of optimal length l0M and pennation alpha0.
  double minimum_fiber_length(double l0, double alpha0) const;

 private:
  Millard2012Parameters p_;
  QuinticBezierCurve active_, passive_, tendon_, force_velocity_;
};

}  // namespace reconsim
