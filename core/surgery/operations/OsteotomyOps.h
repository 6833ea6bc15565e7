// The osteotomy as an operation: its plan (Osteotomy.h) is its validation, and
// its bones are cut by the cutter the context gives.
// Each: validate (std::invalid_argument with a message for the user), apply (after
// validate), the part it changes, its Lua line (Operation.h has the API's words).
#pragma once

#include <string>

#include "reconsim/surgery/operations/OperationSupport.h"

namespace reconsim::operations {

void validate(const Model& model, const OperationContext& context, const Osteotomy& op);
void apply(Model& model, const OperationContext& context, const Osteotomy& op);
ModelPart part_changed(const Model& model, const Osteotomy& op);
std::string lua_line(const Model& model, const Osteotomy& op);

}  // namespace reconsim::operations
