// The picture library of the Lua API: rs.render, rs.animate and rs.plot (docs/lua-api.md,
// "Pictures"; docs/plots.md), and the drawing of rs.motion's plot = file. They need VTK,
// which core/script may not, so they are a library of their own that a program gives the
// runner where it wants pictures:
//
//   ScriptOptions options;
//   options.libraries.push_back(render::picture_lua_library());
//
// No display is needed: without DISPLAY the first picture of a run starts a private X
// server (PrivateDisplay.h), which stays for the rest of the process.
#pragma once

#include "reconsim/script/LuaLibrary.h"

namespace reconsim::render {

LuaLibrary picture_lua_library();

}  // namespace reconsim::render
