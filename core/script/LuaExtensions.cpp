#include "reconsim/script/LuaExtensions.h"

#include <filesystem>

#include "reconsim/script/LuaBinding.h"
#include "reconsim/script/ScriptRunner.h"

namespace reconsim {

LuaModelView check_lua_model(lua_State* L, int index) {
  lua::ScriptModel& m = *lua::check_model(L, index);
  LuaModelView view;
  view.model = &m.model();
  view.pose = &m.evaluated_state();
  view.folder = m.folder;
  return view;
}

std::string lua_writable_path(lua_State* L, const std::string& path) {
  const std::string full = ScriptSandbox::of(L).writable(path);
  std::filesystem::create_directories(std::filesystem::path(full).parent_path());
  return full;
}

std::string lua_readable_path(lua_State* L, const std::string& path) {
  return ScriptSandbox::of(L).readable(path);
}

std::string lua_path_argument(lua_State* L, int index, bool for_writing) {
  std::size_t size = 0;
  const char* text = luaL_checklstring(L, index, &size);
  const std::string full = ScriptSandbox::of(L).resolve(
      std::string(text, size), for_writing ? FileAccess::Write : FileAccess::Read);
  if (for_writing) std::filesystem::create_directories(std::filesystem::path(full).parent_path());
  return full;
}

}  // namespace reconsim
