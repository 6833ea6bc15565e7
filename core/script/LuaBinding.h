// Shared by the files of the Lua binding (not part of the public API): the
// types scripts hold, their checked access, and the conversion of C++ errors.
#pragma once

#include <lauxlib.h>
#include <lua.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "reconsim/io/NumberFormat.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/model/Kinematics.h"
#include "reconsim/model/NameSuggestion.h"
#include "reconsim/model/Units.h"
#include "reconsim/script/LuaExtensions.h"
#include "reconsim/script/ScriptSandbox.h"
#include "reconsim/script/LuaTableKeys.h"
#include "reconsim/surgery/ProcedureScript.h"
#include "reconsim/surgery/SurgerySession.h"

namespace reconsim::lua {

inline const char* const kModelType = "reconsim.Model";
inline const char* const kMuscleType = "reconsim.Muscle";

// A model as scripts hold it: the description and a pose, evaluated when asked.
// Edits go through a SurgerySession, so they can be undone and written out as a
// procedure that replays them.
struct ScriptModel {
  SurgerySession session;
  State state;
  bool evaluated = false;
  std::string folder;  // of the joint file it was loaded from: bone files are found there
  ProcedureModelSource source;  // what m:save_procedure's script loads

  ScriptModel(Model m, std::string source_folder, ProcedureModelSource model_source,
              SegmentBoneCutter bone_cutter)
      : session(std::move(m), std::move(bone_cutter)),
        state(session.model()),
        folder(std::move(source_folder)),
        source(std::move(model_source)) {}
  const Model& model() const { return session.model(); }
  State& evaluated_state() {
    if (!evaluated) {
      evaluate_pose(model(), state);
      evaluated = true;
    }
    return state;
  }
  void changed() { evaluated = false; }
  // Each edit, its undo and its redo: the pose follows by the session's one rule
  // (SurgerySession::apply(op, state)), as a host's document does.
  void apply(const Operation& op) {
    session.apply(op, state);
    changed();
  }
  void undo() {
    session.undo(state);
    changed();
  }
  void redo() {
    session.redo(state);
    changed();
  }
};

using ModelHandle = std::shared_ptr<ScriptModel>;

// A muscle of a model, found again by name on each use: after the muscle is
// removed the handle reports that instead of reaching freed memory.
struct MuscleHandle {
  ModelHandle model;
  std::string name;
};

// C++ exceptions become Lua errors (LuaExtensions.h: the same for the functions
// that layers above add).
template <int (*Function)(lua_State*)>
int protect(lua_State* L) {
  return protect_lua_call<Function>(L);
}

// `m.lengthen_tendon("X", 1)` passes "X" where the method expects its object: say
// how to call a method instead of Lua's "number expected, got no value".
// The method is found by value in the type's methods, so the name is right however
// it was called (through pcall too, where Lua knows no name).
[[noreturn]] inline void method_called_without_object(lua_State* L, const char* type,
                                                      const char* metatable) {
  const char* object = std::string(metatable) == kModelType ? "m" : "muscle";
  std::string name = "method";
  lua_Debug ar;
  if (lua_getstack(L, 0, &ar) && lua_getinfo(L, "nf", &ar)) {
    if (ar.name) name = ar.name;
    const int function = lua_gettop(L);
    luaL_getmetatable(L, metatable);
    if (lua_istable(L, -1) && lua_getfield(L, -1, "methods") == LUA_TTABLE) {
      lua_pushnil(L);
      while (lua_next(L, -2) != 0) {
        if (lua_rawequal(L, -1, function) && lua_type(L, -2) == LUA_TSTRING) {
          name = lua_tostring(L, -2);
        }
        lua_pop(L, 1);
      }
    }
    lua_settop(L, function - 1);
  }
  throw std::invalid_argument(std::string(type) + ":" + name + " is a method: call it as " +
                              object + ":" + name + "(...), with ':', not " + object + "." + name +
                              "(...)");
}

inline ModelHandle& check_model(lua_State* L, int index) {
  // Methods get their model as the first argument; anything else there means `.`.
  if (index == 1 && !luaL_testudata(L, 1, kModelType))
    method_called_without_object(L, "Model", kModelType);
  return *static_cast<ModelHandle*>(luaL_checkudata(L, index, kModelType));
}

inline int muscle_index(const MuscleHandle& h) {
  const int m = h.model->model().find_muscle(h.name);
  if (m < 0) throw std::runtime_error("expired muscle: " + h.name + " is no longer in the model");
  return m;
}

inline MuscleHandle& check_muscle(lua_State* L, int index) {
  if (index == 1 && !luaL_testudata(L, 1, kMuscleType)) {
    method_called_without_object(L, "Muscle", kMuscleType);
  }
  return *static_cast<MuscleHandle*>(luaL_checkudata(L, index, kMuscleType));
}

inline int coordinate_index(const Model& model, const std::string& name) {
  const int c = model.find_coordinate(name);
  if (c < 0) throw std::runtime_error(unknown_name_message(model, ModelNameKind::Coordinate, name));
  return c;
}

inline int muscle_by_name(const Model& model, const std::string& name) {
  const int m = model.find_muscle(name);
  if (m < 0) throw std::runtime_error(unknown_name_message(model, ModelNameKind::Muscle, name));
  return m;
}

// coordinate_to_user (Units.h) as the script wrote it: the shortest decimal that
// converts to the same radians, so that m:get() after m:set(-30) gives -30, not
// -29.999999999999996.
inline double coordinate_as_typed(const Coordinate& c, double si) {
  if (c.kind != CoordinateKind::Rotational) return si;
  return std::stod(format_scaled(si, coordinate_units_per_si(c)));
}

// Its osteotomies cut bones with the run's cutter (ScriptOptions::bone_cutter).
inline void push_model(lua_State* L, Model model, std::string folder,
                       ProcedureModelSource source = {}) {
  SegmentBoneCutter bone_cutter = ScriptSandbox::of(L).options().bone_cutter;
  auto* handle = static_cast<ModelHandle*>(lua_newuserdatauv(L, sizeof(ModelHandle), 0));
  new (handle) ModelHandle(std::make_shared<ScriptModel>(
      std::move(model), std::move(folder), std::move(source), std::move(bone_cutter)));
  luaL_setmetatable(L, kModelType);
}

inline void push_muscle(lua_State* L, const ModelHandle& model, const std::string& name) {
  auto* handle = static_cast<MuscleHandle*>(lua_newuserdatauv(L, sizeof(MuscleHandle), 0));
  new (handle) MuscleHandle{model, name};
  luaL_setmetatable(L, kMuscleType);
}

template <class T>
int destroy(lua_State* L) {
  static_cast<T*>(lua_touserdata(L, 1))->~T();
  return 0;
}

inline std::vector<std::string> string_list(lua_State* L, int index, const char* what) {
  luaL_checktype(L, index, LUA_TTABLE);
  std::vector<std::string> items;
  const lua_Integer n = luaL_len(L, index);
  for (lua_Integer i = 1; i <= n; ++i) {
    lua_geti(L, index, i);
    if (lua_type(L, -1) != LUA_TSTRING) {
      luaL_error(L, "%s[%d] must be a name (a string)", what, static_cast<int>(i));
    }
    items.emplace_back(lua_tostring(L, -1));
    lua_pop(L, 1);
  }
  return items;
}

// A table of 3 numbers {x, y, z} at `index`, or a Lua error naming `what`.
inline Eigen::Vector3d vector3(lua_State* L, int index, const char* what) {
  index = lua_absindex(L, index);
  if (!lua_istable(L, index) || luaL_len(L, index) != 3) {
    luaL_error(L, "%s must be a table of 3 numbers {x, y, z}", what);
  }
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    lua_geti(L, index, i + 1);
    if (!lua_isnumber(L, -1)) luaL_error(L, "%s must be a table of 3 numbers {x, y, z}", what);
    v[i] = lua_tonumber(L, -1);
    lua_pop(L, 1);
  }
  return v;
}

