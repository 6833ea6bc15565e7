// The subcommands of `reconsim`. Each registers its options on the CLI11 app and
// returns the exit status it ran with through `status`.
#pragma once

#include <CLI/CLI.hpp>

namespace reconsim {

void add_info_command(CLI::App& app, int& status);
void add_check_command(CLI::App& app, int& status);
void add_convert_command(CLI::App& app, int& status);
void add_eval_command(CLI::App& app, int& status);
void add_sweep_command(CLI::App& app, int& status);
void add_run_command(CLI::App& app, int& status);
void add_motion_command(CLI::App& app, int& status);
// With the render layer (RECONSIM_HAVE_RENDER):
void add_render_command(CLI::App& app, int& status);
void add_animate_command(CLI::App& app, int& status);
void add_plugins_command(CLI::App& app, int& status);

// Prints an error once, "reconsim: error: MESSAGE" (a reader's ParseError as the
// compiler-style line it is); used by every command. See PrintError.cpp.
void print_error(const std::exception& error);

}  // namespace reconsim
