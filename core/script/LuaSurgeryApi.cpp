// The surgical edits of a Lua model: each one an operation of its SurgerySession,
// so it can be undone and appears in the procedure.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "reconsim/io/ModelWriter.h"
#include "reconsim/io/SegmentSurface.h"
#include "reconsim/script/LuaAmounts.h"
#include "reconsim/script/LuaBinding.h"
#include "reconsim/script/ScriptRunner.h"
#include "reconsim/surgery/AttachToBone.h"

namespace reconsim::lua {

// ---- surgery: each edit is an operation of the session -----------------------

// A 1-based point or knot index from Lua, 0-based for C++.
static int index_argument(lua_State* L, int arg) {
  return static_cast<int>(luaL_checkinteger(L, arg)) - 1;
}

template <class Op>
int apply_and_return(lua_State* L, const Op& op) {
  check_model(L, 1)->apply(op);
  return 0;
}

static int change_tendon(lua_State* L, double sign, LengthUnit unit, const char* function) {
  const std::string muscle = luaL_checkstring(L, 2);
  const double amount = unit == LengthUnit::Percent
                            ? luaL_checknumber(L, 3)
                            : length_change_argument(L, 3, check_model(L, 1)->model(), muscle,
                                                     MuscleParameter::TendonSlackLength, function);
  return apply_and_return(L, ChangeTendonLength{muscle, sign * amount, unit});
}
int model_lengthen_tendon(lua_State* L) {
  return change_tendon(L, +1, LengthUnit::Metres, "lengthen_tendon");
}
int model_shorten_tendon(lua_State* L) {
  return change_tendon(L, -1, LengthUnit::Metres, "shorten_tendon");
}
int model_lengthen_tendon_percent(lua_State* L) {
  return change_tendon(L, +1, LengthUnit::Percent, "lengthen_tendon_percent");
}
int model_shorten_tendon_percent(lua_State* L) {
  return change_tendon(L, -1, LengthUnit::Percent, "shorten_tendon_percent");
}
int model_change_fiber_length(lua_State* L) {
  const std::string muscle = luaL_checkstring(L, 2);
  return apply_and_return(
      L, ChangeFiberLength{muscle,
                           length_change_argument(L, 3, check_model(L, 1)->model(), muscle,
                                                  MuscleParameter::OptimalFiberLength,
                                                  "change_fiber_length"),
                           LengthUnit::Metres});
}
int model_change_fiber_length_percent(lua_State* L) {
  return apply_and_return(
      L, ChangeFiberLength{luaL_checkstring(L, 2), luaL_checknumber(L, 3), LengthUnit::Percent});
}
int model_tenotomy(lua_State* L) {
  return apply_and_return(L, Tenotomy{luaL_checkstring(L, 2), true});
}
int model_reverse_tenotomy(lua_State* L) {
  return apply_and_return(L, Tenotomy{luaL_checkstring(L, 2), false});
}

static std::string string_field(lua_State* L, int table, const char* key, const char* what) {
  if (lua_getfield(L, table, key) != LUA_TSTRING) luaL_error(L, "%s needs %s = NAME", what, key);
  std::string value = lua_tostring(L, -1);
  lua_pop(L, 1);
  return value;
}

int model_add_point(lua_State* L) {
  check_lua_table_keys(L, 4, "Model:add_point");
  AddPathPoint op{
      luaL_checkstring(L, 2), index_argument(L, 3), string_field(L, 4, "segment", "add_point"), {}};
  lua_getfield(L, 4, "point");
  op.position = vector3(L, -1, "point");
  lua_pop(L, 1);
  return apply_and_return(L, op);
}
int model_move_point(lua_State* L) {
  return apply_and_return(L, MovePathPoint{luaL_checkstring(L, 2), index_argument(L, 3),
                                           vector3(L, 4, "the position")});
}
int model_delete_point(lua_State* L) {
  return apply_and_return(L, DeletePathPoint{luaL_checkstring(L, 2), index_argument(L, 3)});
}
int model_set_point_segment(lua_State* L) {
  return apply_and_return(
      L, SetPointSegment{luaL_checkstring(L, 2), index_argument(L, 3), luaL_checkstring(L, 4)});
}
int model_set_point_range(lua_State* L) {
  ScriptModel& m = *check_model(L, 1);
  const std::string coordinate = luaL_checkstring(L, 4);
  const Coordinate& c = m.model().coordinates[coordinate_index(m.model(), coordinate)];
  return apply_and_return(L, SetPointRange{luaL_checkstring(L, 2), index_argument(L, 3), coordinate,
                                           coordinate_from_user(c, luaL_checknumber(L, 5)),
                                           coordinate_from_user(c, luaL_checknumber(L, 6))});
}
int model_clear_point_range(lua_State* L) {
  return apply_and_return(
      L, ClearPointRange{luaL_checkstring(L, 2), index_argument(L, 3), luaL_optstring(L, 4, "")});
}

// m:transfer("TIBPOST", {segment = "calcn", point = {x, y, z}}) moves the insertion;
// {segment =, points = {3, 4}, positions = {{...}, {...}}} moves the listed points.
int model_transfer(lua_State* L) {
  check_lua_table_keys(L, 3, "Model:transfer");
  TendonTransfer op{luaL_checkstring(L, 2), string_field(L, 3, "segment", "transfer"), {}, {}};
  if (lua_getfield(L, 3, "point") == LUA_TTABLE) {
    op.positions.push_back(vector3(L, -1, "point"));
    lua_pop(L, 1);
  } else {
    lua_pop(L, 1);
    if (lua_getfield(L, 3, "points") != LUA_TTABLE ||
        lua_getfield(L, 3, "positions") != LUA_TTABLE) {
      luaL_error(L, "transfer needs point = {x, y, z}, or points = {...} and positions = {...}");
    }
    const lua_Integer n = luaL_len(L, -2);
    if (luaL_len(L, -1) != n) luaL_error(L, "transfer needs one position per point");
    for (lua_Integer i = 1; i <= n; ++i) {
      lua_geti(L, -2, i);
      op.points.push_back(static_cast<int>(luaL_checkinteger(L, -1)) - 1);
      lua_pop(L, 1);
      lua_geti(L, -1, i);
      op.positions.push_back(vector3(L, -1, "positions[i]"));
      lua_pop(L, 1);
    }
    lua_pop(L, 2);
  }
  return apply_and_return(L, op);
}
int model_restore_muscle(lua_State* L) {
  return apply_and_return(L, RestoreMuscle{luaL_checkstring(L, 2)});
}
int model_move_function_point(lua_State* L) {
  return apply_and_return(L, MoveFunctionPoint{luaL_checkstring(L, 2), index_argument(L, 3),
                                               luaL_checknumber(L, 4), luaL_checknumber(L, 5)});
}
int model_add_function_point(lua_State* L) {
  return apply_and_return(
      L, AddFunctionPoint{luaL_checkstring(L, 2), luaL_checknumber(L, 3), luaL_checknumber(L, 4)});
}
int model_delete_function_point(lua_State* L) {
  return apply_and_return(L, DeleteFunctionPoint{luaL_checkstring(L, 2), index_argument(L, 3)});
}

static int dof_argument(lua_State* L, int arg) {
  const std::string name = luaL_checkstring(L, arg);
  for (int dof = 0; dof < kDofCount; ++dof) {
    if (name == dof_name(dof)) return dof;
  }
  return luaL_error(L, "'%s' is not one of tx, ty, tz, r1, r2, r3", name.c_str());
}

int model_set_joint_constant(lua_State* L) {
  const int dof = dof_argument(L, 3);
  const double value = luaL_checknumber(L, 5);
  return apply_and_return(
      L, SetJointConstant{luaL_checkstring(L, 2), dof, index_argument(L, 4),
                          Joint::is_rotation(dof) ? degrees_to_radians(value) : value});
}
int model_set_joint_axis(lua_State* L) {
  const int dof = dof_argument(L, 3);
  if (!Joint::is_rotation(dof)) luaL_error(L, "an axis belongs to r1, r2 or r3");
  return apply_and_return(
      L, SetJointAxis{luaL_checkstring(L, 2), dof - kR1, vector3(L, 4, "the axis")});
}

int model_set_coordinate(lua_State* L) {
  ScriptModel& m = *check_model(L, 1);
  const std::string name = luaL_checkstring(L, 2);
  const double value = luaL_checknumber(L, 3);
  const Coordinate& c = m.model().coordinates[coordinate_index(m.model(), name)];
  double si = coordinate_from_user(c, value);
  // A range limit typed in degrees may convert a rounding away from the stored
  // limit; as m:set does, that still counts as the limit.
  if (c.clamped && std::abs(si - c.range_min) <= 1e-12) si = std::max(si, c.range_min);
  if (c.clamped && std::abs(si - c.range_max) <= 1e-12) si = std::min(si, c.range_max);
  return apply_and_return(L, SetCoordinate{name, si});
}
int model_remove_muscle(lua_State* L) {
  return apply_and_return(L, RemoveMuscle{luaL_checkstring(L, 2)});
}
int model_restore_joint(lua_State* L) {
  return apply_and_return(L, RestoreJoint{luaL_checkstring(L, 2)});
}

// The vector field `key` of the table at `table`, or `fallback` when it is absent.
static Eigen::Vector3d vector_field(lua_State* L, int table, const char* key,
                                    const Eigen::Vector3d& fallback, bool required,
                                    const char* what) {
  const int type = lua_getfield(L, table, key);
  Eigen::Vector3d v = fallback;
  if (type == LUA_TNIL) {
    if (required) luaL_error(L, "%s needs %s = {x, y, z}", what, key);
  } else {
    v = vector3(L, -1, key);
  }
  lua_pop(L, 1);
  return v;
}

// table[key] as a boolean, `fallback` when absent; an error for any other type.
bool boolean_field(lua_State* L, int table, const char* key, bool fallback, const char* what) {
  const int type = lua_getfield(L, table, key);
  bool value = fallback;
  if (type == LUA_TBOOLEAN) {
    value = lua_toboolean(L, -1) != 0;
  } else if (type != LUA_TNIL) {
    luaL_error(L, "%s: %s must be true or false, not a %s", what, key, lua_typename(L, type));
  }
  lua_pop(L, 1);
  return value;
}

// m:osteotomy{segment =, point =, normal =, moving = "distal" | "proximal",
//   translate =, rotate = {axis =, angle = DEGREES, pivot =}, name =, joint =,
//   bones = true, keep_fiber_lengths = false}
int model_osteotomy(lua_State* L) {
  check_lua_table_keys(L, 2, "Model:osteotomy");
  Osteotomy op;
  op.segment = string_field(L, 2, "segment", "osteotomy");
  op.point = vector_field(L, 2, "point", op.point, true, "osteotomy");
  op.normal = vector_field(L, 2, "normal", op.normal, true, "osteotomy");
  op.translation = displacement_field(L, 2, "translate", op.translation, "osteotomy");
  const int moving = lua_getfield(L, 2, "moving");
  if (moving != LUA_TNIL) {
    const std::string side = moving == LUA_TSTRING ? lua_tostring(L, -1) : "";
    if (side == "distal") {
      op.moving = Osteotomy::Moving::Distal;
    } else if (side == "proximal") {
      op.moving = Osteotomy::Moving::Proximal;
    } else {
      luaL_error(L, "osteotomy: moving must be \"distal\" or \"proximal\"");
    }
  }
  lua_pop(L, 1);
  const int rotate = lua_getfield(L, 2, "rotate");
  if (rotate == LUA_TTABLE) {
    const int table = lua_gettop(L);
    check_lua_table_keys(L, table, "Model:osteotomy rotate");
    op.axis = vector_field(L, table, "axis", op.axis, true, "osteotomy rotate");
    op.pivot = vector_field(L, table, "pivot", op.pivot, false, "osteotomy rotate");
    op.angle = angle_field_radians(L, table, "angle", "osteotomy rotate");
  } else if (rotate != LUA_TNIL) {
    luaL_error(L,
               "osteotomy: rotate must be a table {axis = {x, y, z}, angle = DEGREES, pivot = "
               "{x, y, z}}");
  }
  lua_pop(L, 1);
  if (lua_getfield(L, 2, "name") != LUA_TNIL)
    op.new_segment = string_field(L, 2, "name", "osteotomy");
  lua_pop(L, 1);
  if (lua_getfield(L, 2, "joint") != LUA_TNIL)
    op.new_joint = string_field(L, 2, "joint", "osteotomy");
  lua_pop(L, 1);
  op.cut_bones = boolean_field(L, 2, "bones", true, "osteotomy");
  op.keep_fiber_lengths = boolean_field(L, 2, "keep_fiber_lengths", false, "osteotomy");
  return apply_and_return(L, op);
}

// m:attach_point_to_bone("SOL", 2): the point onto the closest surface point of its
// segment's bones, read from the model's folder. The procedure records the
// MovePathPoint, so it replays without the bone files. Returns the new {x, y, z}.
int model_attach_point_to_bone(lua_State* L) {
  ScriptModel& m = *check_model(L, 1);
  const std::string muscle = luaL_checkstring(L, 2);
  const int index = index_argument(L, 3);
  const Muscle& target = m.model().muscles[muscle_by_name(m.model(), muscle)];
  if (index < 0 || index >= static_cast<int>(target.points.size())) {
    throw std::invalid_argument("muscle " + muscle + " has no point " + std::to_string(index + 1) +
                                " (it has " + std::to_string(target.points.size()) + ")");
  }
  const std::vector<BoneMesh> bones = read_segment_bones(
      m.model(), target.points[index].segment, bone_folders(m.folder, m.model().bone_path));
  const MovePathPoint op = attach_point_to_bone(m.model(), bones, muscle, index);
  m.apply(op);
  lua_createtable(L, 3, 0);
  for (int k = 0; k < 3; ++k) {
    lua_pushnumber(L, op.position[k]);
    lua_seti(L, -2, k + 1);
  }
  return 1;
}

int model_undo(lua_State* L) {
  ScriptModel& m = *check_model(L, 1);
  if (!m.session.can_undo()) throw std::runtime_error("nothing to undo");
  m.undo();
  return 0;
}
int model_redo(lua_State* L) {
  ScriptModel& m = *check_model(L, 1);
  if (!m.session.can_redo()) throw std::runtime_error("nothing to redo");
  m.redo();
  return 0;
}
int model_procedure(lua_State* L) {
  const std::string text = check_model(L, 1)->session.procedure();
  lua_pushlstring(L, text.data(), text.size());
  return 1;
}
int model_save_procedure(lua_State* L) {
  const std::string path = lua_path_argument(L, 2, /*for_writing=*/true);
  const ScriptModel& m = *check_model(L, 1);
  write_file_atomically(path, standalone_procedure(m.session, m.source));
  return 0;
}

}  // namespace reconsim::lua
