#include "script/ScriptRunner.h"

#include <lauxlib.h>
#include <lua.h>
#include <lualib.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <stdexcept>

#include "script/LuaApi.h"

namespace reconsim {

namespace fs = std::filesystem;

namespace {

std::string normalized(const std::string& path) {
  return fs::weakly_canonical(fs::absolute(path)).lexically_normal().string();
}

bool is_inside(const std::string& path, const std::string& folder) {
  if (folder.empty()) return false;
  const fs::path relative = fs::path(path).lexically_relative(folder);
  return !relative.empty() && *relative.begin() != "..";
}

}  // namespace

ScriptSandbox::ScriptSandbox(ScriptOptions options, std::string script_dir)
    : options_(std::move(options)),
      script_dir_(normalized(script_dir)),
      output_dir_(normalized(options_.output_dir)) {
  for (std::string& folder : options_.read_dirs) folder = normalized(folder);
}

std::string ScriptSandbox::readable(const std::string& path) const {
  const std::string full = normalized(path);
  if (is_inside(full, script_dir_) || is_inside(full, output_dir_)) return full;
  for (const std::string& folder : options_.read_dirs) {
    if (is_inside(full, folder)) return full;
  }
  throw std::runtime_error("reading " + path +
                           " is not allowed: scripts read only below their own folder, the "
                           "model folders and the output folder");
}

std::string ScriptSandbox::writable(const std::string& path) const {
  const std::string full = normalized(path);
  if (is_inside(full, output_dir_)) return full;
  throw std::runtime_error("writing " + path + " is not allowed: scripts write only below " +
                           output_dir_ + " (--out)");
}

namespace {

// What a running state needs from C++: the sandbox, the memory used and the clock.
struct RunContext {
  ScriptSandbox sandbox;
  std::size_t used_bytes = 0;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
};

const char* const kContextKey = "reconsim.context";

RunContext& context(lua_State* L) {
  lua_getfield(L, LUA_REGISTRYINDEX, kContextKey);
  auto* c = static_cast<RunContext*>(lua_touserdata(L, -1));
  lua_pop(L, 1);
  return *c;
}

// The allocator enforces the memory limit: a refused allocation becomes Lua's
// "not enough memory" error.
void* allocate(void* user, void* block, std::size_t old_size, std::size_t new_size) {
  auto* c = static_cast<RunContext*>(user);
  const std::size_t old_bytes = block ? old_size : 0;
  if (new_size == 0) {
    std::free(block);
    c->used_bytes -= old_bytes;
    return nullptr;
  }
  if (new_size > old_bytes &&
      c->used_bytes + (new_size - old_bytes) > c->sandbox.options().max_memory_bytes) {
    return nullptr;
  }
  void* grown = std::realloc(block, new_size);
  if (!grown) return nullptr;
  c->used_bytes = c->used_bytes - old_bytes + new_size;
  return grown;
}

void time_limit_hook(lua_State* L, lua_Debug*) {
  const RunContext& c = context(L);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - c.start).count();
  if (elapsed > c.sandbox.options().timeout_seconds) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%g", c.sandbox.options().timeout_seconds);
    luaL_error(L, "the script ran longer than its time limit of %s s (--timeout)", limit);
  }
}

int traceback(lua_State* L) {
  const char* message = lua_tostring(L, 1);
  if (!message) message = luaL_tolstring(L, 1, nullptr);
  luaL_traceback(L, L, message, 1);
  return 1;
}

void remove_field(lua_State* L, const char* table, const char* field) {
  lua_getglobal(L, table);
  if (lua_istable(L, -1)) {
    lua_pushnil(L);
    lua_setfield(L, -2, field);
  }
  lua_pop(L, 1);
}

// load() only from text: compiled chunks could break the interpreter.
int text_only_load(lua_State* L) {
  const int arguments = lua_gettop(L);
  lua_pushvalue(L, lua_upvalueindex(1));  // the original load
  lua_pushvalue(L, 1);
  if (arguments >= 2)
    lua_pushvalue(L, 2);
  else
    lua_pushnil(L);
  lua_pushliteral(L, "t");
  if (arguments >= 4)
    lua_pushvalue(L, 4);
  else
    lua_pushnil(L);
  lua_call(L, 4, LUA_MULTRET);
  return lua_gettop(L) - arguments;
}

