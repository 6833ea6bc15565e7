// reconsim: the command-line entry point (usable without a display). With no
// command, or `gui`, it opens the graphical host instead.
#include <cstring>
#include <iostream>
#include <set>
#include <string>

#include "cli/CommandLine.h"
#ifdef RECONSIM_HAVE_GUI
#include "gui/GuiMain.h"
#endif

namespace {

// Whether the arguments name no command-line command: then they are the host's
// (`reconsim`, `reconsim gui ...`, `reconsim model.jnt --plugin-path ...`).
bool wants_gui(int argc, char** argv, const std::set<std::string>& commands) {
  if (argc < 2) return true;
  const std::string first = argv[1];
  if (first == "gui") return true;
  if (first == "-h" || first == "--help" || first == "--version") return false;
  return commands.count(first) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ReconSim: design musculoskeletal surgery on SIMM models", "reconsim"};
  app.footer("With no command (or `reconsim gui [MODEL...]`) the graphical host opens.");
  int status = 0;
  reconsim::add_all_commands(app, status);
#ifdef RECONSIM_HAVE_GUI
  std::set<std::string> commands;
  for (const CLI::App* sub : app.get_subcommands({})) commands.insert(sub->get_name());
  if (wants_gui(argc, argv, commands)) {
    // `reconsim gui ARGS` and `reconsim ARGS` take the same arguments.
    const int skip = argc >= 2 && std::strcmp(argv[1], "gui") == 0 ? 1 : 0;
    argv[skip] = argv[0];
    return reconsim::gui::runGui(argc - skip, argv + skip);
  }
#endif
  app.require_subcommand(1);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  }
  return status;
}
