#include "reconsim/script/ScriptRunner.h"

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

#include "reconsim/script/LuaApi.h"
#include "reconsim/script/LuaExtensions.h"
#include "reconsim/script/LuaLibrary.h"
#include "reconsim/script/LuaRunApi.h"

namespace reconsim {

namespace fs = std::filesystem;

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
  luaL_traceback(L, L, with_missing_library_named(message).c_str(), 1);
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

// The path at stack index `index` through the sandbox's gate, as Lua text with
// its full length (a NUL byte inside is refused, not cut off).
std::string checked_path(lua_State* L, int index, FileAccess access) {
  luaL_checkstring(L, index);
  std::string error;
  try {
    return lua_path_argument(L, index, access == FileAccess::Write);
  } catch (const std::exception& e) {
    error = e.what();
  }
  luaL_error(L, "%s", error.c_str());
  return {};
}

// io.open and io.lines with the sandbox's rules: the path (argument 1) is replaced
// by the one the sandbox resolved, then the library's own function (upvalue 1)
// does the work.
int call_if_allowed(lua_State* L, FileAccess access) {
  const std::string full = checked_path(L, 1, access);
  lua_pushstring(L, full.c_str());
  lua_replace(L, 1);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

int checked_open(lua_State* L) {
  const std::string mode = luaL_optstring(L, 2, "r");
  const bool writes = mode.find_first_of("wa+") != std::string::npos;
  return call_if_allowed(L, writes ? FileAccess::Write : FileAccess::Read);
}

int checked_lines(lua_State* L) {
  if (lua_isnoneornil(L, 1)) return luaL_error(L, "io.lines needs a file name in scripts");
  return call_if_allowed(L, FileAccess::Read);
}

// print and io.write to the host's print callback (ScriptOptions::print).
void emit(lua_State* L, const std::string& text) {
  const auto& print = context(L).sandbox.options().print;
  if (print) {
    print(text);
  } else {
    std::fwrite(text.data(), 1, text.size(), stdout);
    std::fflush(stdout);
  }
}

int print_to_host(lua_State* L) {
  std::string line;
  const int n = lua_gettop(L);
  for (int i = 1; i <= n; ++i) {
    std::size_t size = 0;
    const char* text = luaL_tolstring(L, i, &size);
    if (i > 1) line += '\t';
    line.append(text, size);
    lua_pop(L, 1);
  }
  emit(L, line + "\n");
  return 0;
}

int write_to_host(lua_State* L) {
  std::string text;
  const int n = lua_gettop(L);
  for (int i = 1; i <= n; ++i) {
    std::size_t size = 0;
    const char* piece = luaL_checklstring(L, i, &size);  // strings and numbers, as io.write
    text.append(piece, size);
  }
  emit(L, text);
  lua_getglobal(L, "io");
  return 1;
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
  if (context(L).sandbox.options().print) {
    lua_pushcfunction(L, write_to_host);
    lua_setfield(L, -2, "write");
  } else {
    lua_getfield(L, full, "write");
    lua_setfield(L, -2, "write");
  }
  for (const char* kept : {"read", "type", "stdout", "stderr"}) {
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

// A module name as Lua spells it, "a.b.c" for a/b/c.lua: words of letters, digits,
// _ and -, joined by single dots. Anything else (a leading, doubled or trailing
// dot, a slash, a backslash) is refused before it becomes a path.
bool is_module_name(const std::string& name) {
  if (name.empty() || name.front() == '.' || name.back() == '.') return false;
  char previous = 0;
  for (const char c : name) {
    const bool word = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    if (!word && !(c == '.' && previous != '.')) return false;
    previous = c;
  }
  return true;
}

// Loads Lua text (never bytecode) from `full`, a path the sandbox returned; errors
// in the chunk name that resolved path.
int load_text_file(lua_State* L, const std::string& full) {
  return luaL_loadfilex(L, full.c_str(), "t");
}

// require: our module, or a Lua file beside the script (text only).
int sandboxed_require(lua_State* L) {
  const std::string name = luaL_checkstring(L, 1);
  lua_getfield(L, LUA_REGISTRYINDEX, "reconsim.loaded");
  lua_getfield(L, -1, name.c_str());
  if (!lua_isnil(L, -1)) return 1;
  lua_pop(L, 1);
  if (!is_module_name(name)) {
    return luaL_error(L,
                      "module '%s' not found: a module name is words of letters, digits, _ "
                      "and - joined by single dots (a.b for a/b.lua beside the script)",
                      name.c_str());
  }
  std::string relative = name;
  for (char& c : relative) {
    if (c == '.') c = '/';
  }
  std::string full;
  std::string error;
  try {
    full = context(L).sandbox.readable(
        (fs::path(context(L).sandbox.script_dir()) / (relative + ".lua")).string());
  } catch (const std::exception& e) {
    error = e.what();
  }
  if (!error.empty()) return luaL_error(L, "module '%s' not found: %s", name.c_str(), error.c_str());
  if (!fs::is_regular_file(full)) {
    return luaL_error(L,
                      "module '%s' not found: only 'reconsim' and Lua files beside the "
                      "script can be required (no %s)",
                      name.c_str(), full.c_str());
  }
  if (load_text_file(L, full) != LUA_OK) return lua_error(L);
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

// loadfile(path [, mode [, env]]): Lua text only, from an allowed folder. Like
// Lua's, it returns nil and the message when the file does not load.
int sandboxed_loadfile(lua_State* L) {
  if (lua_isnoneornil(L, 1)) return luaL_error(L, "loadfile needs a file name in scripts");
  const std::string full = checked_path(L, 1, FileAccess::Read);
  const bool has_env = !lua_isnone(L, 3);
  if (load_text_file(L, full) != LUA_OK) {
    lua_pushnil(L);
    lua_insert(L, -2);
    return 2;
  }
  if (has_env) {
    lua_pushvalue(L, 3);
    if (!lua_setupvalue(L, -2, 1)) lua_pop(L, 1);  // the chunk's _ENV
  }
  return 1;
}

// dofile(path): runs Lua text from an allowed folder and returns what it returns.
int sandboxed_dofile(lua_State* L) {
  if (lua_isnoneornil(L, 1)) return luaL_error(L, "dofile needs a file name in scripts");
  const std::string full = checked_path(L, 1, FileAccess::Read);
  lua_settop(L, 0);
  if (load_text_file(L, full) != LUA_OK) return lua_error(L);
  lua_call(L, 0, LUA_MULTRET);
  return lua_gettop(L);
}

void open_sandboxed_libraries(lua_State* L) {
  luaL_requiref(L, LUA_GNAME, luaopen_base, 1);
  luaL_requiref(L, LUA_TABLIBNAME, luaopen_table, 1);
  luaL_requiref(L, LUA_STRLIBNAME, luaopen_string, 1);
  luaL_requiref(L, LUA_MATHLIBNAME, luaopen_math, 1);
  luaL_requiref(L, LUA_UTF8LIBNAME, luaopen_utf8, 1);
  lua_pop(L, 5);
  lua_pushcfunction(L, sandboxed_dofile);
  lua_setglobal(L, "dofile");
  lua_pushcfunction(L, sandboxed_loadfile);
  lua_setglobal(L, "loadfile");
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
  if (context(L).sandbox.options().print) {
    lua_pushcfunction(L, print_to_host);
    lua_setglobal(L, "print");
  }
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
  std::error_code error;
  fs::create_directories(options.output_dir, error);
  RunContext run{ScriptSandbox(options, script_dir)};
  LuaState state(run);
  lua_State* L = state.get();
  lua_pushlightuserdata(L, &run);
  lua_setfield(L, LUA_REGISTRYINDEX, kContextKey);
  open_sandboxed_libraries(L);
  open_reconsim_api(L);  // leaves the module table on the stack
  // The sandbox's copy of the options lives as long as the state, as the list must.
  open_lua_libraries(L, run.sandbox.options().libraries);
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
  result.document_operations = document_operations(L);
  return result;
}

}  // namespace

const ScriptSandbox& ScriptSandbox::of(lua_State* L) {
  return context(L).sandbox;
}

ScriptRunner::ScriptRunner(ScriptOptions options) : options_(std::move(options)) {}

ScriptResult ScriptRunner::run_file(const std::string& path) {
  if (!fs::is_regular_file(path)) {
    ScriptResult missing;
    missing.error = path + ": error: no such script";
    return missing;
  }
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
