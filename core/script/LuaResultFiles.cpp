// reconsim.write_csv and reconsim.write_json: result files, the same bytes for the
// same values.
#include <algorithm>
#include <filesystem>
#include <sstream>

#include "reconsim/io/AtomicFile.h"
#include "reconsim/io/Csv.h"
#include "reconsim/io/NumberFormat.h"
#include "reconsim/script/LuaBinding.h"
#include "reconsim/script/ScriptRunner.h"

namespace reconsim::lua {

// A result table as CSV: its `x` column, then `y`, then each of `curves`.
int write_csv(lua_State* L) {
  const std::string path = lua_path_argument(L, 1, /*for_writing=*/true);
  luaL_checktype(L, 2, LUA_TTABLE);
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  auto read_column = [&](const char* name) {
    std::vector<double> values;
    const lua_Integer n = luaL_len(L, -1);
    for (lua_Integer i = 1; i <= n; ++i) {
      lua_geti(L, -1, i);
      values.push_back(luaL_checknumber(L, -1));
      lua_pop(L, 1);
    }
    names.emplace_back(name);
    columns.push_back(std::move(values));
  };
  for (const char* key : {"x", "y"}) {
    if (lua_getfield(L, 2, key) == LUA_TTABLE) read_column(key);
    lua_pop(L, 1);
  }
  if (lua_getfield(L, 2, "curves") == LUA_TTABLE) {
    // Curves in name order, so that the file is the same every run.
    std::vector<std::string> keys;
    lua_pushnil(L);
    while (lua_next(L, -2)) {
      lua_pop(L, 1);
      if (lua_type(L, -1) == LUA_TSTRING) keys.emplace_back(lua_tostring(L, -1));
    }
    std::sort(keys.begin(), keys.end());
    for (const std::string& key : keys) {
      lua_getfield(L, -1, key.c_str());
      read_column(key.c_str());
      lua_pop(L, 1);
    }
  }
  lua_pop(L, 1);
  if (columns.empty()) throw std::runtime_error("write_csv needs a table with x, y or curves");
  std::ostringstream out;
  out << csv_row(names) << "\n";  // a curve's name may hold a comma or a quote
  std::size_t rows = 0;
  for (const auto& column : columns) rows = std::max(rows, column.size());
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      out << (c ? "," : "") << (r < columns[c].size() ? format_number(columns[c][r]) : "");
    }
    out << "\n";
  }
  write_file_atomically(path, out.str());
  return 0;
}

// Any table of numbers, strings, booleans and tables as JSON, keys sorted.
namespace {

void write_json_value(lua_State* L, int index, std::ostream& out, int depth) {
  if (depth > 64) luaL_error(L, "write_json: tables nested too deeply (or a cycle)");
  index = lua_absindex(L, index);
  switch (lua_type(L, index)) {
    case LUA_TNUMBER:
      out << format_number(lua_tonumber(L, index));
      return;
    case LUA_TBOOLEAN:
      out << (lua_toboolean(L, index) ? "true" : "false");
      return;
    case LUA_TSTRING: {
      out << '"';
      for (const char c : std::string(lua_tostring(L, index))) {
        if (c == '"' || c == '\\')
          out << '\\' << c;
        else if (c == '\n')
          out << "\\n";
        else if (static_cast<unsigned char>(c) < 0x20)
          out << "\\u00"
              << "0123456789abcdef"[c >> 4] << "0123456789abcdef"[c & 15];
        else
          out << c;
      }
      out << '"';
      return;
    }
    case LUA_TTABLE: {
      const lua_Integer n = luaL_len(L, index);
      std::vector<std::string> keys;
      lua_pushnil(L);
      while (lua_next(L, index)) {
        lua_pop(L, 1);
        if (lua_type(L, -1) == LUA_TSTRING) keys.emplace_back(lua_tostring(L, -1));
      }
      if (keys.empty()) {  // an array (or empty)
        out << "[";
        for (lua_Integer i = 1; i <= n; ++i) {
          lua_geti(L, index, i);
          if (i > 1) out << ",";
          write_json_value(L, -1, out, depth + 1);
          lua_pop(L, 1);
        }
        out << "]";
        return;
      }
      std::sort(keys.begin(), keys.end());
      out << "{";
      for (std::size_t k = 0; k < keys.size(); ++k) {
        lua_getfield(L, index, keys[k].c_str());
        lua_pushstring(L, keys[k].c_str());
        out << (k ? "," : "");
        write_json_value(L, -1, out, depth + 1);
        out << ":";
        lua_pop(L, 1);
        write_json_value(L, -1, out, depth + 1);
        lua_pop(L, 1);
      }
      out << "}";
      return;
    }
    case LUA_TNIL:
      out << "null";
      return;
    default:
      luaL_error(L, "write_json: cannot write a %s", luaL_typename(L, index));
  }
}

}  // namespace

int write_json(lua_State* L) {
  const std::string path = lua_path_argument(L, 1, /*for_writing=*/true);
  luaL_checkany(L, 2);
  std::ostringstream out;
  write_json_value(L, 2, out, 0);
  out << "\n";
  write_file_atomically(path, out.str());
  return 0;
}

}  // namespace reconsim::lua
