// The functions of the picture library (LuaRenderLibrary.h), one file each kind; not
// installed API.
#pragma once

#include <string>
#include <vector>

#include "reconsim/script/LuaLibrary.h"

struct lua_State;

namespace reconsim::render::lua {

// Starts one private X server for the rest of the run when DISPLAY is unset: each
// picture would otherwise start its own.
void ensure_display();

// LuaPictures.cpp: rs.render{...} and rs.animate{...}, with their table keys.
int render(lua_State* L);
int animate(lua_State* L);
std::vector<LuaTableKeys> picture_table_keys();

// LuaPlotFiles.cpp: rs.plot{...} with its table keys, and the drawer of rs.motion's
// plot = file.
int plot(lua_State* L);
LuaTableKeys plot_table_keys();
extern const LuaPlotFileWriter kPlotFileWriter;

}  // namespace reconsim::render::lua
