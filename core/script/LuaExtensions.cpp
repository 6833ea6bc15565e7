#include "script/LuaExtensions.h"

#include <algorithm>

#include "script/LuaBinding.h"
#include "script/ScriptRunner.h"

namespace reconsim {

namespace {
std::vector<LuaModuleFunction>& extensions() {
  static std::vector<LuaModuleFunction> registered;
  return registered;
}
}  // namespace

void add_lua_module_function(const std::string& name, int (*function)(lua_State* L)) {
  auto& all = extensions();
  const auto same = std::find_if(all.begin(), all.end(),
                                 [&](const LuaModuleFunction& f) { return f.name == name; });
  if (same != all.end()) {
    same->function = function;
  } else {
    all.push_back({name, function});
  }
}

const std::vector<LuaModuleFunction>& lua_module_extensions() { return extensions(); }

LuaModelView check_lua_model(lua_State* L, int index) {
  lua::ScriptModel& m = *lua::check_model(L, index);
  LuaModelView view;
  view.model = &m.model();
  view.pose = &m.evaluated_state();
  view.folder = m.folder;
  return view;
}

std::string lua_writable_path(lua_State* L, const std::string& path) {
  return ScriptSandbox::of(L).writable(path);
}

std::string lua_readable_path(lua_State* L, const std::string& path) {
  return ScriptSandbox::of(L).readable(path);
}

}  // namespace reconsim