// The functions each file registers (LuaApi.cpp builds the tables).
int write_csv(lua_State* L);
int write_json(lua_State* L);
int model_lengthen_tendon(lua_State* L);
int model_shorten_tendon(lua_State* L);
int model_lengthen_tendon_percent(lua_State* L);
int model_shorten_tendon_percent(lua_State* L);
int model_change_fiber_length(lua_State* L);
int model_change_fiber_length_percent(lua_State* L);
int model_tenotomy(lua_State* L);
int model_reverse_tenotomy(lua_State* L);
int model_add_point(lua_State* L);
int model_move_point(lua_State* L);
int model_delete_point(lua_State* L);
int model_set_point_segment(lua_State* L);
int model_set_point_range(lua_State* L);
int model_clear_point_range(lua_State* L);
int model_transfer(lua_State* L);
int model_restore_muscle(lua_State* L);
int model_move_function_point(lua_State* L);
int model_add_function_point(lua_State* L);
int model_delete_function_point(lua_State* L);
int model_set_joint_constant(lua_State* L);
int model_set_joint_axis(lua_State* L);
int model_set_coordinate(lua_State* L);
int model_remove_muscle(lua_State* L);
int model_restore_joint(lua_State* L);
int model_osteotomy(lua_State* L);
int model_attach_point_to_bone(lua_State* L);
int model_undo(lua_State* L);
int model_redo(lua_State* L);
int model_procedure(lua_State* L);
int model_save_procedure(lua_State* L);

}  // namespace reconsim::lua
