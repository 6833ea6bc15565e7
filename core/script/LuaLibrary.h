// A library of Lua functions that a layer above core/script adds to the `reconsim`
// module, for the scripts of one runner only.
//
// The rendering layer may not be a dependency of core/script (docs/architecture.md:
// core/render and core/script are siblings), yet scripts call `rs.render{...}`. So the
// layer hands its functions to the runner as a value (ScriptOptions::libraries), and
// the runner opens them beside the built-in ones. Nothing is registered for the whole
// process: a runner that is not given the library has no rs.render (it is nil, so a
// script can test `if rs.render then`), and two runners in one process may differ.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "reconsim/script/LuaTableKeys.h"

struct lua_State;

namespace reconsim {

struct PlotData;

struct LuaModuleFunction {
  std::string name;               // reconsim.<name>
  int (*function)(lua_State* L);  // a lua_CFunction; raise errors with luaL_error
};

// A plot file for a function of core/script that offers `plot = FILE` (rs.motion): the
// curves come from core/plot, but only the render layer draws them.
struct LuaPlotFile {
  std::string path;  // through the sandbox already; PNG, SVG, PDF or CSV by its extension
  std::optional<int> width, height;  // pixels; the drawer's defaults when not given
};
struct LuaPlotFileWriter {
  // Throws std::invalid_argument for a file the drawer cannot make (its type, its size).
  void (*check)(const LuaPlotFile& file);
  void (*write)(const PlotData& data, const LuaPlotFile& file);
};

struct LuaLibrary {
  std::vector<LuaModuleFunction> functions;  // added to the module as reconsim.<name>
  // The keys of its functions that take a table of options (LuaTableKeys.h), checked by
  // check_lua_table_keys like the core's while the library is open.
  std::vector<LuaTableKeys> table_keys;
  // What draws the plot files of core/script's functions; null when the library does not.
  const LuaPlotFileWriter* plot_files = nullptr;
};

// Functions that docs/lua-api.md documents as a library's, with the library: a script
// that calls one its runner was not given gets, beside Lua's "attempt to call a nil
// value", the library it needs. (The field stays nil, so that `if rs.plot then` still
// tells a script whether it may draw.)
struct LuaLibraryFunctionName {
  const char* function;  // reconsim.<function>
  const char* library;   // as the message names it
};
const std::vector<LuaLibraryFunctionName>& lua_library_function_names();

// The message of an error, with the library named when it is a call of such a function
// that is not open ("... attempt to call a nil value (field 'render')").
std::string with_missing_library_named(const std::string& message);

// Adds each library's functions to the module table at the top of the stack and keeps
// the list (owned by the caller, alive as long as the state) for the look-ups below.
void open_lua_libraries(lua_State* L, const std::vector<LuaLibrary>& libraries);

// The libraries opened in this state; empty for a state no runner made.
const std::vector<LuaLibrary>& opened_lua_libraries(lua_State* L);

// The plot drawer of the first opened library that has one, or null.
const LuaPlotFileWriter* lua_plot_file_writer(lua_State* L);

}  // namespace reconsim