// io.open and io.lines with the sandbox's read and write rules: the path (argument
// 1) is checked, then the library's own function (upvalue 1) does the work.
int call_if_allowed(lua_State* L, bool writes) {
  const char* path = luaL_checkstring(L, 1);
  std::string error;
  try {
    const ScriptSandbox& sandbox = context(L).sandbox;
    const std::string full = writes ? sandbox.writable(path) : sandbox.readable(path);
    if (writes) fs::create_directories(fs::path(full).parent_path());
  } catch (const std::exception& e) {
    error = e.what();
  }
  if (!error.empty()) return luaL_error(L, "%s", error.c_str());
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

int checked_open(lua_State* L) {
  const std::string mode = luaL_optstring(L, 2, "r");
  return call_if_allowed(L, mode.find_first_of("wa+") != std::string::npos);
}

int checked_lines(lua_State* L) {
  if (lua_isnoneornil(L, 1)) return luaL_error(L, "io.lines needs a file name in scripts");
  return call_if_allowed(L, false);
}

void restrict_io(lua_State* L) {
  luaL_requiref(L, LUA_IOLIBNAME, luaopen_io, 0);  // the full library, kept private
  const int full = lua_gettop(L);
  lua_newtable(L);  // the scripts' io
  lua_getfield(L, full, "open");
  lua_pushcclosure(L, checked_open, 1);
  lua_setfield(L, -2, "open");
  lua_getfield(L, full, "lines");
  lua_pushcclosure(L, checked_lines, 1);
  lua_setfield(L, -2, "lines");
  for (const char* kept : {"write", "read", "type", "stdout", "stderr"}) {
    lua_getfield(L, full, kept);
    lua_setfield(L, -2, kept);
  }
  lua_setglobal(L, "io");
  lua_pop(L, 1);
}

void restrict_os(lua_State* L) {
  luaL_requiref(L, LUA_OSLIBNAME, luaopen_os, 0);
  const int full = lua_gettop(L);
  lua_newtable(L);
  for (const char* kept : {"clock", "time", "date", "difftime"}) {
    lua_getfield(L, full, kept);
    lua_setfield(L, -2, kept);
  }
  lua_setglobal(L, "os");
  lua_pop(L, 1);
}

// require: our module, or a Lua file beside the script (text only).
int sandboxed_require(lua_State* L) {
  const std::string name = luaL_checkstring(L, 1);
  lua_getfield(L, LUA_REGISTRYINDEX, "reconsim.loaded");
  lua_getfield(L, -1, name.c_str());
  if (!lua_isnil(L, -1)) return 1;
  lua_pop(L, 1);
  for (char c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.')) {
      return luaL_error(L, "module '%s' not found: a module name has letters, digits, _ and .",
                        name.c_str());
    }
  }
  std::string relative = name;
  for (char& c : relative) {
    if (c == '.') c = '/';
  }
  const fs::path file = fs::path(context(L).sandbox.script_dir()) / (relative + ".lua");
  if (!fs::is_regular_file(file)) {
    return luaL_error(L,
                      "module '%s' not found: only 'reconsim' and Lua files beside the "
                      "script can be required (no %s)",
                      name.c_str(), file.string().c_str());
  }
  if (luaL_loadfilex(L, file.string().c_str(), "t") != LUA_OK) return lua_error(L);
  lua_pushstring(L, name.c_str());
  lua_call(L, 1, 1);
  if (lua_isnil(L, -1)) {
    lua_pop(L, 1);
    lua_pushboolean(L, 1);
  }
  lua_pushvalue(L, -1);
  lua_setfield(L, -3, name.c_str());  // reconsim.loaded[name]
  return 1;
}

