#include "reconsim/surgery/operations/OsteotomyOps.h"

#include "reconsim/surgery/Osteotomy.h"

namespace reconsim::operations {

void validate(const Model& model, const OperationContext&, const Osteotomy& op) {
  plan_osteotomy(model, op);
}
void apply(Model& model, const OperationContext& context, const Osteotomy& op) {
  apply_osteotomy(model, op, plan_osteotomy(model, op), context.bone_cutter);
}
ModelPart part_changed(const Model&, const Osteotomy&) {
  // A new segment and joint, points and joints moved, bones cut: the whole model.
  return ModelPart{ModelPart::Kind::Model, -1};
}
std::string lua_line(const Model&, const Osteotomy& op) {
  const bool distal = op.moving == Osteotomy::Moving::Distal;
  std::string line = "m:osteotomy{segment = " + lua_quoted(op.segment) +
                     ", point = " + lua_vector(op.point) + ", normal = " + lua_vector(op.normal) +
                     ", moving = " + (distal ? "\"distal\"" : "\"proximal\"") +
                     ", translate = " + lua_vector(op.translation) +
                     ", rotate = {axis = " + lua_vector(op.axis) +
                     ", angle = " + lua_degrees(op.angle) + ", pivot = " + lua_vector(op.pivot) +
                     "}";
  if (!op.new_segment.empty()) line += ", name = " + lua_quoted(op.new_segment);
  if (!op.new_joint.empty()) line += ", joint = " + lua_quoted(op.new_joint);
  if (!op.cut_bones) line += ", bones = false";
  if (op.keep_fiber_lengths) line += ", keep_fiber_lengths = true";
  return line + "}";
}

}  // namespace reconsim::operations
