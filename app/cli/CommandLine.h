// The whole `reconsim` command line, built in one place: main() parses it, and the
// tests walk it (every flag is in docs/glossary.md).
#pragma once

#include <CLI/CLI.hpp>
#include <vector>

#include "reconsim/script/LuaLibrary.h"

namespace reconsim {

// Every subcommand this build has on `app`; each sets `status` when it runs.
void add_all_commands(CLI::App& app, int& status);

// The Lua libraries `reconsim run` opens for its scripts beside the core's functions:
// with the render layer, the pictures (rs.render, rs.animate, rs.plot).
std::vector<LuaLibrary> program_lua_libraries();

// Every table of options a script of `reconsim run` can pass: the core's and those of
// program_lua_libraries() (LuaTableKeys.h).
std::vector<LuaTableKeys> program_lua_table_keys();

}  // namespace reconsim
