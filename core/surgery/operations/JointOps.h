// The operations on the joints and their coordinates: a dof's constant, a
// rotation axis, the joint restored as loaded with its functions, and a
// coordinate's recorded value.
// Each: validate (std::invalid_argument with a message for the user), apply (after
// validate), the part it changes, its Lua line (Operation.h has the API's words).
#pragma once

#include <string>

#include "reconsim/surgery/operations/OperationSupport.h"

namespace reconsim::operations {

void validate(const Model& model, const OperationContext& context, const SetJointConstant& op);
void apply(Model& model, const OperationContext& context, const SetJointConstant& op);
ModelPart part_changed(const Model& model, const SetJointConstant& op);
std::string lua_line(const Model& model, const SetJointConstant& op);

void validate(const Model& model, const OperationContext& context, const SetJointAxis& op);
void apply(Model& model, const OperationContext& context, const SetJointAxis& op);
ModelPart part_changed(const Model& model, const SetJointAxis& op);
std::string lua_line(const Model& model, const SetJointAxis& op);

void validate(const Model& model, const OperationContext& context, const RestoreJoint& op);
void apply(Model& model, const OperationContext& context, const RestoreJoint& op);
ModelPart part_changed(const Model& model, const RestoreJoint& op);
std::string lua_line(const Model& model, const RestoreJoint& op);

void validate(const Model& model, const OperationContext& context, const SetCoordinate& op);
void apply(Model& model, const OperationContext& context, const SetCoordinate& op);
ModelPart part_changed(const Model& model, const SetCoordinate& op);
std::string lua_line(const Model& model, const SetCoordinate& op);

}  // namespace reconsim::operations
