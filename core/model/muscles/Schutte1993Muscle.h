// Schutte (1993)'s muscle as OpenSim 4.6's Schutte1993Muscle_Deprecated finds its
// isometric force: the Hill model on the muscle's own curves (the file's
// functions: tendon force against strain, active and passive force against
// normalized fiber length), fibers of constant thickness, solved by its own
// iteration, which stops once the force error is below 0.01 N. That stop leaves
// OpenSim's fibers up to about 1e-5 m from the exact equilibrium; this class
// follows the same steps to land where OpenSim does.
#pragma once

#include <memory>

#include "reconsim/model/muscles/MuscleModel.h"

namespace reconsim {

class Schutte1993Muscle : public MuscleModel {
 public:
  static constexpr const char* kKind = "Schutte1993Muscle_Deprecated";
  // Its own properties only shape its dynamics (time_scale, activation1,
  // activation2, damping), kept so a file written back keeps them.
  explicit Schutte1993Muscle(MuscleModelProperties properties);
  static std::shared_ptr<const MuscleModel> from_properties(const MuscleModelProperties& props);

  const char* kind() const override { return kKind; }
  MuscleModelProperties properties() const override { return properties_; }
  bool uses_curves() const override { return true; }
  using MuscleModel::solve_isometric;
  MuscleTendonEquilibrium solve_isometric(const MuscleTendonParameters& p, double lmt,
                                          double fiber_length_guess) const override;
  // The model has no curves of its own: the muscle's are the file's.
  ScalarFunction sampled_curve(MuscleCurve curve) const override;

 private:
  MuscleModelProperties properties_;
};

}  // namespace reconsim
