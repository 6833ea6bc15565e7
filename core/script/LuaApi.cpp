#include "script/LuaApi.h"

#include <lauxlib.h>
#include <lua.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "io/ModelReader.h"
#include "io/ModelWriter.h"
#include "io/NumberFormat.h"
#include "model/Evaluation.h"
#include "model/Sweep.h"
#include "model/Units.h"
#include "script/ScriptRunner.h"
#include "surgery/SurgerySession.h"

namespace reconsim {

namespace {

const char* const kModelType = "reconsim.Model";
const char* const kMuscleType = "reconsim.Muscle";

// A model as scripts hold it: the description and a pose, evaluated when asked.
// Edits go through a SurgerySession, so they can be undone and written out as a
// procedure that replays them.
struct ScriptModel {
  SurgerySession session;
  State state;
  bool evaluated = false;

  explicit ScriptModel(Model m) : session(std::move(m)), state(session.model()) {}
  const Model& model() const { return session.model(); }
  State& evaluated_state() {
    if (!evaluated) {
      evaluate_pose(model(), state);
      evaluated = true;
    }
    return state;
  }
  void changed() { evaluated = false; }
  void apply(const Operation& op) {
    session.apply(op);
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

// C++ exceptions become Lua errors carrying their message. Lua's own errors (a
// failed luaL_check...) pass through untouched.
template <int (*Function)(lua_State*)>
int protect(lua_State* L) {
  std::string message;
  try {
    return Function(L);
  } catch (const std::exception& error) {
    message = error.what();
  }
  return luaL_error(L, "%s", message.c_str());
}

ModelHandle& check_model(lua_State* L, int index) {
  return *static_cast<ModelHandle*>(luaL_checkudata(L, index, kModelType));
}

int muscle_index(const MuscleHandle& h) {
  const int m = h.model->model().find_muscle(h.name);
  if (m < 0) throw std::runtime_error("expired muscle: " + h.name + " is no longer in the model");
  return m;
}

MuscleHandle& check_muscle(lua_State* L, int index) {
  return *static_cast<MuscleHandle*>(luaL_checkudata(L, index, kMuscleType));
}

int coordinate_index(const Model& model, const std::string& name) {
  const int c = model.find_coordinate(name);
  if (c < 0) throw std::runtime_error("unknown coordinate '" + name + "'");
  return c;
}

int muscle_by_name(const Model& model, const std::string& name) {
  const int m = model.find_muscle(name);
  if (m < 0) throw std::runtime_error("unknown muscle '" + name + "'");
  return m;
}

// Degrees as the script wrote them: the shortest decimal that converts to the same
// radians, so that m:get() after m:set(-30) gives -30, not -29.999999999999996.
double to_user(const Coordinate& c, double si) {
  if (c.kind != CoordinateKind::Rotational) return si;
  return std::stod(format_scaled(si, radians_to_degrees(1.0)));
}
double from_user(const Coordinate& c, double value) {
  return c.kind == CoordinateKind::Rotational ? degrees_to_radians(value) : value;
}

void push_model(lua_State* L, Model model) {
  auto* handle = static_cast<ModelHandle*>(lua_newuserdatauv(L, sizeof(ModelHandle), 0));
  new (handle) ModelHandle(std::make_shared<ScriptModel>(std::move(model)));
  luaL_setmetatable(L, kModelType);
}

void push_muscle(lua_State* L, const ModelHandle& model, const std::string& name) {
  auto* handle = static_cast<MuscleHandle*>(lua_newuserdatauv(L, sizeof(MuscleHandle), 0));
  new (handle) MuscleHandle{model, name};
  luaL_setmetatable(L, kMuscleType);
}

template <class T>
int destroy(lua_State* L) {
  static_cast<T*>(lua_touserdata(L, 1))->~T();
  return 0;
}

std::vector<std::string> string_list(lua_State* L, int index, const char* what) {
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

// ---- reconsim.* -------------------------------------------------------------

int load_default(lua_State* L) {
  const std::string path = ScriptSandbox::of(L).options().default_model;
  push_model(L, load_model(path).model);
  return 1;
}

int load(lua_State* L) {
  const ScriptSandbox& sandbox = ScriptSandbox::of(L);
  const std::string joints = sandbox.readable(luaL_checkstring(L, 1));
  const std::string muscles = lua_isnoneornil(L, 2) ? "" : sandbox.readable(luaL_checkstring(L, 2));
  push_model(L, load_model(joints, muscles).model);
  return 1;
}

// A result table as CSV: its `x` column, then `y`, then each of `curves`.
int write_csv(lua_State* L) {
  const std::string path = ScriptSandbox::of(L).writable(luaL_checkstring(L, 1));
  luaL_checktype(L, 2, LUA_TTABLE);
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  auto read_column = [&](const char* name) {
    std::vector<double> values;
    const lua_Integer n = luaL_len(L, -1);
    for (lua_Integer i = 1; i <= n; ++i) {
      lua_geti(L, -1, i);
      values.push_back(luaL_checknumber(L, -1));
      lua_pop(L, 1);
    }
    names.emplace_back(name);
    columns.push_back(std::move(values));
  };
  for (const char* key : {"x", "y"}) {
    if (lua_getfield(L, 2, key) == LUA_TTABLE) read_column(key);
    lua_pop(L, 1);
  }
  if (lua_getfield(L, 2, "curves") == LUA_TTABLE) {
    // Curves in name order, so that the file is the same every run.
    std::vector<std::string> keys;
    lua_pushnil(L);
    while (lua_next(L, -2)) {
      lua_pop(L, 1);
      if (lua_type(L, -1) == LUA_TSTRING) keys.emplace_back(lua_tostring(L, -1));
    }
    std::sort(keys.begin(), keys.end());
    for (const std::string& key : keys) {
      lua_getfield(L, -1, key.c_str());
      read_column(key.c_str());
      lua_pop(L, 1);
    }
  }
  lua_pop(L, 1);
  if (columns.empty()) throw std::runtime_error("write_csv needs a table with x, y or curves");
  std::ostringstream out;
  for (std::size_t c = 0; c < names.size(); ++c) out << (c ? "," : "") << names[c];
  out << "\n";
  std::size_t rows = 0;
  for (const auto& column : columns) rows = std::max(rows, column.size());
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      out << (c ? "," : "") << (r < columns[c].size() ? format_number(columns[c][r]) : "");
    }
    out << "\n";
  }
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  write_file_atomically(path, out.str());
  return 0;
}

// Any table of numbers, strings, booleans and tables as JSON, keys sorted.
void write_json_value(lua_State* L, int index, std::ostream& out, int depth) {
  if (depth > 64) luaL_error(L, "write_json: tables nested too deeply (or a cycle)");
  index = lua_absindex(L, index);
  switch (lua_type(L, index)) {
    case LUA_TNUMBER: out << format_number(lua_tonumber(L, index)); return;
    case LUA_TBOOLEAN: out << (lua_toboolean(L, index) ? "true" : "false"); return;
    case LUA_TSTRING: {
      out << '"';
      for (const char c : std::string(lua_tostring(L, index))) {
        if (c == '"' || c == '\\') out << '\\' << c;
        else if (c == '\n') out << "\\n";
        else if (static_cast<unsigned char>(c) < 0x20) out << "\\u00" << "0123456789abcdef"[c >> 4] << "0123456789abcdef"[c & 15];
        else out << c;
      }
      out << '"';
      return;
    }
    case LUA_TTABLE: {
      const lua_Integer n = luaL_len(L, index);
      std::vector<std::string> keys;
      lua_pushnil(L);
      while (lua_next(L, index)) {
        lua_pop(L, 1);
        if (lua_type(L, -1) == LUA_TSTRING) keys.emplace_back(lua_tostring(L, -1));
      }
      if (keys.empty()) {  // an array (or empty)
        out << "[";
        for (lua_Integer i = 1; i <= n; ++i) {
          lua_geti(L, index, i);
          if (i > 1) out << ",";
          write_json_value(L, -1, out, depth + 1);
          lua_pop(L, 1);
        }
        out << "]";
        return;
      }
      std::sort(keys.begin(), keys.end());
      out << "{";
      for (std::size_t k = 0; k < keys.size(); ++k) {
        lua_getfield(L, index, keys[k].c_str());
        lua_pushstring(L, keys[k].c_str());
        out << (k ? "," : "");
        write_json_value(L, -1, out, depth + 1);
        out << ":";
        lua_pop(L, 1);
        write_json_value(L, -1, out, depth + 1);
        lua_pop(L, 1);
      }
      out << "}";
      return;
    }
    case LUA_TNIL: out << "null"; return;
    default: luaL_error(L, "write_json: cannot write a %s", luaL_typename(L, index));
  }
}

int write_json(lua_State* L) {
  const std::string path = ScriptSandbox::of(L).writable(luaL_checkstring(L, 1));
  luaL_checkany(L, 2);
  std::ostringstream out;
  write_json_value(L, 2, out, 0);
  out << "\n";
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  write_file_atomically(path, out.str());
  return 0;
}

// ---- Model ------------------------------------------------------------------

void set_coordinate(ScriptModel& m, const std::string& name, double value) {
  const int c = coordinate_index(m.model(), name);
  const Coordinate& coordinate = m.model().coordinates[c];
  const double si = from_user(coordinate, value);
  if (coordinate.clamped &&
      (si < coordinate.range_min - 1e-12 || si > coordinate.range_max + 1e-12)) {
    std::ostringstream message;
    message << name << " = " << value << " is outside its range ["
            << to_user(coordinate, coordinate.range_min) << ", "
            << to_user(coordinate, coordinate.range_max) << "]";
    throw std::runtime_error(message.str());
  }
  m.state.q[c] = si;
  m.changed();
}

int model_set(lua_State* L) {
  ScriptModel& m = *check_model(L, 1);
  if (lua_istable(L, 2)) {
    // Names in sorted order, so that a failing entry is the same every run.
    std::vector<std::pair<std::string, double>> entries;
    lua_pushnil(L);
    while (lua_next(L, 2)) {
      if (lua_type(L, -2) != LUA_TSTRING) luaL_error(L, "set{...} takes name = value pairs");
      entries.emplace_back(lua_tostring(L, -2), luaL_checknumber(L, -1));
      lua_pop(L, 1);
    }
    std::sort(entries.begin(), entries.end());
    for (const auto& [name, value] : entries) set_coordinate(m, name, value);
    return 0;
  }
  set_coordinate(m, luaL_checkstring(L, 2), luaL_checknumber(L, 3));
  return 0;
}

int model_get(lua_State* L) {
  ScriptModel& m = *check_model(L, 1);
  const int c = coordinate_index(m.model(), luaL_checkstring(L, 2));
  lua_pushnumber(L, to_user(m.model().coordinates[c], m.state.q[c]));
  return 1;
}

int model_muscle(lua_State* L) {
  ModelHandle& m = check_model(L, 1);
  const std::string name = luaL_checkstring(L, 2);
  muscle_by_name(m->model(), name);
  push_muscle(L, m, name);
  return 1;
}

template <class Names>
void push_names(lua_State* L, const Names& names) {
  lua_createtable(L, static_cast<int>(names.size()), 0);
  for (std::size_t i = 0; i < names.size(); ++i) {
    lua_pushstring(L, names[i].c_str());
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
}

int model_muscles(lua_State* L) {
  const Model& model = check_model(L, 1)->model();
  std::vector<std::string> names;
  for (const Muscle& muscle : model.muscles) names.push_back(muscle.name);
  push_names(L, names);
  return 1;
}

int model_groups(lua_State* L) {
  const Model& model = check_model(L, 1)->model();
  std::vector<std::string> names;
  for (const MuscleGroup& g : model.groups) names.push_back(g.name);
  push_names(L, names);
  return 1;
}

int model_group(lua_State* L) {
  const Model& model = check_model(L, 1)->model();
  const std::string name = luaL_checkstring(L, 2);
  const int g = model.find_group(name);
  if (g < 0) throw std::runtime_error("unknown muscle group '" + name + "'");
  std::vector<std::string> names;
  for (int m : model.groups[g].muscles) names.push_back(model.muscles[m].name);
  push_names(L, names);
  return 1;
}

int model_coordinates(lua_State* L) {
  const Model& model = check_model(L, 1)->model();
  std::vector<std::string> names;
  for (const Coordinate& c : model.coordinates) names.push_back(c.name);
  push_names(L, names);
  return 1;
}

// The muscles a script names: a group (counted in its direction for moments), or a
// list of muscle names.
struct Selection {
  std::vector<int> muscles;
  int direction = 0;
};

Selection select_muscles(lua_State* L, const Model& model, int index) {
  Selection s;
  if (lua_type(L, index) == LUA_TSTRING) {
    const std::string name = lua_tostring(L, index);
    const int g = model.find_group(name);
    if (g < 0) throw std::runtime_error("unknown muscle group '" + name + "'");
    s.muscles = model.groups[g].muscles;
    int coordinate = -1;
    group_direction(model, name, coordinate, s.direction);
    return s;
  }
  for (const std::string& name : string_list(L, index, "muscles")) {
    s.muscles.push_back(muscle_by_name(model, name));
  }
  if (s.muscles.empty()) throw std::runtime_error("no muscles named");
  return s;
}

int model_moment(lua_State* L) {
  ScriptModel& m = *check_model(L, 1);
  const int c = coordinate_index(m.model(), luaL_checkstring(L, 2));
  const Selection s = select_muscles(L, m.model(), 3);
  lua_pushnumber(L, total_moment(m.evaluated_state(), s.muscles, c,
                                 ForcePart::ActivePlusPassive, s.direction));
  return 1;
}

double number_field(lua_State* L, int table, const char* key) {
  if (lua_getfield(L, table, key) != LUA_TNUMBER) {
    luaL_error(L, "sweep{...} needs a number '%s'", key);
  }
  const double value = lua_tonumber(L, -1);
  lua_pop(L, 1);
  return value;
}

int model_sweep(lua_State* L) {
  ScriptModel& m = *check_model(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  if (lua_getfield(L, 2, "coord") != LUA_TSTRING) luaL_error(L, "sweep{...} needs coord = NAME");
  const int c = coordinate_index(m.model(), lua_tostring(L, -1));
  lua_pop(L, 1);
  const Coordinate& swept = m.model().coordinates[c];
  SweepRequest request;
  request.coordinate = c;
  request.from = from_user(swept, number_field(L, 2, "from"));
  request.to = from_user(swept, number_field(L, 2, "to"));
  request.step = from_user(swept, number_field(L, 2, "step"));
  std::string quantity = "moment";
  if (lua_getfield(L, 2, "quantity") == LUA_TSTRING) quantity = lua_tostring(L, -1);
  lua_pop(L, 1);
  const auto q = parse_quantity(quantity);
  if (!q) throw std::runtime_error("unknown quantity '" + quantity + "'");
  request.quantity = *q;
  if (lua_getfield(L, 2, "moment_coord") == LUA_TSTRING) {
    request.moment_coordinate = coordinate_index(m.model(), lua_tostring(L, -1));
  }
  lua_pop(L, 1);
  Selection s;
  if (lua_getfield(L, 2, "group") == LUA_TSTRING) {
    s = select_muscles(L, m.model(), lua_gettop(L));
  } else if (lua_getfield(L, 2, "muscles") == LUA_TTABLE) {
    s = select_muscles(L, m.model(), lua_gettop(L));
  } else {
    luaL_error(L, "sweep{...} needs muscles = {...} or group = NAME");
  }
  request.muscles = s.muscles;
  request.direction = s.direction;
  const SweepResult each = sweep(m.model(), m.state, request);
  request.sum = true;
  const SweepResult summed = sweep(m.model(), m.state, request);

  lua_createtable(L, 0, 3);
  // x in the script's own units, counted from `from` by `step` as the script wrote
  // them (converting the radians back would print -29.999999999999996).
  const double from_value = number_field(L, 2, "from");
  const double step_value = number_field(L, 2, "step");
  const double to_value = number_field(L, 2, "to");
  lua_createtable(L, static_cast<int>(each.x.size()), 0);
  for (std::size_t i = 0; i < each.x.size(); ++i) {
    const double x = i + 1 == each.x.size() ? to_value : from_value + i * step_value;
    lua_pushnumber(L, std::min(x, to_value));
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
  lua_setfield(L, -2, "x");
  lua_createtable(L, static_cast<int>(summed.x.size()), 0);
  for (std::size_t i = 0; i < summed.x.size(); ++i) {
    lua_pushnumber(L, summed.curves[0][i]);
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
  lua_setfield(L, -2, "y");
  lua_createtable(L, 0, static_cast<int>(request.muscles.size()));
  for (std::size_t k = 0; k < request.muscles.size(); ++k) {
    lua_createtable(L, static_cast<int>(each.x.size()), 0);
    for (std::size_t i = 0; i < each.x.size(); ++i) {
      lua_pushnumber(L, each.curves[k][i]);
      lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
    }
    lua_setfield(L, -2, m.model().muscles[request.muscles[k]].name.c_str());
  }
  lua_setfield(L, -2, "curves");
  return 1;
}

int model_save(lua_State* L) {
  ScriptModel& m = *check_model(L, 1);
  const std::string folder = ScriptSandbox::of(L).writable(luaL_checkstring(L, 2));
  const std::string name = luaL_optstring(L, 3, "model");
  save_model(m.model(), folder, name, /*overwrite=*/true);
  return 0;
}

int model_tostring(lua_State* L) {
  const Model& model = check_model(L, 1)->model();
  lua_pushfstring(L, "reconsim.Model(%s: %d muscles)",
                  model.name.empty() ? "unnamed" : model.name.c_str(),
                  static_cast<int>(model.muscles.size()));
  return 1;
}


// ---- surgery: each edit is an operation of the session -----------------------

Eigen::Vector3d vector3(lua_State* L, int index, const char* what) {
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

// A 1-based point or knot index from Lua, 0-based for C++.
int index_argument(lua_State* L, int arg) {
  return static_cast<int>(luaL_checkinteger(L, arg)) - 1;
}

template <class Op>
int apply_and_return(lua_State* L, const Op& op) {
  check_model(L, 1)->apply(op);
  return 0;
}

int change_tendon(lua_State* L, double sign, LengthUnit unit) {
  return apply_and_return(
      L, ChangeTendonLength{luaL_checkstring(L, 2), sign * luaL_checknumber(L, 3), unit});
}
int model_lengthen_tendon(lua_State* L) { return change_tendon(L, +1, LengthUnit::Metres); }
int model_shorten_tendon(lua_State* L) { return change_tendon(L, -1, LengthUnit::Metres); }
int model_lengthen_tendon_percent(lua_State* L) { return change_tendon(L, +1, LengthUnit::Percent); }
int model_shorten_tendon_percent(lua_State* L) { return change_tendon(L, -1, LengthUnit::Percent); }
int model_change_fiber_length(lua_State* L) {
  return apply_and_return(
      L, ChangeFiberLength{luaL_checkstring(L, 2), luaL_checknumber(L, 3), LengthUnit::Metres});
}
int model_change_fiber_length_percent(lua_State* L) {
  return apply_and_return(
      L, ChangeFiberLength{luaL_checkstring(L, 2), luaL_checknumber(L, 3), LengthUnit::Percent});
}
int model_tenotomy(lua_State* L) { return apply_and_return(L, Tenotomy{luaL_checkstring(L, 2), true}); }
int model_reverse_tenotomy(lua_State* L) {
  return apply_and_return(L, Tenotomy{luaL_checkstring(L, 2), false});
}

std::string string_field(lua_State* L, int table, const char* key, const char* what) {
  if (lua_getfield(L, table, key) != LUA_TSTRING) luaL_error(L, "%s needs %s = NAME", what, key);
  std::string value = lua_tostring(L, -1);
  lua_pop(L, 1);
  return value;
}

int model_add_point(lua_State* L) {
  luaL_checktype(L, 4, LUA_TTABLE);
  AddPathPoint op{luaL_checkstring(L, 2), index_argument(L, 3),
                  string_field(L, 4, "segment", "add_point"), {}};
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
  return apply_and_return(L, SetPointSegment{luaL_checkstring(L, 2), index_argument(L, 3),
                                             luaL_checkstring(L, 4)});
}
int model_set_point_range(lua_State* L) {
  ScriptModel& m = *check_model(L, 1);
  const std::string coordinate = luaL_checkstring(L, 4);
  const Coordinate& c = m.model().coordinates[coordinate_index(m.model(), coordinate)];
  return apply_and_return(
      L, SetPointRange{luaL_checkstring(L, 2), index_argument(L, 3), coordinate,
                       from_user(c, luaL_checknumber(L, 5)), from_user(c, luaL_checknumber(L, 6))});
}
int model_clear_point_range(lua_State* L) {
  return apply_and_return(L, ClearPointRange{luaL_checkstring(L, 2), index_argument(L, 3),
                                             luaL_optstring(L, 4, "")});
}

// m:transfer("TIBPOST", {segment = "calcn", point = {x, y, z}}) moves the insertion;
// {segment =, points = {3, 4}, positions = {{...}, {...}}} moves the listed points.
int model_transfer(lua_State* L) {
  luaL_checktype(L, 3, LUA_TTABLE);
  TendonTransfer op{luaL_checkstring(L, 2), string_field(L, 3, "segment", "transfer"), {}, {}};
  if (lua_getfield(L, 3, "point") == LUA_TTABLE) {
    op.positions.push_back(vector3(L, -1, "point"));
    lua_pop(L, 1);
  } else {
    lua_pop(L, 1);
    if (lua_getfield(L, 3, "points") != LUA_TTABLE || lua_getfield(L, 3, "positions") != LUA_TTABLE) {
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

int dof_argument(lua_State* L, int arg) {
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

int model_undo(lua_State* L) {
  ScriptModel& m = *check_model(L, 1);
  if (!m.session.can_undo()) throw std::runtime_error("nothing to undo");
  m.session.undo();
  m.changed();
  return 0;
}
int model_redo(lua_State* L) {
  ScriptModel& m = *check_model(L, 1);
  if (!m.session.can_redo()) throw std::runtime_error("nothing to redo");
  m.session.redo();
  m.changed();
  return 0;
}
int model_procedure(lua_State* L) {
  const std::string text = check_model(L, 1)->session.procedure();
  lua_pushlstring(L, text.data(), text.size());
  return 1;
}
int model_save_procedure(lua_State* L) {
  const std::string path = ScriptSandbox::of(L).writable(luaL_checkstring(L, 2));
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  write_file_atomically(path, check_model(L, 1)->session.procedure());
  return 0;
}

// ---- Muscle -------------------------------------------------------------------

const MuscleTendonEquilibrium& equilibrium(const MuscleHandle& h) {
  return h.model->evaluated_state().muscles[muscle_index(h)];
}

int muscle_length(lua_State* L) {
  lua_pushnumber(L, equilibrium(check_muscle(L, 1)).muscle_tendon_length);
  return 1;
}
int muscle_fiber_length(lua_State* L) {
  lua_pushnumber(L, equilibrium(check_muscle(L, 1)).fiber_length);
  return 1;
}
int muscle_force(lua_State* L) {
  lua_pushnumber(L, equilibrium(check_muscle(L, 1)).tendon_force);
  return 1;
}
int muscle_active_force(lua_State* L) {
  lua_pushnumber(L, equilibrium(check_muscle(L, 1)).active_tendon_force());
  return 1;
}
int muscle_passive_force(lua_State* L) {
  lua_pushnumber(L, equilibrium(check_muscle(L, 1)).passive_tendon_force());
  return 1;
}
int muscle_moment_arm(lua_State* L) {
  MuscleHandle& h = check_muscle(L, 1);
  const int m = muscle_index(h);
  const int c = coordinate_index(h.model->model(), luaL_checkstring(L, 2));
  lua_pushnumber(L, h.model->evaluated_state().moment_arm(m, c));
  return 1;
}
int muscle_moment(lua_State* L) {
  MuscleHandle& h = check_muscle(L, 1);
  const int m = muscle_index(h);
  const int c = coordinate_index(h.model->model(), luaL_checkstring(L, 2));
  lua_pushnumber(L, reconsim::muscle_moment(h.model->evaluated_state(), m, c));
  return 1;
}

struct ParameterProperty {
  const char* name;
  MuscleParameter parameter;
  double per_si;  // user units per SI unit
};
const ParameterProperty kParameterProperties[] = {
    {"max_force", MuscleParameter::MaxForce, 1.0},
    {"optimal_fiber_length", MuscleParameter::OptimalFiberLength, 1.0},
    {"tendon_slack_length", MuscleParameter::TendonSlackLength, 1.0},
    {"pennation_angle", MuscleParameter::PennationAngle, radians_to_degrees(1.0)},
    {"activation", MuscleParameter::Activation, 1.0},
};

const ParameterProperty* find_property(const std::string& name) {
  for (const ParameterProperty& p : kParameterProperties) {
    if (name == p.name) return &p;
  }
  return nullptr;
}

int muscle_index_metamethod(lua_State* L) {
  MuscleHandle& h = check_muscle(L, 1);
  const std::string key = luaL_checkstring(L, 2);
  const int m = muscle_index(h);
  if (key == "name") {
    lua_pushstring(L, h.name.c_str());
    return 1;
  }
  if (const ParameterProperty* p = find_property(key)) {
    lua_pushnumber(L, h.model->model().parameter(m, p->parameter) * p->per_si);
    return 1;
  }
  luaL_getmetatable(L, kMuscleType);
  lua_getfield(L, -1, "methods");
  lua_getfield(L, -1, key.c_str());
  if (lua_isnil(L, -1)) luaL_error(L, "a muscle has no field or method '%s'", key.c_str());
  return 1;
}

void check_parameter(MuscleParameter p, double value) {
  auto fail = [&](const char* rule) {
    throw std::runtime_error(std::string(to_string(p)) + " must be " + rule + "; got " +
                             format_number(value));
  };
  switch (p) {
    case MuscleParameter::MaxForce: if (value < 0) fail("zero or more"); break;
    case MuscleParameter::OptimalFiberLength:
    case MuscleParameter::TendonSlackLength:
      if (!(value > 0)) fail("greater than zero (metres)");
      break;
    case MuscleParameter::PennationAngle:
      if (value < 0 || value >= 90) fail("at least 0 and below 90 degrees");
      break;
    case MuscleParameter::Activation: if (value < 0 || value > 1) fail("between 0 and 1"); break;
    default: break;
  }
}

int muscle_newindex_metamethod(lua_State* L) {
  MuscleHandle& h = check_muscle(L, 1);
  const std::string key = luaL_checkstring(L, 2);
  const int m = muscle_index(h);
  const ParameterProperty* p = find_property(key);
  if (!p) luaL_error(L, "a muscle's '%s' cannot be set", key.c_str());
  if (!lua_isnumber(L, 3)) luaL_error(L, "%s must be a number", key.c_str());
  const double value = lua_tonumber(L, 3);
  check_parameter(p->parameter, value);
  (void)m;
  h.model->apply(SetMuscleParameter{h.name, p->parameter,
                                    p->parameter == MuscleParameter::PennationAngle
                                        ? degrees_to_radians(value)
                                        : value});
  return 0;
}

int muscle_tostring(lua_State* L) {
  lua_pushfstring(L, "reconsim.Muscle(%s)", check_muscle(L, 1).name.c_str());
  return 1;
}

// ---- registration -----------------------------------------------------------

void new_type(lua_State* L, const char* name, const luaL_Reg* methods, int (*gc)(lua_State*),
              int (*tostring)(lua_State*)) {
  luaL_newmetatable(L, name);
  lua_pushcfunction(L, gc);
  lua_setfield(L, -2, "__gc");
  lua_pushcfunction(L, tostring);
  lua_setfield(L, -2, "__tostring");
  lua_pushliteral(L, "locked");  // getmetatable() gives this, setmetatable() fails
  lua_setfield(L, -2, "__metatable");
  lua_newtable(L);
  luaL_setfuncs(L, methods, 0);
  lua_setfield(L, -2, "methods");
}

// What scripts see: the module, the Model methods and the Muscle methods.
const luaL_Reg kModelMethods[] = {
    {"set", protect<model_set>},
    {"get", protect<model_get>},
    {"muscle", protect<model_muscle>},
    {"muscles", protect<model_muscles>},
    {"groups", protect<model_groups>},
    {"group", protect<model_group>},
    {"coordinates", protect<model_coordinates>},
    {"moment", protect<model_moment>},
    {"sweep", protect<model_sweep>},
    {"save", protect<model_save>},
    {"lengthen_tendon", protect<model_lengthen_tendon>},
    {"shorten_tendon", protect<model_shorten_tendon>},
    {"lengthen_tendon_percent", protect<model_lengthen_tendon_percent>},
    {"shorten_tendon_percent", protect<model_shorten_tendon_percent>},
    {"change_fiber_length", protect<model_change_fiber_length>},
    {"change_fiber_length_percent", protect<model_change_fiber_length_percent>},
    {"tenotomy", protect<model_tenotomy>},
    {"reverse_tenotomy", protect<model_reverse_tenotomy>},
    {"add_point", protect<model_add_point>},
    {"move_point", protect<model_move_point>},
    {"delete_point", protect<model_delete_point>},
    {"set_point_segment", protect<model_set_point_segment>},
    {"set_point_range", protect<model_set_point_range>},
    {"clear_point_range", protect<model_clear_point_range>},
    {"transfer", protect<model_transfer>},
    {"restore_muscle", protect<model_restore_muscle>},
    {"move_function_point", protect<model_move_function_point>},
    {"add_function_point", protect<model_add_function_point>},
    {"delete_function_point", protect<model_delete_function_point>},
    {"set_joint_constant", protect<model_set_joint_constant>},
    {"set_joint_axis", protect<model_set_joint_axis>},
    {"undo", protect<model_undo>},
    {"redo", protect<model_redo>},
    {"procedure", protect<model_procedure>},
    {"save_procedure", protect<model_save_procedure>},
    {nullptr, nullptr}};

const luaL_Reg kMuscleMethods[] = {
    {"length", protect<muscle_length>},
    {"fiber_length", protect<muscle_fiber_length>},
    {"force", protect<muscle_force>},
    {"active_force", protect<muscle_active_force>},
    {"passive_force", protect<muscle_passive_force>},
    {"moment_arm", protect<muscle_moment_arm>},
    {"moment", protect<muscle_moment>},
    {nullptr, nullptr}};

const luaL_Reg kModuleFunctions[] = {
    {"load_default", protect<load_default>},
    {"load", protect<load>},
    {"write_csv", protect<write_csv>},
    {"write_json", protect<write_json>},
    {nullptr, nullptr}};

}  // namespace

void open_reconsim_api(lua_State* L) {
  new_type(L, kModelType, kModelMethods, destroy<ModelHandle>, model_tostring);
  lua_getfield(L, -1, "methods");
  lua_setfield(L, -2, "__index");
  lua_pop(L, 1);

  new_type(L, kMuscleType, kMuscleMethods, destroy<MuscleHandle>, muscle_tostring);
  lua_pushcfunction(L, protect<muscle_index_metamethod>);
  lua_setfield(L, -2, "__index");
  lua_pushcfunction(L, protect<muscle_newindex_metamethod>);
  lua_setfield(L, -2, "__newindex");
  lua_pop(L, 1);

  lua_createtable(L, 0, static_cast<int>(std::size(kModuleFunctions)));
  luaL_setfuncs(L, kModuleFunctions, 0);
  lua_pushstring(L, kLuaApiVersion);
  lua_setfield(L, -2, "api_version");
}

std::vector<std::string> lua_api_names() {
  std::vector<std::string> names{"reconsim.api_version"};
  for (const luaL_Reg* r = kModuleFunctions; r->name; ++r) {
    names.push_back(std::string("reconsim.") + r->name);
  }
  for (const luaL_Reg* r = kModelMethods; r->name; ++r) names.push_back(std::string("Model:") + r->name);
  for (const luaL_Reg* r = kMuscleMethods; r->name; ++r) {
    names.push_back(std::string("Muscle:") + r->name);
  }
  for (const ParameterProperty& p : kParameterProperties) {
    names.push_back(std::string("Muscle.") + p.name);
  }
  names.push_back("Muscle.name");
  return names;
}

}  // namespace reconsim
