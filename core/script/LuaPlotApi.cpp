// rs.plot_data{...}: core/plot's curves for Lua scripts. Coordinates are degrees (metres
// for translations) here, as everywhere in the Lua API; the curves' values are SI.
#include "reconsim/script/LuaPlotApi.h"

#include <lauxlib.h>
#include <lua.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "reconsim/model/NameSuggestion.h"
#include "reconsim/model/Units.h"
#include "reconsim/script/CoordinateDirection.h"
#include "reconsim/script/LuaBinding.h"

namespace reconsim {

namespace {

std::string quantity_names() {
  std::string names;
  for (Quantity q : all_quantities()) {
    names += (names.empty() ? "" : ", ") + std::string(to_string(q));
  }
  return names;
}

void push_numbers(lua_State* L, const std::vector<double>& values) {
  lua_createtable(L, static_cast<int>(values.size()), 0);
  for (std::size_t i = 0; i < values.size(); ++i) {
    lua_pushnumber(L, values[i]);
    lua_seti(L, -2, static_cast<lua_Integer>(i + 1));
  }
}

std::vector<double> read_numbers(lua_State* L, int index, const std::string& what) {
  if (lua_type(L, index) != LUA_TTABLE) {
    throw std::invalid_argument(what + " must be a list of numbers");
  }
  std::vector<double> values;
  const lua_Integer n = luaL_len(L, index);
  values.reserve(static_cast<std::size_t>(std::max<lua_Integer>(n, 0)));
  for (lua_Integer i = 1; i <= n; ++i) {
    lua_geti(L, index, i);
    if (lua_type(L, -1) != LUA_TNUMBER) {
      lua_pop(L, 1);
      throw std::invalid_argument(what + " must be a list of numbers");
    }
    values.push_back(lua_tonumber(L, -1));
    lua_pop(L, 1);
  }
  return values;
}

}  // namespace

std::vector<std::string> plot_data_keys() {
  for (const LuaTableKeys& table : lua_table_keys()) {
    if (table.function == "rs.plot_data") return table.keys;
  }
  throw std::logic_error("rs.plot_data declares no table keys (LuaTableKeys.cpp)");
}

PlotData plot_data_from_arguments(const char* function, const LuaArgumentTable& args) {
  const LuaModelView view = args.model();
  const Model& model = *view.model;
  PlotSpec spec;
  const std::string quantity = args.string("quantity", "moment");
  const auto parsed = parse_quantity(quantity);
  if (!parsed) {
    throw std::invalid_argument(std::string(function) + ": unknown quantity '" + quantity +
                                "' (known: " + quantity_names() + ")");
  }
  spec.quantity = *parsed;
  if (!args.has("coordinate")) {
    throw std::invalid_argument(std::string(function) + ": needs coordinate = NAME (the x axis)");
  }
  spec.coordinate = args.string("coordinate", "");
  const int c = model.find_coordinate(spec.coordinate);
  if (c < 0) {
    throw std::invalid_argument(
        std::string(function) + ": " +
        unknown_name_message(model, ModelNameKind::Coordinate, spec.coordinate));
  }
  const Coordinate& coordinate = model.coordinates[c];
  // The coordinate's own range unless the script gives one (degrees or metres).
  spec.from =
      args.has("from") ? coordinate_from_user(coordinate, args.number("from", 0)) : coordinate.range_min;
  spec.to =
      args.has("to") ? coordinate_from_user(coordinate, args.number("to", 0)) : coordinate.range_max;
  if (args.has("from") || args.has("to")) {
    require_increasing_range(model, c, spec.from, spec.to, function);
  }
  spec.points = args.integer("points", spec.points);
  spec.moment_coordinate = args.string("moment_coordinate", "");
  spec.muscles = args.strings("muscles");
  spec.groups = args.strings("groups");
  spec.group_members = args.boolean("members", false);
  spec.sum_muscles = args.boolean("sum", false);  // muscles = {...} as one summed curve
  if (spec.muscles.empty() && spec.groups.empty()) {
    throw std::invalid_argument(std::string(function) +
                                ": needs muscles = {...} or groups = {...}");
  }
  if (spec.sum_muscles && spec.muscles.empty()) {
    throw std::invalid_argument(std::string(function) +
                                ": sum = true adds up muscles = {...} (a group's curve is its "
                                "sum already)");
  }
  try {
    return compute_plot(model, *view.pose, spec);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(std::string(function) + ": " + error.what());
  }
}

void push_plot_data(lua_State* L, const PlotData& data) {
  lua_createtable(L, 0, 4);
  lua_pushstring(L, data.title.c_str());
  lua_setfield(L, -2, "title");
  lua_pushstring(L, data.x_label.c_str());
  lua_setfield(L, -2, "x_label");
  lua_pushstring(L, data.y_label.c_str());
  lua_setfield(L, -2, "y_label");
  lua_createtable(L, static_cast<int>(data.curves.size()), 0);
  for (std::size_t i = 0; i < data.curves.size(); ++i) {
    const PlotCurve& curve = data.curves[i];
    lua_createtable(L, 0, 4);
    lua_pushstring(L, curve.label.c_str());
    lua_setfield(L, -2, "label");
    push_numbers(L, curve.x);
    lua_setfield(L, -2, "x");
    push_numbers(L, curve.y);
    lua_setfield(L, -2, "y");
    lua_pushboolean(L, curve.snapshot);
    lua_setfield(L, -2, "snapshot");
    lua_seti(L, -2, static_cast<lua_Integer>(i + 1));
  }
  lua_setfield(L, -2, "curves");
}

std::vector<PlotCurve> read_plot_curves(lua_State* L, int index, const std::string& what) {
  index = lua_absindex(L, index);
  if (lua_type(L, index) != LUA_TTABLE || lua_getfield(L, index, "curves") != LUA_TTABLE) {
    if (lua_type(L, index) == LUA_TTABLE) lua_pop(L, 1);
    throw std::invalid_argument(what + " must be a table returned by rs.plot_data or rs.plot");
  }
  const int curves = lua_gettop(L);
  std::vector<PlotCurve> result;
  const lua_Integer n = luaL_len(L, curves);
  for (lua_Integer i = 1; i <= n; ++i) {
    lua_geti(L, curves, i);
    const int item = lua_gettop(L);
    const std::string where = what + ".curves[" + std::to_string(i) + "]";
    if (lua_type(L, item) != LUA_TTABLE) {
      lua_settop(L, curves - 1);
      throw std::invalid_argument(where + " must be a table {label =, x =, y =}");
    }
    PlotCurve curve;
    try {
      if (lua_getfield(L, item, "label") != LUA_TSTRING) {
        throw std::invalid_argument(where + ".label must be a string");
      }
      curve.label = lua_tostring(L, -1);
      lua_pop(L, 1);
      lua_getfield(L, item, "x");
      curve.x = read_numbers(L, lua_gettop(L), where + ".x");
      lua_pop(L, 1);
      lua_getfield(L, item, "y");
      curve.y = read_numbers(L, lua_gettop(L), where + ".y");
      lua_pop(L, 1);
    } catch (...) {
      lua_settop(L, curves - 1);
      throw;
    }
    if (curve.x.size() != curve.y.size()) {
      lua_settop(L, curves - 1);
      throw std::invalid_argument(where + " has " + std::to_string(curve.x.size()) +
                                  " x values but " + std::to_string(curve.y.size()) + " y values");
    }
    lua_pop(L, 1);
    // A snapshot of a snapshot keeps the label it has.
    result.push_back(std::move(curve));
  }
  lua_pop(L, 1);
  return result;
}

namespace lua {

int module_plot_data(lua_State* L) {
  const LuaArgumentTable args(L, "rs.plot_data");
  push_plot_data(L, plot_data_from_arguments("rs.plot_data", args));
  return 1;
}

}  // namespace lua

}  // namespace reconsim
