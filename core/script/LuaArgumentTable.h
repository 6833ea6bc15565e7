// Reading the one table argument of `rs.NAME{...}` by key, for the module functions
// that take their options as a table (rs.motion, rs.plot_data, and the pictures of
// core/render/lua).
#pragma once

#include <lauxlib.h>
#include <lua.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "reconsim/script/LuaExtensions.h"
#include "reconsim/script/LuaTableKeys.h"

namespace reconsim {

// The argument table of `rs.NAME{...}`, read by key. Its keys are checked against
// those the function declared (LuaTableKeys.h, or its library's LuaLibrary::table_keys): a misspelt
// key is an error, not a silently ignored option.
class LuaArgumentTable {
 public:
  LuaArgumentTable(lua_State* L, const char* function) : L_(L), function_(function) {
    check_lua_table_keys(L, 1, function);
  }

  bool has(const char* key) const {
    const bool present = lua_getfield(L_, 1, key) != LUA_TNIL;
    lua_pop(L_, 1);
    return present;
  }
  std::string string(const char* key, const std::string& fallback) const {
    if (!has(key)) return fallback;
    lua_getfield(L_, 1, key);
    if (lua_type(L_, -1) != LUA_TSTRING) fail(key, "a string");
    std::string value = lua_tostring(L_, -1);
    lua_pop(L_, 1);
    return value;
  }
  double number(const char* key, double fallback) const {
    if (!has(key)) return fallback;
    lua_getfield(L_, 1, key);
    if (lua_type(L_, -1) != LUA_TNUMBER) fail(key, "a number");
    const double value = lua_tonumber(L_, -1);
    lua_pop(L_, 1);
    return value;
  }
  int integer(const char* key, int fallback) const {
    if (!has(key)) return fallback;
    lua_getfield(L_, 1, key);
    if (!lua_isinteger(L_, -1)) fail(key, "an integer");
    const lua_Integer value = lua_tointeger(L_, -1);
    lua_pop(L_, 1);
    if (value < -(1 << 30) || value > (1 << 30)) fail(key, "a reasonable integer");
    return static_cast<int>(value);
  }
  bool boolean(const char* key, bool fallback) const {
    if (!has(key)) return fallback;
    lua_getfield(L_, 1, key);
    if (lua_type(L_, -1) != LUA_TBOOLEAN) fail(key, "true or false");
    const bool value = lua_toboolean(L_, -1);
    lua_pop(L_, 1);
    return value;
  }
  std::vector<std::string> strings(const char* key) const {
    std::vector<std::string> items;
    if (!has(key)) return items;
    lua_getfield(L_, 1, key);
    if (lua_type(L_, -1) == LUA_TSTRING) {  // one name alone
      items.emplace_back(lua_tostring(L_, -1));
    } else if (lua_type(L_, -1) == LUA_TTABLE) {
      const lua_Integer n = luaL_len(L_, -1);
      for (lua_Integer i = 1; i <= n; ++i) {
        lua_geti(L_, -1, i);
        if (lua_type(L_, -1) != LUA_TSTRING) fail(key, "a list of names");
        items.emplace_back(lua_tostring(L_, -1));
        lua_pop(L_, 1);
      }
    } else {
      fail(key, "a name or a list of names");
    }
    lua_pop(L_, 1);
    return items;
  }
  LuaModelView model() const {
    if (lua_getfield(L_, 1, "model") == LUA_TNIL) {
      lua_pop(L_, 1);
      throw std::invalid_argument(function_ + ": needs model = a model (rs.load_default())");
    }
    LuaModelView view = check_lua_model(L_, lua_gettop(L_));
    lua_pop(L_, 1);
    return view;
  }

 private:
  [[noreturn]] void fail(const char* key, const char* what) const {
    throw std::invalid_argument(function_ + ": " + key + " must be " + what);
  }

  lua_State* L_;
  std::string function_;
};

}  // namespace reconsim
