#include "reconsim/script/LuaLibrary.h"

#include <lauxlib.h>
#include <lua.h>

namespace reconsim {

namespace {
const char* const kLibrariesKey = "reconsim.libraries";
}  // namespace

void open_lua_libraries(lua_State* L, const std::vector<LuaLibrary>& libraries) {
  lua_pushlightuserdata(L, const_cast<std::vector<LuaLibrary>*>(&libraries));
  lua_setfield(L, LUA_REGISTRYINDEX, kLibrariesKey);
  for (const LuaLibrary& library : libraries) {
    for (const LuaModuleFunction& f : library.functions) {
      lua_pushcfunction(L, f.function);
      lua_setfield(L, -2, f.name.c_str());
    }
  }
}

const std::vector<LuaLibrary>& opened_lua_libraries(lua_State* L) {
  static const std::vector<LuaLibrary> none;
  lua_getfield(L, LUA_REGISTRYINDEX, kLibrariesKey);
  const auto* libraries = static_cast<const std::vector<LuaLibrary>*>(lua_touserdata(L, -1));
  lua_pop(L, 1);
  return libraries ? *libraries : none;
}

const std::vector<LuaLibraryFunctionName>& lua_library_function_names() {
  static const std::vector<LuaLibraryFunctionName> names = {
      {"render", "the picture library (core/render/lua)"},
      {"animate", "the picture library (core/render/lua)"},
      {"plot", "the picture library (core/render/lua)"},
  };
  return names;
}

std::string with_missing_library_named(const std::string& message) {
  for (const LuaLibraryFunctionName& name : lua_library_function_names()) {
    const std::string call =
        std::string("attempt to call a nil value (field '") + name.function + "')";
    if (message.size() < call.size() ||
        message.compare(message.size() - call.size(), call.size(), call) != 0) {
      continue;
    }
    return message + ": reconsim." + name.function + " is in " + name.library +
           ", which this program did not open for its scripts";
  }
  return message;
}

const LuaPlotFileWriter* lua_plot_file_writer(lua_State* L) {
  for (const LuaLibrary& library : opened_lua_libraries(L)) {
    if (library.plot_files) return library.plot_files;
  }
  return nullptr;
}

}  // namespace reconsim
