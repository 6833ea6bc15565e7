// rs.plot{...}: the plot maker's curves (core/plot, through rs.plot_data's keys) drawn into
// PNG, SVG, PDF or CSV files (render/PlotFiles.h) for Lua scripts, with earlier curves
// beside them; and the same files for rs.motion's plot = (docs/plots.md).
#include <lauxlib.h>
#include <lua.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "reconsim/render/PlotFiles.h"
#include "reconsim/render/lua/LuaPictureFunctions.h"
#include "reconsim/script/LuaArgumentTable.h"
#include "reconsim/script/LuaExtensions.h"
#include "reconsim/script/LuaPlotApi.h"

namespace reconsim::render::lua {

namespace {

// Adds `curves` to `data` as snapshots labelled "LABEL (name)".
void add_snapshots(PlotData& data, std::vector<PlotCurve> curves, const std::string& name) {
  for (PlotCurve& curve : curves) {
    curve.label += " (" + name + ")";
    curve.snapshot = true;
    data.curves.push_back(std::move(curve));
  }
}

PlotFileOptions plot_file_options(const LuaPlotFile& file) {
  PlotFileOptions options;
  options.path = file.path;
  if (file.width) options.width = *file.width;
  if (file.height) options.height = *file.height;
  return options;
}

void check_plot_file(const LuaPlotFile& file) {
  validate_plot_file_options(plot_file_options(file));
}

void write_plot_file(const PlotData& data, const LuaPlotFile& file) {
  // A CSV file is text: only a picture needs the X server.
  if (std::filesystem::path(file.path).extension() != ".csv") ensure_display();
  write_plot(data, plot_file_options(file));
}

}  // namespace

const LuaPlotFileWriter kPlotFileWriter = {check_plot_file, write_plot_file};

int plot(lua_State* L) {
  const LuaArgumentTable args(L, "rs.plot");
  std::vector<std::string> files;
  if (args.has("file")) files.push_back(args.string("file", ""));
  for (const std::string& f : args.strings("files")) files.push_back(f);
  if (files.empty()) {
    throw std::invalid_argument("rs.plot: needs file = \"out/NAME.png\" or files = {...}");
  }
  std::vector<PlotFileOptions> outputs;
  for (const std::string& f : files) {
    PlotFileOptions o;
    o.path = lua_writable_path(L, f);
    o.width = args.integer("width", o.width);
    o.height = args.integer("height", o.height);
    validate_plot_file_options(o);
    outputs.push_back(o);
  }

  PlotData data = plot_data_from_arguments("rs.plot", args);
  const PlotData live = data;
  if (args.has("title")) data.title = args.string("title", "");
  if (args.has("compare")) {
    lua_getfield(L, 1, "compare");
    std::vector<PlotCurve> curves = read_plot_curves(L, -1, "rs.plot: compare");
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
        curves = read_plot_curves(L, -1, "rs.plot: snapshots." + name);
      } catch (...) {
        lua_pop(L, 2);
        throw;
      }
      lua_pop(L, 1);
      add_snapshots(data, std::move(curves), name);
    }
    lua_pop(L, 1);
  }
  for (const PlotFileOptions& o : outputs) {
    const std::string& p = o.path;
    if (p.size() < 4 || p.compare(p.size() - 4, 4, ".csv") != 0) {
      ensure_display();
      break;
    }
  }
  write_plots(data, outputs);
  push_plot_data(L, live);  // the live curves, to compare with after the next edit
  return 1;
}

LuaTableKeys plot_table_keys() {
  LuaTableKeys keys{"rs.plot", plot_data_keys()};
  for (const char* key :
       {"file", "files", "width", "height", "title", "compare", "compare_label", "snapshots"}) {
    keys.keys.emplace_back(key);
  }
  return keys;
}

}  // namespace reconsim::render::lua
