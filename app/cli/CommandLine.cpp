#include "cli/CommandLine.h"

#include "cli/Commands.h"
#include "cli/LuaMotionFunctions.h"
#ifdef RECONSIM_HAVE_RENDER
#include "cli/LuaRenderFunctions.h"
#endif

namespace reconsim {

void add_all_commands(CLI::App& app, int& status) {
  add_info_command(app, status);
  add_check_command(app, status);
  add_convert_command(app, status);
  add_eval_command(app, status);
  add_sweep_command(app, status);
  add_run_command(app, status);
  add_motion_command(app, status);
#ifdef RECONSIM_HAVE_RENDER
  add_render_command(app, status);
  add_animate_command(app, status);
#endif
#ifdef RECONSIM_HAVE_GUI
  add_plugins_command(app, status);
#endif
}

void add_program_lua_functions() {
  add_motion_lua_functions();
#ifdef RECONSIM_HAVE_RENDER
  add_render_lua_functions();
#endif
}

}  // namespace reconsim
