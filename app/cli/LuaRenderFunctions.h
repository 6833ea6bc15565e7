// The render layer's Lua functions (rs.render, rs.animate; docs/lua-api.md),
// registered with core/script's extension point by the program that links both.
#pragma once

namespace reconsim {

// Call once before running scripts.
void add_render_lua_functions();

}  // namespace reconsim
