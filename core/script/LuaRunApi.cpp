#include "reconsim/script/LuaRunApi.h"

#include "reconsim/script/LuaBinding.h"
#include "reconsim/script/ScriptRunner.h"

namespace reconsim {

namespace {
const char* const kDocumentKey = "reconsim.document";
}  // namespace

namespace lua {

// reconsim.output_folder(): the absolute folder relative writes land in (--out).
int output_folder(lua_State* L) {
  lua_pushstring(L, ScriptSandbox::of(L).output_dir().c_str());
  return 1;
}

// reconsim.document(): the host's open model; the same Model object on every call,
// so that all of a script's edits reach the one procedure the host replays.
int document(lua_State* L) {
  if (lua_getfield(L, LUA_REGISTRYINDEX, kDocumentKey) != LUA_TNIL) return 1;
  lua_pop(L, 1);
  const ScriptOptions& options = ScriptSandbox::of(L).options();
  if (!options.document) {
    return luaL_error(L,
                      "reconsim.document(): no document is open (a script run by `reconsim "
                      "run` loads its model with reconsim.load_default() or reconsim.load())");
  }
  push_model(L, *options.document, options.document_folder, options.document_source);
  lua_pushvalue(L, -1);
  lua_setfield(L, LUA_REGISTRYINDEX, kDocumentKey);
  return 1;
}

}  // namespace lua

std::vector<Operation> document_operations(lua_State* L) {
  std::vector<Operation> operations;
  if (lua_getfield(L, LUA_REGISTRYINDEX, kDocumentKey) == LUA_TUSERDATA) {
    operations = lua::check_model(L, -1)->session.operations();
  }
  lua_pop(L, 1);
  return operations;
}

}  // namespace reconsim
