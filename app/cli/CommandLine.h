// The whole `reconsim` command line, built in one place: main() parses it, and the
// tests walk it (every flag is in docs/glossary.md).
#pragma once

#include <CLI/CLI.hpp>

namespace reconsim {

// Every subcommand this build has on `app`; each sets `status` when it runs.
void add_all_commands(CLI::App& app, int& status);

// The functions the program adds to the scripts' `reconsim` module (rs.motion, and
// with the render layer rs.render, rs.animate, rs.plot, rs.plot_data), with their
// table keys (LuaTableKeys.h). Call before running scripts.
void add_program_lua_functions();

}  // namespace reconsim
