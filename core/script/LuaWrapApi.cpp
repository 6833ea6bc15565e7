// Wraps as scripts see and edit them: the model's wrap objects, each muscle's list
// of wraps, the wraps its path touches at the pose, and the edits of both, each an
// operation of the model's SurgerySession (undoable, in the procedure).
#include <optional>
#include <string>
#include <vector>

#include "reconsim/model/NameSuggestion.h"
#include "reconsim/model/WrapPath.h"
#include "reconsim/script/LuaBinding.h"

namespace reconsim::lua {

namespace {

void push_vector(lua_State* L, const Eigen::Vector3d& v) {
  lua_createtable(L, 3, 0);
  for (int i = 0; i < 3; ++i) {
    lua_pushnumber(L, v[i]);
    lua_rawseti(L, -2, i + 1);
  }
}

void set_string(lua_State* L, const char* key, const std::string& value) {
  lua_pushstring(L, value.c_str());
  lua_setfield(L, -2, key);
}

void set_number(lua_State* L, const char* key, double value) {
  lua_pushnumber(L, value);
  lua_setfield(L, -2, key);
}

// table[key] as a number, nothing when absent, a Lua error for another type.
std::optional<double> optional_number(lua_State* L, int table, const char* key,
                                      const char* function) {
  const int type = lua_getfield(L, table, key);
  std::optional<double> value;
  if (type == LUA_TNUMBER) {
    value = lua_tonumber(L, -1);
  } else if (type != LUA_TNIL) {
    luaL_error(L, "%s: %s must be a number (metres), not a %s", function, key,
               lua_typename(L, type));
  }
  lua_pop(L, 1);
  return value;
}

std::optional<Eigen::Vector3d> optional_vector(lua_State* L, int table, const char* key) {
  std::optional<Eigen::Vector3d> value;
  if (lua_getfield(L, table, key) != LUA_TNIL) value = vector3(L, -1, key);
  lua_pop(L, 1);
  return value;
}

const WrapObject& wrap_object(const Model& model, const std::string& name) {
  const int w = model.find_wrap_object(name);
  if (w < 0) {
    std::vector<std::string> names;
    for (const WrapObject& o : model.wrap_objects) names.push_back(o.name);
    std::string message = unknown_name_message("wrap object", name, names);
    if (names.empty()) message += " (the model has no wrap objects)";
    throw std::runtime_error(message);
  }
  return model.wrap_objects[w];
}

std::string object_name(const Model& model, int object) {
  return object >= 0 && object < static_cast<int>(model.wrap_objects.size())
             ? model.wrap_objects[object].name
             : "";
}

}  // namespace

// ---- reading ---------------------------------------------------------------------

int model_wrap_objects(lua_State* L) {
  const Model& model = check_model(L, 1)->model();
  lua_createtable(L, static_cast<int>(model.wrap_objects.size()), 0);
  for (std::size_t i = 0; i < model.wrap_objects.size(); ++i) {
    lua_pushstring(L, model.wrap_objects[i].name.c_str());
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
  return 1;
}

// {name =, shape =, segment =, translation = {x, y, z}, rotation = {a, b, c} (degrees),
//  quadrant =, active =, method =, and the shape's sizes}
int model_wrap_object(lua_State* L) {
  const Model& model = check_model(L, 1)->model();
  const WrapObject& o = wrap_object(model, luaL_checkstring(L, 2));
  lua_createtable(L, 0, 12);
  set_string(L, "name", o.name);
  set_string(L, "shape", to_string(o.shape));
  set_string(L, "segment",
             o.segment >= 0 && o.segment < static_cast<int>(model.segments.size())
                 ? model.segments[o.segment].name
                 : "");
  push_vector(L, o.translation);
  lua_setfield(L, -2, "translation");
  push_vector(L, o.xyz_body_rotation * radians_to_degrees(1.0));
  lua_setfield(L, -2, "rotation");
  set_string(L, "quadrant", to_string(o.quadrant));
  lua_pushboolean(L, o.active);
  lua_setfield(L, -2, "active");
  set_string(L, "method", to_string(o.method));
  switch (o.shape) {
    case WrapShape::Sphere: set_number(L, "radius", o.radius); break;
    case WrapShape::Cylinder:
      set_number(L, "radius", o.radius);
      set_number(L, "length", o.length);
      break;
    case WrapShape::Ellipsoid:
      push_vector(L, o.dimensions);
      lua_setfield(L, -2, "dimensions");
      break;
    case WrapShape::Torus:
      set_number(L, "inner_radius", o.inner_radius);
      set_number(L, "outer_radius", o.outer_radius);
      break;
  }
  return 1;
}

// The muscle's wraps in order: {object =, shape =, method =, range = {first, last}}.
int muscle_wraps(lua_State* L) {
  MuscleHandle& h = check_muscle(L, 1);
  const Model& model = h.model->model();
  const Muscle& muscle = model.muscles[muscle_index(h)];
  lua_createtable(L, static_cast<int>(muscle.wraps.size()), 0);
  for (std::size_t w = 0; w < muscle.wraps.size(); ++w) {
    const MuscleWrap& wrap = muscle.wraps[w];
    lua_createtable(L, 0, 4);
    set_string(L, "object", object_name(model, wrap.object));
    set_string(L, "shape", to_string(model.wrap_objects.at(wrap.object).shape));
    set_string(L, "method", to_string(wrap.method));
    lua_createtable(L, 2, 0);
    lua_pushinteger(L, wrap.first < 1 ? -1 : wrap.first);
    lua_rawseti(L, -2, 1);
    lua_pushinteger(L, wrap.last < 1 ? -1 : wrap.last);
    lua_rawseti(L, -2, 2);
    lua_setfield(L, -2, "range");
    lua_rawseti(L, -2, static_cast<lua_Integer>(w + 1));
  }
  return 1;
}

// The wraps the path touches at the current pose, in path order:
// {object =, after_point = (1-based), r1 = {x, y, z}, r2 = {x, y, z}, arc =}, the
// points in the root segment's frame (metres).
int muscle_active_wraps(lua_State* L) {
  MuscleHandle& h = check_muscle(L, 1);
  const int m = muscle_index(h);
  const Model& model = h.model->model();
  const std::vector<WrapContact> contacts = wrap_contacts(model, m, h.model->evaluated_state());
  lua_createtable(L, static_cast<int>(contacts.size()), 0);
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const WrapContact& c = contacts[i];
    lua_createtable(L, 0, 5);
    set_string(L, "object", object_name(model, c.object));
    lua_pushinteger(L, c.after_point + 1);
    lua_setfield(L, -2, "after_point");
    push_vector(L, c.r1);
    lua_setfield(L, -2, "r1");
    push_vector(L, c.r2);
    lua_setfield(L, -2, "r2");
    set_number(L, "arc", c.arc);
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
  return 1;
}

// ---- editing ---------------------------------------------------------------------

// m:add_wrap(muscle, {object =, method =, range = {first, last}, position =})
int model_add_wrap(lua_State* L) {
  check_lua_table_keys(L, 3, "Model:add_wrap");
  ScriptModel& m = *check_model(L, 1);
  AddMuscleWrap op;
  op.muscle = luaL_checkstring(L, 2);
  if (lua_getfield(L, 3, "object") != LUA_TSTRING) {
    luaL_error(L, "add_wrap needs object = NAME (a wrap object of the model)");
  }
  op.object = lua_tostring(L, -1);
  lua_pop(L, 1);
  const Model& model = m.model();
  const int object = model.find_wrap_object(op.object);
  if (object >= 0) op.method = model.wrap_objects[object].method;  // else validation says so
  const int method = lua_getfield(L, 3, "method");
  if (method != LUA_TNIL) {
    const std::string text = method == LUA_TSTRING ? lua_tostring(L, -1) : "";
    if (!parse_wrap_method(text, op.method)) {
      luaL_error(L, "add_wrap: method must be \"hybrid\", \"midpoint\" or \"axial\"");
    }
  }
  lua_pop(L, 1);
  const int range = lua_getfield(L, 3, "range");
  if (range != LUA_TNIL) {
    if (range != LUA_TTABLE || luaL_len(L, -1) != 2) {
      luaL_error(L, "add_wrap: range must be {first, last} (1-based points; -1: the end)");
    }
    for (int i = 1; i <= 2; ++i) {
      lua_geti(L, -1, i);
      if (!lua_isinteger(L, -1)) {
        luaL_error(L, "add_wrap: range must be {first, last} (1-based points; -1: the end)");
      }
      (i == 1 ? op.first : op.last) = static_cast<int>(lua_tointeger(L, -1));
      lua_pop(L, 1);
    }
  }
  lua_pop(L, 1);
  const int m_index = model.find_muscle(op.muscle);
  op.index = m_index >= 0 ? static_cast<int>(model.muscles[m_index].wraps.size()) : 0;
  const int position = lua_getfield(L, 3, "position");
  if (position != LUA_TNIL) {
    if (!lua_isinteger(L, -1)) luaL_error(L, "add_wrap: position must be an integer (1-based)");
    op.index = static_cast<int>(lua_tointeger(L, -1)) - 1;
  }
  lua_pop(L, 1);
  m.apply(op);
  return 0;
}

int model_remove_wrap(lua_State* L) {
  check_model(L, 1)->apply(RemoveMuscleWrap{luaL_checkstring(L, 2), luaL_checkstring(L, 3)});
  return 0;
}

// m:set_wrap_size(object, {radius =, length =, dimensions = {a, b, c}, inner_radius =,
//   outer_radius =})
int model_set_wrap_size(lua_State* L) {
  check_lua_table_keys(L, 3, "Model:set_wrap_size");
  SetWrapSize op;
  op.object = luaL_checkstring(L, 2);
  op.radius = optional_number(L, 3, "radius", "set_wrap_size");
  op.length = optional_number(L, 3, "length", "set_wrap_size");
  op.dimensions = optional_vector(L, 3, "dimensions");
  op.inner_radius = optional_number(L, 3, "inner_radius", "set_wrap_size");
  op.outer_radius = optional_number(L, 3, "outer_radius", "set_wrap_size");
  check_model(L, 1)->apply(op);
  return 0;
}

// m:set_wrap_placement(object, {segment =, translation = {x, y, z}, rotation = {a, b, c}})
int model_set_wrap_placement(lua_State* L) {
  check_lua_table_keys(L, 3, "Model:set_wrap_placement");
  SetWrapPlacement op;
  op.object = luaL_checkstring(L, 2);
  const int segment = lua_getfield(L, 3, "segment");
  if (segment == LUA_TSTRING) {
    op.segment = lua_tostring(L, -1);
  } else if (segment != LUA_TNIL) {
    luaL_error(L, "set_wrap_placement: segment must be a segment's name");
  }
  lua_pop(L, 1);
  op.translation = optional_vector(L, 3, "translation");
  if (const std::optional<Eigen::Vector3d> degrees = optional_vector(L, 3, "rotation")) {
    op.rotation = Eigen::Vector3d(degrees_to_radians((*degrees)[0]),
                                  degrees_to_radians((*degrees)[1]),
                                  degrees_to_radians((*degrees)[2]));
  }
  check_model(L, 1)->apply(op);
  return 0;
}

int model_set_wrap_quadrant(lua_State* L) {
  check_model(L, 1)->apply(SetWrapQuadrant{luaL_checkstring(L, 2), luaL_checkstring(L, 3)});
  return 0;
}

int model_set_wrap_active(lua_State* L) {
  const std::string object = luaL_checkstring(L, 2);
  luaL_checktype(L, 3, LUA_TBOOLEAN);
  check_model(L, 1)->apply(SetWrapActive{object, lua_toboolean(L, 3) != 0});
  return 0;
}

}  // namespace reconsim::lua
