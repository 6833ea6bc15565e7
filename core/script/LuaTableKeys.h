// The keys that Lua functions taking a table of options accept, declared once.
//
// A misspelt key (`m:sweep{corod = "knee_angle"}`) must be an error, not an option
// silently left at its default. Every function that takes a table checks it with
// check_lua_table_keys against its entry here, and the entries are what the
// tests enumerate: each function is called with an unknown key, and each key must
// be in docs/glossary.md. The core's functions are declared in LuaTableKeys.cpp;
// a library that layers above add (LuaLibrary.h) declares its own in
// LuaLibrary::table_keys, checked while it is open.
//
// Tables that are data rather than options are not declared: `m:set{NAME = value}`
// (coordinate names), rs.write_json's value, rs.write_csv's result table,
// rs.motion's `mapping` (motion column names) and plot data tables.
#pragma once

#include <string>
#include <vector>

struct lua_State;

namespace reconsim {

struct LuaTableKeys {
  std::string function;           // as errors name it: "Model:sweep", "rs.render"; a
                                  // nested table adds its key: "Model:osteotomy rotate"
  std::vector<std::string> keys;  // the accepted keys, in the order the docs list them
  int positional = 0;             // integer keys 1..positional are accepted too
};

// Every table the core declares (a library's are in its LuaLibrary::table_keys).
std::vector<LuaTableKeys> lua_table_keys();

// A key that an API version renamed: the old spelling is an error naming the new
// one (cheaper and clearer than aliases that would have to be read everywhere).
struct RenamedLuaKey {
  const char* old_key;
  const char* new_key;
  const char* version;  // the Lua API version that renamed it
};
const std::vector<RenamedLuaKey>& renamed_lua_keys();

// Checks every key of the table at stack index `index` against the declared keys
// of `function` (the core's, or those of a library opened in `L`). Throws std::invalid_argument (the protected call turns it into a
// Lua error) for the first bad key in sorted order, e.g.
//   Model:sweep: unknown key 'corod' (did you mean 'coordinate'?); it takes
//   coordinate, from, to, step, quantity, muscles, group, moment_coordinate
//   Model:sweep: 'coord' is now 'coordinate' (Lua API 0.5.0)
// and std::logic_error when `function` declared no keys (a programming error).
void check_lua_table_keys(lua_State* L, int index, const std::string& function);

// The accepted key closest to `key` by edit distance (a transposition counts as
// one edit; a key that is the start of an accepted one, misspelt, counts too), or
// "" when none is close enough to be a likely typo.
std::string closest_key(const std::string& key, const std::vector<std::string>& accepted);

}  // namespace reconsim
