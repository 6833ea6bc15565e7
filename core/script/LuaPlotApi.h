// rs.plot_data{...} (docs/plots.md): the plot maker's curves of a model for Lua scripts,
// as a table a script keeps (the curves before surgery, to draw beside those after). It
// needs only core/plot; rs.plot, which draws them into files, is in the picture library
// of core/render/lua and shares what is declared here.
#pragma once

#include <string>
#include <vector>

#include "reconsim/plot/PlotData.h"
#include "reconsim/script/LuaArgumentTable.h"

struct lua_State;

namespace reconsim {

// The keys of rs.plot_data, which say what the curves are (LuaTableKeys.cpp); rs.plot
// takes them and those of its files.
std::vector<std::string> plot_data_keys();

// The curves that the spec keys of `args` ask for. Throws std::invalid_argument prefixed
// by `function` ("rs.plot") for a missing or bad key.
PlotData plot_data_from_arguments(const char* function, const LuaArgumentTable& args);

// Pushes {title =, x_label =, y_label =, curves = {{label =, x = {...}, y = {...},
// snapshot =}, ...}}.
void push_plot_data(lua_State* L, const PlotData& data);

// The curves of such a table at stack index `index` (as rs.plot_data or rs.plot returned
// it). Throws std::invalid_argument naming `what` and the bad curve.
std::vector<PlotCurve> read_plot_curves(lua_State* L, int index, const std::string& what);

namespace lua {
int module_plot_data(lua_State* L);  // reconsim.plot_data
}  // namespace lua

}  // namespace reconsim
