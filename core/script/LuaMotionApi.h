// rs.motion{...} (docs/motions.md): a quantity of the muscles along a recorded motion for
// Lua scripts, written as CSV and .sto like `reconsim motion`. It needs only core/plot;
// its `plot = FILE` is drawn by an opened library that draws plots (LuaLibrary.h: the
// picture library of core/render/lua) and is an error naming that library without one.
// The motion and mapping files are read by the sandbox's rules.
#pragma once

struct lua_State;

namespace reconsim::lua {

int module_motion(lua_State* L);  // reconsim.motion

}  // namespace reconsim::lua