void open_sandboxed_libraries(lua_State* L) {
  luaL_requiref(L, LUA_GNAME, luaopen_base, 1);
  luaL_requiref(L, LUA_TABLIBNAME, luaopen_table, 1);
  luaL_requiref(L, LUA_STRLIBNAME, luaopen_string, 1);
  luaL_requiref(L, LUA_MATHLIBNAME, luaopen_math, 1);
  luaL_requiref(L, LUA_UTF8LIBNAME, luaopen_utf8, 1);
  lua_pop(L, 5);
  for (const char* removed : {"dofile", "loadfile"}) {
    lua_pushnil(L);
    lua_setglobal(L, removed);
  }
  remove_field(L, "string", "dump");
  lua_getglobal(L, "load");
  lua_pushcclosure(L, text_only_load, 1);
  lua_setglobal(L, "load");
  restrict_io(L);
  restrict_os(L);
  lua_newtable(L);
  lua_setfield(L, LUA_REGISTRYINDEX, "reconsim.loaded");
  lua_pushcfunction(L, sandboxed_require);
  lua_setglobal(L, "require");
}

class LuaState {
 public:
  explicit LuaState(RunContext& context) : L_(lua_newstate(allocate, &context)) {
    if (!L_) throw std::runtime_error("cannot create a Lua state (out of memory)");
  }
  ~LuaState() { lua_close(L_); }
  LuaState(const LuaState&) = delete;
  LuaState& operator=(const LuaState&) = delete;
  lua_State* get() const { return L_; }

 private:
  lua_State* L_;
};

ScriptResult run_chunk(const ScriptOptions& options, const std::string& script_dir,
                       const std::function<int(lua_State*)>& load) {
  RunContext run{ScriptSandbox(options, script_dir)};
  std::error_code error;
  fs::create_directories(options.output_dir, error);
  LuaState state(run);
  lua_State* L = state.get();
  lua_pushlightuserdata(L, &run);
  lua_setfield(L, LUA_REGISTRYINDEX, kContextKey);
  open_sandboxed_libraries(L);
  open_reconsim_api(L);  // leaves the module table on the stack
  lua_pushvalue(L, -1);
  lua_setglobal(L, "reconsim");
  lua_getfield(L, LUA_REGISTRYINDEX, "reconsim.loaded");
  lua_insert(L, -2);
  lua_setfield(L, -2, "reconsim");
  lua_pop(L, 1);
  lua_newtable(L);
  for (std::size_t i = 0; i < options.arguments.size(); ++i) {
    lua_pushstring(L, options.arguments[i].c_str());
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
  lua_setglobal(L, "arg");
  lua_sethook(L, time_limit_hook, LUA_MASKCOUNT, 10000);

  ScriptResult result;
  lua_pushcfunction(L, traceback);
  const int handler = lua_gettop(L);
  int status = load(L);
  if (status == LUA_OK) status = lua_pcall(L, 0, 0, handler);
  if (status != LUA_OK) {
    const char* message = lua_tostring(L, -1);
    result.error = message ? message : "error (not a string)";
    if (status == LUA_ERRMEM) result.error += " (the script's memory limit is --max-memory)";
    return result;
  }
  result.ok = true;
  return result;
}

}  // namespace

ScriptSandbox& ScriptSandbox::of(lua_State* L) {
  return context(L).sandbox;
}

ScriptRunner::ScriptRunner(ScriptOptions options) : options_(std::move(options)) {}

ScriptResult ScriptRunner::run_file(const std::string& path) {
  if (!fs::is_regular_file(path)) return {false, path + ": error: no such script"};
  const std::string folder = fs::absolute(path).parent_path().string();
  return run_chunk(options_, folder, [&](lua_State* L) {
    return luaL_loadfilex(L, path.c_str(), "t");  // chunk "@path": errors name file:line
  });
}

ScriptResult ScriptRunner::run_string(const std::string& code, const std::string& chunk_name) {
  return run_chunk(options_, fs::current_path().string(), [&](lua_State* L) {
    return luaL_loadbufferx(L, code.data(), code.size(), ("@" + chunk_name).c_str(), "t");
  });
}

}  // namespace reconsim
