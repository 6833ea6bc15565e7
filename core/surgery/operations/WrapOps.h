// The operations on wraps: a wrap object put in or taken out of a muscle's list of
// wraps, and a wrap object's sizes, placement, quadrant and active flag changed.
// Each: validate (std::invalid_argument with a message for the user), apply (after
// validate), the part it changes, its Lua line (Operation.h has the API's words).
#pragma once

#include <string>

#include "reconsim/surgery/operations/OperationSupport.h"

namespace reconsim::operations {

// The index of a named wrap object, or a failure naming what the model has instead.
int wrap_object_index(const Model& model, const std::string& name);

void validate(const Model& model, const OperationContext& context, const AddMuscleWrap& op);
void apply(Model& model, const OperationContext& context, const AddMuscleWrap& op);
ModelPart part_changed(const Model& model, const AddMuscleWrap& op);
std::string lua_line(const Model& model, const AddMuscleWrap& op);

void validate(const Model& model, const OperationContext& context, const RemoveMuscleWrap& op);
void apply(Model& model, const OperationContext& context, const RemoveMuscleWrap& op);
ModelPart part_changed(const Model& model, const RemoveMuscleWrap& op);
std::string lua_line(const Model& model, const RemoveMuscleWrap& op);

void validate(const Model& model, const OperationContext& context, const SetWrapSize& op);
void apply(Model& model, const OperationContext& context, const SetWrapSize& op);
ModelPart part_changed(const Model& model, const SetWrapSize& op);
std::string lua_line(const Model& model, const SetWrapSize& op);

void validate(const Model& model, const OperationContext& context, const SetWrapPlacement& op);
void apply(Model& model, const OperationContext& context, const SetWrapPlacement& op);
ModelPart part_changed(const Model& model, const SetWrapPlacement& op);
std::string lua_line(const Model& model, const SetWrapPlacement& op);

void validate(const Model& model, const OperationContext& context, const SetWrapQuadrant& op);
void apply(Model& model, const OperationContext& context, const SetWrapQuadrant& op);
ModelPart part_changed(const Model& model, const SetWrapQuadrant& op);
std::string lua_line(const Model& model, const SetWrapQuadrant& op);

void validate(const Model& model, const OperationContext& context, const SetWrapActive& op);
void apply(Model& model, const OperationContext& context, const SetWrapActive& op);
ModelPart part_changed(const Model& model, const SetWrapActive& op);
std::string lua_line(const Model& model, const SetWrapActive& op);

// How the path point operations keep the wraps' 1-based ranges on the same points:
// a point inserted at (0-based) `index` shifts every bound at or after it by one.
void shift_wrap_ranges_for_insertion(Muscle& muscle, int index);
// A point deleted at `index`: later bounds move down by one; a bound on the deleted
// point moves to its neighbour inside the range. Fails (before anything changes) when
// a wrap's range would then span no segment of the path.
void check_wrap_ranges_for_deletion(const Model& model, const Muscle& muscle, int index);
void shift_wrap_ranges_for_deletion(Muscle& muscle, int index);

}  // namespace reconsim::operations
