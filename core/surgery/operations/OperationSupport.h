// What the families of operations share (internal to core/surgery): what each
// stage is given besides the model, the look-ups that fail with a message for the
// user, and the pieces of a Lua line. Each family (MuscleOps, PathPointOps,
// FunctionOps, JointOps, OsteotomyOps, WrapOps) holds, for each of its operations,
// the four stages side by side: validate, apply, the part it changes and its Lua
// line, so that one operation is read and changed in one place. Operation.cpp
// dispatches.
#pragma once

#include <Eigen/Core>
#include <string>

#include "reconsim/model/Model.h"
#include "reconsim/surgery/BoneCutter.h"
#include "reconsim/surgery/LuaText.h"
#include "reconsim/surgery/Operation.h"

namespace reconsim::operations {

struct OperationContext {
  const Model& original;                 // as loaded: what the Restore operations go back to
  const SegmentBoneCutter& bone_cutter;  // cuts an osteotomy's bones; empty: they stay whole
};

// std::invalid_argument with the message: how every stage refuses an operation.
[[noreturn]] void fail(const std::string& message);

// The index of a named part, or a failure naming what the model has instead.
int muscle_index(const Model& model, const std::string& name);
int segment_index(const Model& model, const std::string& name);
int coordinate_index(const Model& model, const std::string& name);
int joint_index(const Model& model, const std::string& name);
int function_index(const Model& model, const std::string& name);

void check_finite(double value, const std::string& what);
void check_finite(const Eigen::Vector3d& v, const std::string& what);

bool is_rotational(const Model& model, int coordinate);

// "{x, y, z}" in the procedure's numbers.
std::string lua_vector(const Eigen::Vector3d& v);
// A 0-based point, knot or term index as Lua's 1-based one.
std::string lua_index(int index);

}  // namespace reconsim::operations
