// A muscle model with curves and an equilibrium of its own (OpenSim's muscle
// classes), behind one interface: the muscle-tendon solver asks a muscle's model,
// when it has one, for its isometric equilibrium; readers build models by class
// name from their properties and writers write those properties back. A muscle
// without a model is the Hill model on the muscle's own curves (SIMM, the 1990
// model), solved in MuscleTendon.cpp.
//
// A new kind is one file (a class deriving from MuscleModel, with a
// `from_properties` builder), its line in MuscleModel.cpp's list, and a test.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "reconsim/model/Muscle.h"
#include "reconsim/model/ScalarFunction.h"

namespace reconsim {

struct MuscleTendonParameters;
struct MuscleTendonEquilibrium;

// A model's own properties, named as in .osim files; those of a curve object as
// "CurveClass.property" (ActiveForceLengthCurve.minimum_value). Flags are 0 or 1.
using MuscleModelProperties = std::vector<std::pair<std::string, double>>;

class MuscleModel {
 public:
  virtual ~MuscleModel() = default;

  // The .osim class: "Millard2012EquilibriumMuscle", "Thelen2003Muscle".
  virtual const char* kind() const = 0;
  // Every property in use, defaults included, in a fixed order; optional
  // properties that are not set are left out (the model then derives them).
  virtual MuscleModelProperties properties() const = 0;

  // The fibers and tendon in static equilibrium at muscle-tendon length `lmt` with
  // zero fiber velocity, for the muscle's F0M, l0M, lsT, alpha0 and activation.
  // `fiber_length_guess` (m, when positive) is where the equilibrium is probably:
  // a model may start there when that gives OpenSim's answer all the same.
  virtual MuscleTendonEquilibrium solve_isometric(const MuscleTendonParameters& p, double lmt,
                                                  double fiber_length_guess) const = 0;
  MuscleTendonEquilibrium solve_isometric(const MuscleTendonParameters& p, double lmt) const;

  // Whether the model works on the muscle's own curves (those of
  // MuscleTendonParameters, the file's functions) rather than curves of its own.
  virtual bool uses_curves() const { return false; }

  // The model's curve in the variables of the curve model (tendon strain, fiber
  // length / l0M, fiber velocity / (vmax l0M)), sampled densely, for formats that
  // can only hold curves (SIMM) and for display.
  virtual ScalarFunction sampled_curve(MuscleCurve curve) const = 0;
};

// Whether `kind` names a muscle class that has a model here.
bool is_muscle_model_kind(const std::string& kind);
// The model of class `kind` with `properties` (unnamed ones take their defaults).
// Throws std::invalid_argument with a message for the user on an unknown kind or
// parameters the model refuses. Properties the model does not have are ignored,
// and listed in `ignored` when given.
std::shared_ptr<const MuscleModel> make_muscle_model(const std::string& kind,
                                                     const MuscleModelProperties& properties,
                                                     std::vector<std::string>* ignored = nullptr);

// For models' builders: the value of `name` in `properties`, else `fallback`.
double property_or(const MuscleModelProperties& properties, const std::string& name,
                   double fallback);
bool has_property(const MuscleModelProperties& properties, const std::string& name);

}  // namespace reconsim
