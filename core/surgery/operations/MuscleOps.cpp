#include "reconsim/surgery/operations/MuscleOps.h"

#include <cmath>
#include <utility>

#include "reconsim/model/Units.h"

namespace reconsim::operations {

namespace {

// The new value of a length changed by `amount` in `unit`.
double changed_length(double old, double amount, LengthUnit unit) {
  return unit == LengthUnit::Metres ? old + amount : old * (1.0 + amount / 100.0);
}

void check_parameter(MuscleParameter p, double v) {
  check_finite(v, to_string(p));
  switch (p) {
    case MuscleParameter::MaxForce:  // as the muscle file allows: a muscle may have none
      if (!(v >= 0.0)) fail("max_force must be zero or more (got " + lua_number(v) + ")");
      break;
    case MuscleParameter::OptimalFiberLength:
    case MuscleParameter::TendonSlackLength:
    case MuscleParameter::MaxContractionVelocity:
      if (!(v > 0.0)) fail(std::string(to_string(p)) + " must be positive (got " + lua_number(v) + ")");
      break;
    case MuscleParameter::PennationAngle:
      if (!(v >= 0.0 && v < kPi / 2)) {
        fail("pennation_angle must be in [0, 90) degrees (got " + lua_degrees(v) + ")");
      }
      break;
    case MuscleParameter::Activation:
      if (!(v >= 0.0 && v <= 1.0)) fail("activation must be in [0, 1] (got " + lua_number(v) + ")");
      break;
  }
}

void check_change(const Model& model, const std::string& muscle, MuscleParameter p, double amount,
                  LengthUnit unit) {
  const int m = muscle_index(model, muscle);
  check_finite(amount, "the change");
  const double result = changed_length(model.parameter(m, p), amount, unit);
  if (!(result > 0.0) || !std::isfinite(result)) {
    fail(std::string(to_string(p)) + " of " + muscle + " would become " + lua_number(result) +
         " m; it must stay positive");
  }
}

void change_length(Model& model, const std::string& muscle, MuscleParameter p, double amount,
                   LengthUnit unit) {
  const int m = model.find_muscle(muscle);
  model.muscles[m].parameter(p) = changed_length(model.parameter(m, p), amount, unit);
}

ModelPart the_muscle(const Model& model, const std::string& muscle) {
  return ModelPart{ModelPart::Kind::Muscle, model.find_muscle(muscle)};
}

}  // namespace

// ---- SetMuscleParameter ------------------------------------------------------

void validate(const Model& model, const OperationContext&, const SetMuscleParameter& op) {
  muscle_index(model, op.muscle);
  check_parameter(op.parameter, op.value);
}
void apply(Model& model, const OperationContext&, const SetMuscleParameter& op) {
  model.muscles[model.find_muscle(op.muscle)].parameter(op.parameter) = op.value;
}
ModelPart part_changed(const Model& model, const SetMuscleParameter& op) {
  return the_muscle(model, op.muscle);
}
std::string lua_line(const Model&, const SetMuscleParameter& op) {
  const std::string value = op.parameter == MuscleParameter::PennationAngle ? lua_degrees(op.value)
                                                                            : lua_number(op.value);
  return "m:muscle(" + lua_quoted(op.muscle) + ")." + to_string(op.parameter) + " = " + value;
}

// ---- ChangeTendonLength ------------------------------------------------------

void validate(const Model& model, const OperationContext&, const ChangeTendonLength& op) {
  check_change(model, op.muscle, MuscleParameter::TendonSlackLength, op.amount, op.unit);
}
void apply(Model& model, const OperationContext&, const ChangeTendonLength& op) {
  change_length(model, op.muscle, MuscleParameter::TendonSlackLength, op.amount, op.unit);
}
ModelPart part_changed(const Model& model, const ChangeTendonLength& op) {
  return the_muscle(model, op.muscle);
}
std::string lua_line(const Model&, const ChangeTendonLength& op) {
  // The sign picks the verb (a negative zero shortens), the amount is written positive.
  std::string name = op.amount < 0 || std::signbit(op.amount) ? "shorten_tendon" : "lengthen_tendon";
  if (op.unit == LengthUnit::Percent) name += "_percent";
  return "m:" + name + "(" + lua_quoted(op.muscle) + ", " + lua_number(std::abs(op.amount)) + ")";
}

// ---- ChangeFiberLength -------------------------------------------------------

void validate(const Model& model, const OperationContext&, const ChangeFiberLength& op) {
  check_change(model, op.muscle, MuscleParameter::OptimalFiberLength, op.amount, op.unit);
}
void apply(Model& model, const OperationContext&, const ChangeFiberLength& op) {
  change_length(model, op.muscle, MuscleParameter::OptimalFiberLength, op.amount, op.unit);
}
ModelPart part_changed(const Model& model, const ChangeFiberLength& op) {
  return the_muscle(model, op.muscle);
}
std::string lua_line(const Model&, const ChangeFiberLength& op) {
  std::string name = "change_fiber_length";
  if (op.unit == LengthUnit::Percent) name += "_percent";
  return "m:" + name + "(" + lua_quoted(op.muscle) + ", " + lua_number(op.amount) + ")";
}

// ---- Tenotomy ----------------------------------------------------------------

void validate(const Model& model, const OperationContext&, const Tenotomy& op) {
  const Muscle& m = model.muscles[muscle_index(model, op.muscle)];
  if (op.cut && m.tenotomized) fail("muscle " + op.muscle + " is already tenotomized");
  if (!op.cut && !m.tenotomized) fail("muscle " + op.muscle + " is not tenotomized");
}
void apply(Model& model, const OperationContext&, const Tenotomy& op) {
  model.muscles[model.find_muscle(op.muscle)].tenotomized = op.cut;
}
ModelPart part_changed(const Model& model, const Tenotomy& op) {
  return the_muscle(model, op.muscle);
}
std::string lua_line(const Model&, const Tenotomy& op) {
  return std::string(op.cut ? "m:tenotomy(" : "m:reverse_tenotomy(") + lua_quoted(op.muscle) + ")";
}

// ---- RestoreMuscle -----------------------------------------------------------

void validate(const Model& model, const OperationContext& context, const RestoreMuscle& op) {
  muscle_index(model, op.muscle);
  if (context.original.find_muscle(op.muscle) < 0) {
    fail("muscle " + op.muscle + " is not in the original model");
  }
}
void apply(Model& model, const OperationContext& context, const RestoreMuscle& op) {
  model.muscles[model.find_muscle(op.muscle)] =
      context.original.muscles[context.original.find_muscle(op.muscle)];
}
ModelPart part_changed(const Model& model, const RestoreMuscle& op) {
  return the_muscle(model, op.muscle);
}
std::string lua_line(const Model&, const RestoreMuscle& op) {
  return "m:restore_muscle(" + lua_quoted(op.muscle) + ")";
}

// ---- RemoveMuscle ------------------------------------------------------------

void validate(const Model& model, const OperationContext&, const RemoveMuscle& op) {
  muscle_index(model, op.muscle);
}
void apply(Model& model, const OperationContext&, const RemoveMuscle& op) {
  model.muscles.erase(model.muscles.begin() + model.find_muscle(op.muscle));
  model.rebuild_groups();  // groups hold muscle indices
}
ModelPart part_changed(const Model&, const RemoveMuscle&) {
  return ModelPart{ModelPart::Kind::MuscleList, -1};
}
std::string lua_line(const Model&, const RemoveMuscle& op) {
  return "m:remove_muscle(" + lua_quoted(op.muscle) + ")";
}

}  // namespace reconsim::operations
