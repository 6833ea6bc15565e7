// The operations on one muscle as a whole or on its parameters: a parameter set,
// the tendon or the fibers lengthened, the tendon cut or repaired, the muscle
// restored as loaded or removed from the model.
// Each: validate (std::invalid_argument with a message for the user), apply (after
// validate), the part it changes, its Lua line (Operation.h has the API's words).
#pragma once

#include <string>

#include "reconsim/surgery/operations/OperationSupport.h"

namespace reconsim::operations {

void validate(const Model& model, const OperationContext& context, const SetMuscleParameter& op);
void apply(Model& model, const OperationContext& context, const SetMuscleParameter& op);
ModelPart part_changed(const Model& model, const SetMuscleParameter& op);
std::string lua_line(const Model& model, const SetMuscleParameter& op);

void validate(const Model& model, const OperationContext& context, const ChangeTendonLength& op);
void apply(Model& model, const OperationContext& context, const ChangeTendonLength& op);
ModelPart part_changed(const Model& model, const ChangeTendonLength& op);
std::string lua_line(const Model& model, const ChangeTendonLength& op);

void validate(const Model& model, const OperationContext& context, const ChangeFiberLength& op);
void apply(Model& model, const OperationContext& context, const ChangeFiberLength& op);
ModelPart part_changed(const Model& model, const ChangeFiberLength& op);
std::string lua_line(const Model& model, const ChangeFiberLength& op);

void validate(const Model& model, const OperationContext& context, const Tenotomy& op);
void apply(Model& model, const OperationContext& context, const Tenotomy& op);
ModelPart part_changed(const Model& model, const Tenotomy& op);
std::string lua_line(const Model& model, const Tenotomy& op);

void validate(const Model& model, const OperationContext& context, const RestoreMuscle& op);
void apply(Model& model, const OperationContext& context, const RestoreMuscle& op);
ModelPart part_changed(const Model& model, const RestoreMuscle& op);
std::string lua_line(const Model& model, const RestoreMuscle& op);

void validate(const Model& model, const OperationContext& context, const RemoveMuscle& op);
void apply(Model& model, const OperationContext& context, const RemoveMuscle& op);
ModelPart part_changed(const Model& model, const RemoveMuscle& op);
std::string lua_line(const Model& model, const RemoveMuscle& op);

}  // namespace reconsim::operations
