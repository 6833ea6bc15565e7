// The `reconsim` Lua module: models, muscles, evaluation, sweeps and result files.
// Documented in docs/lua-api.md. Types are full userdata with metatables whose
// __metatable field hides them from scripts; handles are checked on every use.
#pragma once

#include <string>
#include <vector>

struct lua_State;

namespace reconsim {

// The semantic version of the Lua API (reconsim.api_version).
constexpr const char* kLuaApiVersion = "0.6.0";

// Pushes the module table. Needs the sandbox of ScriptRunner in the state.
void open_reconsim_api(lua_State* L);

// Every function and field scripts can use, as docs/lua-api.md names them:
// "reconsim.load", "Model:set", "Muscle:force", "Muscle.max_force", ...
std::vector<std::string> lua_api_names();

}  // namespace reconsim
