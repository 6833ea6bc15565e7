// rs.motion{...} (docs/motions.md): a quantity of the muscles along a recorded motion for
// Lua scripts, written as CSV and .sto (and, with the render layer, plotted) like
// `reconsim motion`. The motion and mapping files are read by the sandbox's rules.
#pragma once

namespace reconsim {

// Call once before running scripts.
void add_motion_lua_functions();

}  // namespace reconsim
