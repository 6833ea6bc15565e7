// The operations on a muscle's path points: added, moved, deleted, put on another
// segment, given or cleared ranges, and the tendon transfer that moves several.
// Each: validate (std::invalid_argument with a message for the user), apply (after
// validate), the part it changes, its Lua line (Operation.h has the API's words).
#pragma once

#include <string>

#include "reconsim/surgery/operations/OperationSupport.h"

namespace reconsim::operations {

void validate(const Model& model, const OperationContext& context, const AddPathPoint& op);
void apply(Model& model, const OperationContext& context, const AddPathPoint& op);
ModelPart part_changed(const Model& model, const AddPathPoint& op);
std::string lua_line(const Model& model, const AddPathPoint& op);

void validate(const Model& model, const OperationContext& context, const MovePathPoint& op);
void apply(Model& model, const OperationContext& context, const MovePathPoint& op);
ModelPart part_changed(const Model& model, const MovePathPoint& op);
std::string lua_line(const Model& model, const MovePathPoint& op);

void validate(const Model& model, const OperationContext& context, const DeletePathPoint& op);
void apply(Model& model, const OperationContext& context, const DeletePathPoint& op);
ModelPart part_changed(const Model& model, const DeletePathPoint& op);
std::string lua_line(const Model& model, const DeletePathPoint& op);

void validate(const Model& model, const OperationContext& context, const SetPointSegment& op);
void apply(Model& model, const OperationContext& context, const SetPointSegment& op);
ModelPart part_changed(const Model& model, const SetPointSegment& op);
std::string lua_line(const Model& model, const SetPointSegment& op);

void validate(const Model& model, const OperationContext& context, const SetPointRange& op);
void apply(Model& model, const OperationContext& context, const SetPointRange& op);
ModelPart part_changed(const Model& model, const SetPointRange& op);
std::string lua_line(const Model& model, const SetPointRange& op);

void validate(const Model& model, const OperationContext& context, const ClearPointRange& op);
void apply(Model& model, const OperationContext& context, const ClearPointRange& op);
ModelPart part_changed(const Model& model, const ClearPointRange& op);
std::string lua_line(const Model& model, const ClearPointRange& op);

void validate(const Model& model, const OperationContext& context, const TendonTransfer& op);
void apply(Model& model, const OperationContext& context, const TendonTransfer& op);
ModelPart part_changed(const Model& model, const TendonTransfer& op);
std::string lua_line(const Model& model, const TendonTransfer& op);

}  // namespace reconsim::operations
