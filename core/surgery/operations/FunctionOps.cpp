#include "reconsim/surgery/operations/FunctionOps.h"

namespace reconsim::operations {

namespace {

void check_knot_index(const std::string& function, const ScalarFunction& f, int index) {
  if (index < 0 || index >= static_cast<int>(f.size())) {
    fail("function " + function + " has no point " + std::to_string(index + 1) + " (it has " +
         std::to_string(f.size()) + ")");
  }
}

ModelPart the_function(const Model& model, const std::string& function) {
  return ModelPart{ModelPart::Kind::Function, model.find_function(function)};
}

}  // namespace

// Each validation makes the change on a copy of the curve: ScalarFunction throws
// std::invalid_argument itself when the knots would no longer increase.

// ---- MoveFunctionPoint -------------------------------------------------------

void validate(const Model& model, const OperationContext&, const MoveFunctionPoint& op) {
  ScalarFunction f = model.functions[function_index(model, op.function)].curve;
  check_knot_index(op.function, f, op.index);
  f.set_point(op.index, op.x, op.y);
}
void apply(Model& model, const OperationContext&, const MoveFunctionPoint& op) {
  model.functions[model.find_function(op.function)].curve.set_point(op.index, op.x, op.y);
}
ModelPart part_changed(const Model& model, const MoveFunctionPoint& op) {
  return the_function(model, op.function);
}
std::string lua_line(const Model&, const MoveFunctionPoint& op) {
  return "m:move_function_point(" + lua_quoted(op.function) + ", " + lua_index(op.index) + ", " +
         lua_number(op.x) + ", " + lua_number(op.y) + ")";
}

// ---- AddFunctionPoint --------------------------------------------------------

void validate(const Model& model, const OperationContext&, const AddFunctionPoint& op) {
  ScalarFunction f = model.functions[function_index(model, op.function)].curve;
  f.insert_point(op.x, op.y);
}
void apply(Model& model, const OperationContext&, const AddFunctionPoint& op) {
  model.functions[model.find_function(op.function)].curve.insert_point(op.x, op.y);
}
ModelPart part_changed(const Model& model, const AddFunctionPoint& op) {
  return the_function(model, op.function);
}
std::string lua_line(const Model&, const AddFunctionPoint& op) {
  return "m:add_function_point(" + lua_quoted(op.function) + ", " + lua_number(op.x) + ", " +
         lua_number(op.y) + ")";
}

// ---- DeleteFunctionPoint -----------------------------------------------------

void validate(const Model& model, const OperationContext&, const DeleteFunctionPoint& op) {
  ScalarFunction f = model.functions[function_index(model, op.function)].curve;
  check_knot_index(op.function, f, op.index);
  if (f.size() <= 2) fail("function " + op.function + " must keep at least 2 points");
  f.remove_point(op.index);
}
void apply(Model& model, const OperationContext&, const DeleteFunctionPoint& op) {
  model.functions[model.find_function(op.function)].curve.remove_point(op.index);
}
ModelPart part_changed(const Model& model, const DeleteFunctionPoint& op) {
  return the_function(model, op.function);
}
std::string lua_line(const Model&, const DeleteFunctionPoint& op) {
  return "m:delete_function_point(" + lua_quoted(op.function) + ", " + lua_index(op.index) + ")";
}

}  // namespace reconsim::operations
