#include "reconsim/script/LuaMotionApi.h"
#include "reconsim/script/LuaPlotApi.h"
#include "reconsim/script/LuaApi.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "reconsim/io/ModelReader.h"
#include "reconsim/io/ModelWriter.h"
#include "reconsim/io/OsimWriter.h"
#include "reconsim/model/Sweep.h"
#include "reconsim/script/CoordinateDirection.h"
#include "reconsim/script/LuaBinding.h"
#include "reconsim/script/LuaExtensions.h"
#include "reconsim/script/LuaRunApi.h"
#include "reconsim/script/ScriptRunner.h"

namespace reconsim {
namespace lua {

// LuaMarkerApi.cpp: a model's markers.
int model_markers(lua_State* L);
int model_marker(lua_State* L);
int model_marker_position(lua_State* L);

// LuaWrapApi.cpp: wrap objects and muscles' wraps.
int model_wrap_objects(lua_State* L);
int model_wrap_object(lua_State* L);
int model_add_wrap(lua_State* L);
int model_remove_wrap(lua_State* L);
int model_set_wrap_size(lua_State* L);
int model_set_wrap_placement(lua_State* L);
int model_set_wrap_quadrant(lua_State* L);
int model_set_wrap_active(lua_State* L);
int muscle_wraps(lua_State* L);
int muscle_active_wraps(lua_State* L);

namespace {

// ---- reconsim.* -------------------------------------------------------------

// The folder of the model's joint file: where its bone files are looked for.
std::string joint_file_folder(const LoadedModel& loaded) {
  return std::filesystem::path(loaded.joint_file).parent_path().string();
}

int load_default(lua_State* L) {
  const std::string path = ScriptSandbox::of(L).options().default_model;
  LoadedModel loaded = load_model(path);
  ProcedureModelSource source;
  source.shipped_default = true;
  push_model(L, std::move(loaded.model), joint_file_folder(loaded), source);
  return 1;
}

int load(lua_State* L) {
  const std::string joints = lua_path_argument(L, 1, /*for_writing=*/false);
  const std::string muscles = lua_isnoneornil(L, 2) ? "" : lua_path_argument(L, 2, false);
  LoadedModel loaded = load_model(joints, muscles);
  ProcedureModelSource source;
  source.model_file = loaded.joint_file;
  source.muscle_file = loaded.muscle_file;
  push_model(L, std::move(loaded.model), joint_file_folder(loaded), source);
  return 1;
}

// ---- Model ------------------------------------------------------------------

void set_coordinate(ScriptModel& m, const std::string& name, double value) {
  const int c = coordinate_index(m.model(), name);
  const Coordinate& coordinate = m.model().coordinates[c];
  const double si = coordinate_from_user(coordinate, value);
  if (coordinate.clamped &&
      (si < coordinate.range_min - 1e-12 || si > coordinate.range_max + 1e-12)) {
    std::ostringstream message;
    message << name << " = " << value << " is outside its range ["
            << coordinate_as_typed(coordinate, coordinate.range_min) << ", "
            << coordinate_as_typed(coordinate, coordinate.range_max) << "]";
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
  lua_pushnumber(L, coordinate_as_typed(m.model().coordinates[c], m.state.q[c]));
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
  if (g < 0) throw std::runtime_error(unknown_name_message(model, ModelNameKind::Group, name));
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
    if (g < 0) throw std::runtime_error(unknown_name_message(model, ModelNameKind::Group, name));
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
  lua_pushnumber(L, total_moment(m.evaluated_state(), s.muscles, c, ForcePart::ActivePlusPassive,
                                 s.direction));
  return 1;
}

double number_field(lua_State* L, int table, const char* key) {
  if (lua_getfield(L, table, key) != LUA_TNUMBER) {
    luaL_error(L, "Model:sweep needs a number '%s'", key);
  }
  const double value = lua_tonumber(L, -1);
  lua_pop(L, 1);
  return value;
}

int model_sweep(lua_State* L) {
  ScriptModel& m = *check_model(L, 1);
  check_lua_table_keys(L, 2, "Model:sweep");
  if (lua_getfield(L, 2, "coordinate") != LUA_TSTRING) {
    luaL_error(L, "Model:sweep needs coordinate = NAME");
  }
  const int c = coordinate_index(m.model(), lua_tostring(L, -1));
  lua_pop(L, 1);
  const Coordinate& swept = m.model().coordinates[c];
  SweepRequest request;
  request.coordinate = c;
  request.from = coordinate_from_user(swept, number_field(L, 2, "from"));
  request.to = coordinate_from_user(swept, number_field(L, 2, "to"));
  request.step = coordinate_from_user(swept, number_field(L, 2, "step"));
  require_increasing_range(m.model(), c, request.from, request.to, "Model:sweep");
  std::string quantity = "moment";
  if (lua_getfield(L, 2, "quantity") == LUA_TSTRING) quantity = lua_tostring(L, -1);
  lua_pop(L, 1);
  const auto q = parse_quantity(quantity);
  if (!q) throw std::runtime_error("unknown quantity '" + quantity + "'");
  request.quantity = *q;
  if (lua_getfield(L, 2, "moment_coordinate") == LUA_TSTRING) {
    request.moment_coordinate = coordinate_index(m.model(), lua_tostring(L, -1));
  }
  lua_pop(L, 1);
  Selection s;
  if (lua_getfield(L, 2, "group") == LUA_TSTRING) {
    s = select_muscles(L, m.model(), lua_gettop(L));
  } else if (lua_getfield(L, 2, "muscles") == LUA_TTABLE) {
    s = select_muscles(L, m.model(), lua_gettop(L));
  } else {
    luaL_error(L, "Model:sweep needs muscles = {...} or group = NAME");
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
  const std::string folder = lua_path_argument(L, 2, /*for_writing=*/true);
  const std::string name = luaL_optstring(L, 3, "model");
  save_model(m.model(), folder, name, /*overwrite=*/true);
  return 0;
}

int model_save_osim(lua_State* L) {
  ScriptModel& m = *check_model(L, 1);
  export_osim(m.model(), lua_path_argument(L, 2, /*for_writing=*/true), /*overwrite=*/true);
  return 0;
}

int model_tostring(lua_State* L) {
  const Model& model = check_model(L, 1)->model();
  lua_pushfstring(L, "reconsim.Model(%s: %d muscles)",
                  model.name.empty() ? "unnamed" : model.name.c_str(),
                  static_cast<int>(model.muscles.size()));
  return 1;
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

int muscle_newindex_metamethod(lua_State* L) {
  MuscleHandle& h = check_muscle(L, 1);
  const std::string key = luaL_checkstring(L, 2);
  muscle_index(h);  // an expired handle fails before anything is set
  const ParameterProperty* p = find_property(key);
  if (!p) luaL_error(L, "a muscle's '%s' cannot be set", key.c_str());
  if (!lua_isnumber(L, 3)) luaL_error(L, "%s must be a number", key.c_str());
  const double value = lua_tonumber(L, 3);
  // The session validates the value, with the same rules as the muscle file.
  h.model->apply(SetMuscleParameter{
      h.name, p->parameter,
      p->parameter == MuscleParameter::PennationAngle ? degrees_to_radians(value) : value});
  return 0;
}

int muscle_tostring(lua_State* L) {
  const MuscleHandle& h = check_muscle(L, 1);
  // Printing a handle never fails, even once its muscle is gone.
  const bool removed = h.model->model().find_muscle(h.name) < 0;
  lua_pushfstring(L, "reconsim.Muscle(%s%s)", h.name.c_str(), removed ? ", removed" : "");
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

// A method checks its object before its arguments: `m.set("knee_angle", 1)`, with
// '.' for ':', then says how to call it (LuaBinding.h) rather than that an argument
// is missing.
template <int (*Function)(lua_State*)>
int model_method(lua_State* L) {
  check_model(L, 1);
  return Function(L);
}
template <int (*Function)(lua_State*)>
int muscle_method(lua_State* L) {
  check_muscle(L, 1);
  return Function(L);
}

// What scripts see: the module, the Model methods and the Muscle methods.
const luaL_Reg kModelMethods[] = {
    {"set", protect<model_method<model_set>>},
    {"get", protect<model_method<model_get>>},
    {"muscle", protect<model_method<model_muscle>>},
    {"muscles", protect<model_method<model_muscles>>},
    {"groups", protect<model_method<model_groups>>},
    {"group", protect<model_method<model_group>>},
    {"coordinates", protect<model_method<model_coordinates>>},
    {"markers", protect<model_method<model_markers>>},
    {"marker", protect<model_method<model_marker>>},
    {"marker_position", protect<model_method<model_marker_position>>},
    {"wrap_objects", protect<model_method<model_wrap_objects>>},
    {"wrap_object", protect<model_method<model_wrap_object>>},
    {"moment", protect<model_method<model_moment>>},
    {"sweep", protect<model_method<model_sweep>>},
    {"save", protect<model_method<model_save>>},
    {"save_osim", protect<model_method<model_save_osim>>},
    {"lengthen_tendon", protect<model_method<model_lengthen_tendon>>},
    {"shorten_tendon", protect<model_method<model_shorten_tendon>>},
    {"lengthen_tendon_percent", protect<model_method<model_lengthen_tendon_percent>>},
    {"shorten_tendon_percent", protect<model_method<model_shorten_tendon_percent>>},
    {"change_fiber_length", protect<model_method<model_change_fiber_length>>},
    {"change_fiber_length_percent", protect<model_method<model_change_fiber_length_percent>>},
    {"tenotomy", protect<model_method<model_tenotomy>>},
    {"reverse_tenotomy", protect<model_method<model_reverse_tenotomy>>},
    {"add_point", protect<model_method<model_add_point>>},
    {"move_point", protect<model_method<model_move_point>>},
    {"delete_point", protect<model_method<model_delete_point>>},
    {"set_point_segment", protect<model_method<model_set_point_segment>>},
    {"set_point_range", protect<model_method<model_set_point_range>>},
    {"clear_point_range", protect<model_method<model_clear_point_range>>},
    {"transfer", protect<model_method<model_transfer>>},
    {"restore_muscle", protect<model_method<model_restore_muscle>>},
    {"move_function_point", protect<model_method<model_move_function_point>>},
    {"add_function_point", protect<model_method<model_add_function_point>>},
    {"delete_function_point", protect<model_method<model_delete_function_point>>},
    {"set_joint_constant", protect<model_method<model_set_joint_constant>>},
    {"set_joint_axis", protect<model_method<model_set_joint_axis>>},
    {"set_coordinate", protect<model_method<model_set_coordinate>>},
    {"remove_muscle", protect<model_method<model_remove_muscle>>},
    {"restore_joint", protect<model_method<model_restore_joint>>},
    {"osteotomy", protect<model_method<model_osteotomy>>},
    {"add_wrap", protect<model_method<model_add_wrap>>},
    {"remove_wrap", protect<model_method<model_remove_wrap>>},
    {"set_wrap_size", protect<model_method<model_set_wrap_size>>},
    {"set_wrap_placement", protect<model_method<model_set_wrap_placement>>},
    {"set_wrap_quadrant", protect<model_method<model_set_wrap_quadrant>>},
    {"set_wrap_active", protect<model_method<model_set_wrap_active>>},
    {"attach_point_to_bone", protect<model_method<model_attach_point_to_bone>>},
    {"undo", protect<model_method<model_undo>>},
    {"redo", protect<model_method<model_redo>>},
    {"procedure", protect<model_method<model_procedure>>},
    {"save_procedure", protect<model_method<model_save_procedure>>},
    {nullptr, nullptr}};

const luaL_Reg kMuscleMethods[] = {{"length", protect<muscle_method<muscle_length>>},
                                   {"fiber_length", protect<muscle_method<muscle_fiber_length>>},
                                   {"force", protect<muscle_method<muscle_force>>},
                                   {"active_force", protect<muscle_method<muscle_active_force>>},
                                   {"passive_force", protect<muscle_method<muscle_passive_force>>},
                                   {"moment_arm", protect<muscle_method<muscle_moment_arm>>},
                                   {"moment", protect<muscle_method<muscle_moment>>},
                                   {"wraps", protect<muscle_method<muscle_wraps>>},
                                   {"active_wraps", protect<muscle_method<muscle_active_wraps>>},
                                   {nullptr, nullptr}};

const luaL_Reg kModuleFunctions[] = {{"load_default", protect<load_default>},
                                     {"load", protect<load>},
                                     {"write_csv", protect<write_csv>},
                                     {"write_json", protect<write_json>},
                                     {"output_folder", protect<output_folder>},
                                     {"document", protect<document>},
                                     {"motion", protect<module_motion>},
                                     {"plot_data", protect<module_plot_data>},
                                     {nullptr, nullptr}};

}  // namespace
}  // namespace lua

using namespace lua;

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
  for (const luaL_Reg* r = kModelMethods; r->name; ++r)
    names.push_back(std::string("Model:") + r->name);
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
