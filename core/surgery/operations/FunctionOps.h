// The operations on the knots of a kinematic function (the splines a joint's
// dofs follow): moved, added, deleted.
// Each: validate (std::invalid_argument with a message for the user), apply (after
// validate), the part it changes, its Lua line (Operation.h has the API's words).
#pragma once

#include <string>

#include "reconsim/surgery/operations/OperationSupport.h"

namespace reconsim::operations {

void validate(const Model& model, const OperationContext& context, const MoveFunctionPoint& op);
void apply(Model& model, const OperationContext& context, const MoveFunctionPoint& op);
ModelPart part_changed(const Model& model, const MoveFunctionPoint& op);
std::string lua_line(const Model& model, const MoveFunctionPoint& op);

void validate(const Model& model, const OperationContext& context, const AddFunctionPoint& op);
void apply(Model& model, const OperationContext& context, const AddFunctionPoint& op);
ModelPart part_changed(const Model& model, const AddFunctionPoint& op);
std::string lua_line(const Model& model, const AddFunctionPoint& op);

void validate(const Model& model, const OperationContext& context, const DeleteFunctionPoint& op);
void apply(Model& model, const OperationContext& context, const DeleteFunctionPoint& op);
ModelPart part_changed(const Model& model, const DeleteFunctionPoint& op);
std::string lua_line(const Model& model, const DeleteFunctionPoint& op);

}  // namespace reconsim::operations
