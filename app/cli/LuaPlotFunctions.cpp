// rs.plot{...} and rs.plot_data{...}: core/plot's curves and render/PlotFiles'
// files for Lua scripts. Angles are degrees here, SI inside.
#include "cli/LuaPlotFunctions.h"

#include <lauxlib.h>
#include <lua.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/LuaRenderFunctions.h"
#include "cli/ModelArguments.h"
#include "reconsim/model/NameSuggestion.h"
#include "reconsim/plot/PlotData.h"
#include "reconsim/render/PlotFiles.h"
#include "reconsim/script/CoordinateDirection.h"
#include "reconsim/script/LuaExtensions.h"

namespace reconsim {

namespace {

// The keys of rs.plot_data: what the curves are. rs.plot takes them and its files'.
const std::vector<std::string> kSpecKeys = {"model",   "quantity",         "coordinate", "from",
                                            "to",      "points",           "muscles",    "groups",
                                            "members", "moment_coordinate", "sum"};

std::string quantity_names() {
  std::string names;
  for (Quantity q : all_quantities()) {
    names += (names.empty() ? "" : ", ") + std::string(to_string(q));
  }
  return names;
}

// The plot's curves, computed from the spec keys of the argument table.
PlotData compute_from_arguments(const char* function, const LuaArgumentTable& args) {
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
    throw std::invalid_argument(std::string(function) + ": " +
                                unknown_name_message(model, ModelNameKind::Coordinate,
                                                     spec.coordinate));
  }
  const Coordinate& coordinate = model.coordinates[c];
  // The coordinate's own range unless the script gives one (degrees or metres).
  spec.from = args.has("from") ? coordinate_from_user(coordinate, args.number("from", 0))
                               : coordinate.range_min;
  spec.to = args.has("to") ? coordinate_from_user(coordinate, args.number("to", 0))
                           : coordinate.range_max;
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

void push_numbers(lua_State* L, const std::vector<double>& values) {
  lua_createtable(L, static_cast<int>(values.size()), 0);
  for (std::size_t i = 0; i < values.size(); ++i) {
    lua_pushnumber(L, values[i]);
    lua_seti(L, -2, static_cast<lua_Integer>(i + 1));
  }
}

// {title =, x_label =, y_label =, curves = {{label =, x = {...}, y = {...}, snapshot =}, ...}}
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

// The curves of a table made by rs.plot_data or rs.plot, at stack index `index`.
std::vector<PlotCurve> read_curves(lua_State* L, int index, const std::string& what) {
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

// Adds `curves` to `data` as snapshots labelled "LABEL (name)".
void add_snapshots(PlotData& data, std::vector<PlotCurve> curves, const std::string& name) {
  for (PlotCurve& curve : curves) {
    curve.label += " (" + name + ")";
    curve.snapshot = true;
    data.curves.push_back(std::move(curve));
  }
}

int lua_plot_data(lua_State* L) {
  const LuaArgumentTable args(L, "rs.plot_data");
  push_plot_data(L, compute_from_arguments("rs.plot_data", args));
  return 1;
}

int lua_plot(lua_State* L) {
  const LuaArgumentTable args(L, "rs.plot");
  std::vector<std::string> files;
  if (args.has("file")) files.push_back(args.string("file", ""));
  for (const std::string& f : args.strings("files")) files.push_back(f);
  if (files.empty()) {
    throw std::invalid_argument("rs.plot: needs file = \"out/NAME.png\" or files = {...}");
  }
  std::vector<render::PlotFileOptions> outputs;
  for (const std::string& f : files) {
    render::PlotFileOptions o;
    o.path = lua_writable_path(L, f);
    o.width = args.integer("width", o.width);
    o.height = args.integer("height", o.height);
    render::validate_plot_file_options(o);
    outputs.push_back(o);
  }

  PlotData data = compute_from_arguments("rs.plot", args);
  const PlotData live = data;
  if (args.has("title")) data.title = args.string("title", "");
  if (args.has("compare")) {
    lua_getfield(L, 1, "compare");
    std::vector<PlotCurve> curves = read_curves(L, -1, "rs.plot: compare");
    lua_pop(L, 1);
    add_snapshots(data, std::move(curves), args.string("compare_label", "before"));
  } else if (args.has("compare_label")) {
    throw std::invalid_argument("rs.plot: compare_label without compare = ...");
  }
  if (args.has("snapshots")) {
    // snapshots = {pre = p1, ["after 1 cm"] = p2}: drawn in the order of their names.
    lua_getfield(L, 1, "snapshots");
    if (lua_type(L, -1) != LUA_TTABLE) {
      lua_pop(L, 1);
      throw std::invalid_argument("rs.plot: snapshots must be a table {NAME = rs.plot_data{...}}");
    }
    std::vector<std::string> names;
    lua_pushnil(L);
    while (lua_next(L, -2) != 0) {
      lua_pop(L, 1);
      if (lua_type(L, -1) != LUA_TSTRING) {
        lua_pop(L, 2);
        throw std::invalid_argument(
            "rs.plot: snapshots must be a table {NAME = rs.plot_data{...}}");
      }
      names.emplace_back(lua_tostring(L, -1));
    }
    std::sort(names.begin(), names.end());
    for (const std::string& name : names) {
      lua_getfield(L, -1, name.c_str());
      std::vector<PlotCurve> curves;
      try {
        curves = read_curves(L, -1, "rs.plot: snapshots." + name);
      } catch (...) {
        lua_pop(L, 2);
        throw;
      }
      lua_pop(L, 1);
      add_snapshots(data, std::move(curves), name);
    }
    lua_pop(L, 1);
  }
  for (const render::PlotFileOptions& o : outputs) {
    const std::string& p = o.path;
    if (p.size() < 4 || p.compare(p.size() - 4, 4, ".csv") != 0) {
      ensure_render_display();
      break;
    }
  }
  render::write_plots(data, outputs);
  push_plot_data(L, live);  // the live curves, to compare with after the next edit
  return 1;
}

}  // namespace

void add_plot_lua_functions() {
  add_lua_table_keys({"rs.plot_data", kSpecKeys});
  std::vector<std::string> plot_keys = kSpecKeys;
  for (const char* key :
       {"file", "files", "width", "height", "title", "compare", "compare_label", "snapshots"}) {
    plot_keys.emplace_back(key);
  }
  add_lua_table_keys({"rs.plot", plot_keys});
  add_lua_module_function("plot", protect_lua_call<lua_plot>);
  add_lua_module_function("plot_data", protect_lua_call<lua_plot_data>);
}

}  // namespace reconsim
