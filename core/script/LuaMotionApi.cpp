// rs.motion{...}: core/plot's MotionSeries for Lua scripts. Curves are SI (metres, m/s) like
// rs.plot_data's y values; coordinates are degrees (metres for translations), as Lua shows
// every coordinate.
#include "reconsim/script/LuaMotionApi.h"

#include <lauxlib.h>
#include <lua.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "reconsim/io/AtomicFile.h"
#include "reconsim/io/CoordinateMapping.h"
#include "reconsim/io/MotionFile.h"
#include "reconsim/model/Units.h"
#include "reconsim/plot/MotionPlot.h"
#include "reconsim/plot/MotionSeries.h"
#include "reconsim/script/LuaArgumentTable.h"
#include "reconsim/script/LuaExtensions.h"
#include "reconsim/script/LuaLibrary.h"

namespace reconsim {

namespace {

// mapping = {hip_flexion_r = "hip_flexion", mtp_angle_r = {"mtp_angle", scale = -1},
// pelvis_tx = false, knee_angle_r = {coordinate = "knee_angle", offset = 5, optional = true}}:
// the entries of a mapping file keyed by column, applied in the columns' sorted order.
CoordinateMapping mapping_from_table(lua_State* L, int index) {
  index = lua_absindex(L, index);
  CoordinateMapping mapping;
  mapping.name = "rs.motion mapping";
  std::vector<std::string> columns;
  lua_pushnil(L);
  while (lua_next(L, index) != 0) {
    lua_pop(L, 1);
    if (lua_type(L, -1) != LUA_TSTRING) {
      lua_pop(L, 1);
      throw std::invalid_argument("rs.motion: mapping's keys must be motion column names");
    }
    columns.emplace_back(lua_tostring(L, -1));
  }
  std::sort(columns.begin(), columns.end());
  for (const std::string& column : columns) {
    const std::string where = "rs.motion: mapping." + column;
    CoordinateMapEntry entry;
    entry.column = column;
    entry.where.file = FileName(where);
    lua_getfield(L, index, column.c_str());
    const int type = lua_type(L, -1);
    if (type == LUA_TSTRING) {
      entry.coordinate = lua_tostring(L, -1);
      if (entry.coordinate == "ignore") entry.coordinate.clear();
    } else if (type == LUA_TBOOLEAN && !lua_toboolean(L, -1)) {
      // false: ignore the column
    } else if (type == LUA_TTABLE) {
      const int item = lua_gettop(L);
      auto field = [&](const char* key) { return lua_getfield(L, item, key); };
      const int first = lua_geti(L, item, 1);
      lua_pop(L, 1);
      const int named = field("coordinate");
      lua_pop(L, 1);
      if (first == LUA_TSTRING && named == LUA_TNIL) {
        lua_geti(L, item, 1);
      } else if (named == LUA_TSTRING && first == LUA_TNIL) {
        field("coordinate");
      } else {
        lua_settop(L, item - 1);
        throw std::invalid_argument(where +
                                    " must name its coordinate once: {\"NAME\", ...} or "
                                    "{coordinate = \"NAME\", ...}");
      }
      entry.coordinate = lua_tostring(L, -1);
      lua_pop(L, 1);
      if (entry.coordinate == "ignore") entry.coordinate.clear();
      const auto number = [&](const char* key, double& value) {
        const int t = field(key);
        if (t == LUA_TNUMBER) {
          value = lua_tonumber(L, -1);
        } else if (t != LUA_TNIL) {
          lua_settop(L, item - 1);
          throw std::invalid_argument(where + "." + key + " must be a number");
        }
        lua_pop(L, 1);
      };
      number("scale", entry.scale);
      number("offset", entry.offset);
      if (!std::isfinite(entry.scale) || entry.scale == 0 || !std::isfinite(entry.offset)) {
        lua_settop(L, item - 1);
        throw std::invalid_argument(where +
                                    ": scale must be a finite number other than 0 and "
                                    "offset a finite number");
      }
      const int t = field("optional");
      if (t == LUA_TBOOLEAN) {
        entry.optional = lua_toboolean(L, -1);
      } else if (t != LUA_TNIL) {
        lua_settop(L, item - 1);
        throw std::invalid_argument(where + ".optional must be true or false");
      }
      lua_pop(L, 1);
      try {
        check_lua_table_keys(L, item, "rs.motion mapping entry");
      } catch (const std::invalid_argument& error) {
        lua_settop(L, item - 1);
        // The entry's column, not only the function: "rs.motion: mapping.COLUMN: ...".
        const std::string message = error.what();
        throw std::invalid_argument(where + message.substr(message.find(':')));
      }
    } else {
      lua_pop(L, 1);
      throw std::invalid_argument(where +
                                  " must be a coordinate name, false (ignore) or a "
                                  "table {coordinate =, scale =, offset =, optional =}");
    }
    lua_pop(L, 1);
    mapping.entries.push_back(std::move(entry));
  }
  return mapping;
}

void push_numbers(lua_State* L, const std::vector<double>& values) {
  lua_createtable(L, static_cast<int>(values.size()), 0);
  for (std::size_t i = 0; i < values.size(); ++i) {
    lua_pushnumber(L, values[i]);
    lua_seti(L, -2, static_cast<lua_Integer>(i + 1));
  }
}

void push_strings(lua_State* L, const std::vector<std::string>& values) {
  lua_createtable(L, static_cast<int>(values.size()), 0);
  for (std::size_t i = 0; i < values.size(); ++i) {
    lua_pushstring(L, values[i].c_str());
    lua_seti(L, -2, static_cast<lua_Integer>(i + 1));
  }
}

}  // namespace

namespace lua {

int module_motion(lua_State* L) {
  const LuaArgumentTable args(L, "rs.motion");
  const LuaModelView view = args.model();
  const Model& model = *view.model;
  if (!args.has("file")) throw std::invalid_argument("rs.motion: needs file = \"walk.mot\"");
  const std::string file = lua_readable_path(L, args.string("file", ""));
  const std::string quantity_name = args.string("quantity", "muscle_tendon_length");
  const std::optional<MotionQuantity> quantity = parse_motion_quantity(quantity_name);
  if (!quantity) {
    throw std::invalid_argument("rs.motion: " + unknown_motion_quantity_message(quantity_name));
  }
  // The outputs are checked against the sandbox before any work.
  const std::string csv = args.has("csv") ? lua_writable_path(L, args.string("csv", "")) : "";
  const std::string sto = args.has("sto") ? lua_writable_path(L, args.string("sto", "")) : "";
  const std::string plot = args.has("plot") ? lua_writable_path(L, args.string("plot", "")) : "";
  LuaPlotFile plot_file;
  plot_file.path = plot;
  if (args.has("width")) plot_file.width = args.integer("width", 0);
  if (args.has("height")) plot_file.height = args.integer("height", 0);
  const LuaPlotFileWriter* plot_writer = lua_plot_file_writer(L);
  if (!plot.empty()) {
    if (!plot_writer) {
      throw std::invalid_argument(
          "rs.motion: plot = needs the picture library (core/render/lua), which this "
          "program did not open for its scripts");
    }
    plot_writer->check(plot_file);
  }
  const bool quiet = args.boolean("quiet", false);

  const Motion motion = read_motion(file);
  CoordinateMapping mapping;
  if (lua_getfield(L, 1, "mapping") == LUA_TTABLE) {
    try {
      mapping = mapping_from_table(L, -1);
    } catch (...) {
      lua_pop(L, 1);
      throw;
    }
    lua_pop(L, 1);
  } else {
    lua_pop(L, 1);
    const std::string path =
        args.has("mapping") ? lua_readable_path(L, args.string("mapping", "")) : "";
    mapping =
        path.empty() ? default_coordinate_mapping(model, motion) : read_coordinate_mapping(path);
  }
  const ResolvedMapping resolved = resolve_mapping(mapping, model, motion);
  MotionSeriesSpec spec;
  spec.quantity = *quantity;
  spec.muscles = args.strings("muscles");
  if (spec.muscles.size() == 1 && spec.muscles.front() == "all") spec.muscles.clear();
  spec.moment_coordinate = args.string("moment_coordinate", "");
  MotionSeries series;
  try {
    series = compute_motion_series(model, *view.pose, motion, resolved, spec);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(std::string("rs.motion: ") + error.what());
  }
  if (!quiet) {
    std::vector<std::string> warnings = mapping_warnings(resolved, file);
    for (const std::string& w :
         clamping_warnings(series.coordinates, series.clamped_frames, series.time.size())) {
      warnings.push_back(w);
    }
    for (const std::string& w : warnings) lua_writestringerror("%s\n", w.c_str());
  }
  if (!csv.empty()) write_file_atomically(csv, motion_series_csv(series));
  if (!sto.empty()) write_sto(motion_series_to_motion(series), sto);
  if (!plot.empty()) plot_writer->write(motion_plot_data(series, file), plot_file);

  // {time =, curves = {NAME = {...}}, muscles = {...}, quantity =, unit =,
  //  coordinates = {NAME = {...}}, clamped = {NAME = frames}}
  lua_createtable(L, 0, 7);
  push_numbers(L, series.time);
  lua_setfield(L, -2, "time");
  lua_createtable(L, 0, static_cast<int>(series.labels.size()));
  for (std::size_t c = 0; c < series.labels.size(); ++c) {
    push_numbers(L, series.values[c]);
    lua_setfield(L, -2, series.labels[c].c_str());
  }
  lua_setfield(L, -2, "curves");
  push_strings(L, series.labels);
  lua_setfield(L, -2, "muscles");
  lua_pushstring(L, series.quantity.c_str());
  lua_setfield(L, -2, "quantity");
  lua_pushstring(L, series.unit.c_str());
  lua_setfield(L, -2, "unit");
  lua_createtable(L, 0, static_cast<int>(series.coordinates.size()));
  for (std::size_t k = 0; k < series.coordinates.size(); ++k) {
    const Coordinate& c = model.coordinates[model.find_coordinate(series.coordinates[k])];
    std::vector<double> user(series.coordinate_values[k].size());
    for (std::size_t f = 0; f < user.size(); ++f) {
      user[f] = coordinate_to_user(c, series.coordinate_values[k][f]);
    }
    push_numbers(L, user);
    lua_setfield(L, -2, series.coordinates[k].c_str());
  }
  lua_setfield(L, -2, "coordinates");
  lua_createtable(L, 0, static_cast<int>(series.coordinates.size()));
  for (std::size_t k = 0; k < series.coordinates.size(); ++k) {
    lua_pushinteger(L, series.clamped_frames[k]);
    lua_setfield(L, -2, series.coordinates[k].c_str());
  }
  lua_setfield(L, -2, "clamped");
  return 1;
}

}  // namespace lua

}  // namespace reconsim
