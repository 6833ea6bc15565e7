// reconsim: the command-line entry point (usable without a display).
#include <iostream>

#include "cli/Commands.h"
#ifdef RECONSIM_HAVE_RENDER
#include "cli/LuaRenderFunctions.h"
#endif

int main(int argc, char** argv) {
  CLI::App app{"ReconSim: design musculoskeletal surgery on SIMM models", "reconsim"};
  app.require_subcommand(1);
  int status = 0;
  reconsim::add_info_command(app, status);
  reconsim::add_check_command(app, status);
  reconsim::add_convert_command(app, status);
  reconsim::add_eval_command(app, status);
  reconsim::add_sweep_command(app, status);
  reconsim::add_run_command(app, status);
#ifdef RECONSIM_HAVE_RENDER
  reconsim::add_render_command(app, status);
  reconsim::add_animate_command(app, status);
  reconsim::add_render_lua_functions();
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  }
  return status;
}
