// What the functions of a Lua library (LuaLibrary.h) use, as the built-in ones do: the
// model and pose behind a Model argument, the sandbox's rules for files, and the
// conversion of C++ errors. A function that takes a table of options declares its keys
// in its library (LuaLibrary::table_keys) and checks them with check_lua_table_keys, or
// reads the table through LuaArgumentTable, which checks them.
#pragma once

#include <lauxlib.h>

#include <exception>
#include <string>
#include <vector>

#include "reconsim/script/LuaLibrary.h"
#include "reconsim/script/LuaTableKeys.h"

namespace reconsim {

class Model;
class State;

// The Model at stack index `index`, evaluated at its current pose (a Lua error
// naming the argument when the value is not a Model). Valid until the script
// changes the model.
struct LuaModelView {
  const Model* model = nullptr;
  const State* pose = nullptr;
  std::string folder;  // of the model's joint file; bone files are searched from there
};
LuaModelView check_lua_model(lua_State* L, int index);

// The sandbox's verdict on a path, as an absolute path; throws std::runtime_error
// naming the rule when the script may not write (read) there. A relative path is
// written in the output folder (and its folder made) and read beside the script.
std::string lua_writable_path(lua_State* L, const std::string& path);
std::string lua_readable_path(lua_State* L, const std::string& path);

// The string argument at `index` as a path through the sandbox, whole (a NUL byte
// in it is refused, not cut off); for writing, its folder is created. Throws
// std::runtime_error as above, a Lua error when the argument is not a string.
std::string lua_path_argument(lua_State* L, int index, bool for_writing);

// Wraps a function for Lua: a C++ exception becomes a Lua error carrying its
// message, raised once the C++ frames are gone. Lua's own errors (a failed
// luaL_check...) pass through untouched.
template <int (*Function)(lua_State*)>
int protect_lua_call(lua_State* L) {
  std::string message;
  try {
    return Function(L);
  } catch (const std::exception& error) {
    message = error.what();
  }
  return luaL_error(L, "%s", message.c_str());
}

}  // namespace reconsim
