#include "reconsim/script/LuaTableKeys.h"

#include <lauxlib.h>
#include <lua.h>

#include <algorithm>
#include <stdexcept>

#include "reconsim/model/NameSuggestion.h"
#include "reconsim/script/LuaLibrary.h"

namespace reconsim {

namespace {

// The core's functions (LuaApi.cpp, LuaSurgeryApi.cpp, ...); docs/lua-api.md.
const LuaTableKeys kCoreTables[] = {
    {"Model:sweep",
     {"coordinate", "from", "to", "step", "quantity", "muscles", "group", "moment_coordinate"}},
    {"Model:add_point", {"segment", "point"}},
    {"Model:transfer", {"segment", "point", "points", "positions"}},
    {"Model:osteotomy",
     {"segment", "point", "normal", "moving", "translate", "rotate", "name", "joint", "bones",
      "keep_fiber_lengths"}},
    {"Model:osteotomy rotate", {"axis", "angle", "pivot"}},
    // LuaWrapApi.cpp.
    {"Model:add_wrap", {"object", "method", "range", "position"}},
    {"Model:set_wrap_size", {"radius", "length", "dimensions", "inner_radius", "outer_radius"}},
    {"Model:set_wrap_placement", {"segment", "translation", "rotation"}},
    // LuaMotionApi.cpp. `mapping = {COLUMN = {"NAME", scale =, ...}}`: the coordinate
    // first, or named.
    {"rs.motion",
     {"model", "file", "quantity", "muscles", "mapping", "moment_coordinate", "csv", "sto", "plot",
      "width", "height", "quiet"}},
    {"rs.motion mapping entry", {"coordinate", "scale", "offset", "optional"}, 1},
    // LuaPlotApi.cpp: what the curves are (rs.plot of core/render/lua takes these too).
    {"rs.plot_data",
     {"model", "quantity", "coordinate", "from", "to", "points", "muscles", "groups", "members",
      "moment_coordinate", "sum"}},
};

std::string joined(const std::vector<std::string>& keys) {
  std::string text;
  for (const std::string& k : keys) text += (text.empty() ? "" : ", ") + k;
  return text;
}

// Optimal string alignment distance: insertions, deletions, substitutions and
// transpositions of neighbours each count one.
// The declaration of `function`, without copying the lists: checks run on every call.
// A library opened in the state may declare a function the core declares too: its own
// declaration wins, as its function replaced the core's.
const LuaTableKeys* find_table(lua_State* L, const std::string& function) {
  for (const LuaLibrary& library : opened_lua_libraries(L)) {
    for (const LuaTableKeys& t : library.table_keys) {
      if (t.function == function) return &t;
    }
  }
  for (const LuaTableKeys& t : kCoreTables) {
    if (t.function == function) return &t;
  }
  return nullptr;
}

}  // namespace

std::vector<LuaTableKeys> lua_table_keys() {
  return std::vector<LuaTableKeys>(std::begin(kCoreTables), std::end(kCoreTables));
}

const std::vector<RenamedLuaKey>& renamed_lua_keys() {
  static const std::vector<RenamedLuaKey> renamed = {
      {"coord", "coordinate", "0.5.0"},
      {"moment_coord", "moment_coordinate", "0.5.0"},
  };
  return renamed;
}

std::string closest_key(const std::string& key, const std::vector<std::string>& accepted) {
  std::string best;
  std::size_t best_score = 0;
  for (const std::string& candidate : accepted) {
    // "corod" is "coord" misspelt, the start of "coordinate": one edit, plus one
    // for not being the whole key.
    std::size_t score = edit_distance(key, candidate);
    if (key.size() < candidate.size()) {
      score = std::min(score, edit_distance(key, candidate.substr(0, key.size())) + 1);
    }
    // Of two as close, the one as long as the key: "poinst" is "points", not "point".
    const auto length_gap = [&](const std::string& k) {
      return k.size() > key.size() ? k.size() - key.size() : key.size() - k.size();
    };
    if (best.empty() || score < best_score ||
        (score == best_score && length_gap(candidate) < length_gap(best))) {
      best = candidate;
      best_score = score;
    }
  }
  // More edits than half the key's letters is a different word, not a typo.
  const std::size_t limit = std::max<std::size_t>(1, key.size() / 2);
  return best_score <= limit ? best : std::string();
}

void check_lua_table_keys(lua_State* L, int index, const std::string& function) {
  const LuaTableKeys* table = find_table(L, function);
  if (!table) throw std::logic_error(function + " declares no table keys (LuaTableKeys.h)");
  index = lua_absindex(L, index);
  if (lua_type(L, index) != LUA_TTABLE) {
    throw std::invalid_argument(function + " takes a table {" + joined(table->keys) + "}, not " +
                                luaL_typename(L, index));
  }
  // Every key, then the first bad one in sorted order: the same error every run.
  std::vector<std::string> unknown;
  bool bad_positional = false;
  lua_pushnil(L);
  while (lua_next(L, index) != 0) {
    lua_pop(L, 1);
    if (lua_type(L, -1) == LUA_TSTRING) {
      const std::string key = lua_tostring(L, -1);
      if (std::find(table->keys.begin(), table->keys.end(), key) == table->keys.end()) {
        unknown.push_back(key);
      }
    } else if (!(lua_isinteger(L, -1) && lua_tointeger(L, -1) >= 1 &&
                 lua_tointeger(L, -1) <= table->positional)) {
      bad_positional = true;
    }
  }
  const std::string takes = "; it takes " + joined(table->keys);
  if (!unknown.empty()) {
    const std::string key = *std::min_element(unknown.begin(), unknown.end());
    for (const RenamedLuaKey& r : renamed_lua_keys()) {
      if (key == r.old_key &&
          std::find(table->keys.begin(), table->keys.end(), r.new_key) != table->keys.end()) {
        throw std::invalid_argument(function + ": '" + key + "' is now '" + r.new_key +
                                    "' (Lua API " + r.version + ")");
      }
    }
    const std::string suggestion = closest_key(key, table->keys);
    throw std::invalid_argument(
        function + ": unknown key '" + key + "'" +
        (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)") + takes);
  }
  if (bad_positional) {
    throw std::invalid_argument(function + ": a value without a name" + takes +
                                " (as name = value)");
  }
}

}  // namespace reconsim
