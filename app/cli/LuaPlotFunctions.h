// The plot maker's Lua functions (docs/plots.md): rs.plot{...} draws a plot of the
// model into PNG, SVG, PDF or CSV files without a display of its own, and
// rs.plot_data{...} returns its curves, so that a script can keep the curves
// before surgery and draw them beside those after (compare = ...).
#pragma once

namespace reconsim {

// Called by add_render_lua_functions().
void add_plot_lua_functions();

}  // namespace reconsim
