#include "reconsim/surgery/operations/JointOps.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace reconsim::operations {

namespace {

// For RestoreJoint: the kinematic functions the original joint's dofs use, as
// (index in `model`, index in `original`) pairs, each once. Throws when the joint
// or one of its functions is missing from either model.
std::vector<std::pair<int, int>> restored_functions(const Model& model, const Model& original,
                                                    const std::string& joint) {
  joint_index(model, joint);
  const int j = original.find_joint(joint);
  if (j < 0) fail("joint " + joint + " is not in the original model");
  std::vector<std::pair<int, int>> functions;
  for (const Dof& dof : original.joints[j].dofs) {
    for (const DofTerm& term : dof.terms) {
      if (term.kind != DofTerm::Kind::Function) continue;
      if (term.function < 0 || term.function >= static_cast<int>(original.functions.size())) {
        fail("joint " + joint + " of the original model uses a function that it does not have");
      }
      const std::string& name = original.functions[term.function].name;
      const int current = model.find_function(name);
      if (current < 0) {
        fail("joint " + joint + " uses function " + name + ", which is no longer in the model");
      }
      const std::pair<int, int> pair{current, term.function};
      if (std::find(functions.begin(), functions.end(), pair) == functions.end()) {
        functions.push_back(pair);
      }
    }
  }
  // The joint's own function terms then name functions by index in `model`: the
  // same functions only if the indices agree (operations never add or remove any).
  for (const auto& [current, loaded] : functions) {
    if (current != loaded) fail("the functions of joint " + joint + " have moved since loading");
  }
  return functions;
}

ModelPart the_joint(const Model& model, const std::string& joint) {
  return ModelPart{ModelPart::Kind::Joint, model.find_joint(joint)};
}

}  // namespace

// ---- SetJointConstant --------------------------------------------------------

void validate(const Model& model, const OperationContext&, const SetJointConstant& op) {
  const Joint& j = model.joints[joint_index(model, op.joint)];
  if (op.dof < 0 || op.dof >= kDofCount) fail("no dof " + std::to_string(op.dof));
  const auto& terms = j.dofs[op.dof].terms;
  if (op.term < 0 || op.term >= static_cast<int>(terms.size())) {
    fail("joint " + op.joint + " " + dof_name(op.dof) + " has no term " +
         std::to_string(op.term + 1));
  }
  if (terms[op.term].kind != DofTerm::Kind::Constant) {
    fail("joint " + op.joint + " " + dof_name(op.dof) + " term " + std::to_string(op.term + 1) +
         " is a function, not a constant");
  }
  check_finite(op.value, "the constant");
}
void apply(Model& model, const OperationContext&, const SetJointConstant& op) {
  model.joints[model.find_joint(op.joint)].dofs[op.dof].terms[op.term].constant = op.value;
}
ModelPart part_changed(const Model& model, const SetJointConstant& op) {
  return the_joint(model, op.joint);
}
std::string lua_line(const Model&, const SetJointConstant& op) {
  const std::string value = Joint::is_rotation(op.dof) ? lua_degrees(op.value) : lua_number(op.value);
  return "m:set_joint_constant(" + lua_quoted(op.joint) + ", " + lua_quoted(dof_name(op.dof)) +
         ", " + lua_index(op.term) + ", " + value + ")";
}

// ---- SetJointAxis ------------------------------------------------------------

void validate(const Model& model, const OperationContext&, const SetJointAxis& op) {
  joint_index(model, op.joint);
  if (op.axis < 0 || op.axis > 2) fail("a joint has axes 1 to 3 (r1, r2, r3)");
  check_finite(op.direction, "the axis");
  const double norm = op.direction.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) fail("an axis must not be zero");
}
void apply(Model& model, const OperationContext&, const SetJointAxis& op) {
  model.joints[model.find_joint(op.joint)].axes[op.axis] = op.direction.normalized();
}
ModelPart part_changed(const Model& model, const SetJointAxis& op) {
  return the_joint(model, op.joint);
}
std::string lua_line(const Model&, const SetJointAxis& op) {
  return "m:set_joint_axis(" + lua_quoted(op.joint) + ", " + lua_quoted(dof_name(kR1 + op.axis)) +
         ", " + lua_vector(op.direction) + ")";
}

// ---- RestoreJoint ------------------------------------------------------------

void validate(const Model& model, const OperationContext& context, const RestoreJoint& op) {
  restored_functions(model, context.original, op.joint);
}
void apply(Model& model, const OperationContext& context, const RestoreJoint& op) {
  const Model& original = context.original;
  const std::vector<std::pair<int, int>> functions = restored_functions(model, original, op.joint);
  model.joints[model.find_joint(op.joint)] = original.joints[original.find_joint(op.joint)];
  for (const auto& [current, loaded] : functions) {
    model.functions[current] = original.functions[loaded];
  }
}
ModelPart part_changed(const Model& model, const RestoreJoint& op) {
  // The joint and the functions of its dofs, which other joints may share.
  return ModelPart{ModelPart::Kind::Kinematics, model.find_joint(op.joint)};
}
std::string lua_line(const Model&, const RestoreJoint& op) {
  return "m:restore_joint(" + lua_quoted(op.joint) + ")";
}

// ---- SetCoordinate -----------------------------------------------------------

void validate(const Model& model, const OperationContext&, const SetCoordinate& op) {
  const Coordinate& c = model.coordinates[coordinate_index(model, op.coordinate)];
  if (!std::isfinite(op.value)) fail("coordinate " + op.coordinate + ": not a finite value");
  if (c.clamped && (op.value < c.range_min || op.value > c.range_max)) {
    const bool degrees = c.kind == CoordinateKind::Rotational;
    auto shown = [&](double v) { return degrees ? lua_degrees(v) : lua_number(v); };
    fail("coordinate " + op.coordinate + " = " + shown(op.value) + " is outside its range [" +
         shown(c.range_min) + ", " + shown(c.range_max) + "]" + (degrees ? " degrees" : " m"));
  }
}
void apply(Model& model, const OperationContext&, const SetCoordinate& op) {
  model.coordinates[model.find_coordinate(op.coordinate)].default_value = op.value;
}
ModelPart part_changed(const Model& model, const SetCoordinate& op) {
  return ModelPart{ModelPart::Kind::Coordinate, model.find_coordinate(op.coordinate)};
}
std::string lua_line(const Model& model, const SetCoordinate& op) {
  const int c = model.find_coordinate(op.coordinate);
  const bool degrees = c >= 0 && is_rotational(model, c);
  return "m:set_coordinate(" + lua_quoted(op.coordinate) + ", " +
         (degrees ? lua_degrees(op.value) : lua_number(op.value)) + ")";
}

}  // namespace reconsim::operations
