#include "reconsim/surgery/Operation.h"

#include <variant>

#include "reconsim/surgery/operations/FunctionOps.h"
#include "reconsim/surgery/operations/JointOps.h"
#include "reconsim/surgery/operations/MuscleOps.h"
#include "reconsim/surgery/operations/OsteotomyOps.h"
#include "reconsim/surgery/operations/PathPointOps.h"
#include "reconsim/surgery/operations/WrapOps.h"

// The dispatch only: each operation's stages are in its family's file
// (core/surgery/operations/), found by overload on the operation's type.

namespace reconsim {

void validate(const Model& model, const Model& original, const Operation& op) {
  const SegmentBoneCutter no_cutter;  // validation cuts nothing
  const operations::OperationContext context{original, no_cutter};
  std::visit([&](const auto& o) { operations::validate(model, context, o); }, op);
}

ModelPart part_changed_by(const Model& model, const Operation& op) {
  return std::visit([&](const auto& o) { return operations::part_changed(model, o); }, op);
}

void apply_operation(Model& model, const Model& original, const Operation& op,
                     const SegmentBoneCutter& bone_cutter) {
  const operations::OperationContext context{original, bone_cutter};
  std::visit(
      [&](const auto& o) {
        operations::validate(model, context, o);
        // Each apply works on a copy of the part it changes and then replaces it,
        // so that nothing is half done if anything throws.
        operations::apply(model, context, o);
      },
      op);
}

std::string to_lua(const Model& model, const Operation& op) {
  return std::visit([&](const auto& o) { return operations::lua_line(model, o); }, op);
}

}  // namespace reconsim
