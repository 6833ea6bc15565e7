#include "cli/CommandLine.h"

#include "cli/Commands.h"
#ifdef RECONSIM_HAVE_RENDER
#include "reconsim/render/lua/LuaRenderLibrary.h"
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

std::vector<LuaLibrary> program_lua_libraries() {
  std::vector<LuaLibrary> libraries;
#ifdef RECONSIM_HAVE_RENDER
  libraries.push_back(render::picture_lua_library());
#endif
  return libraries;
}

std::vector<LuaTableKeys> program_lua_table_keys() {
  std::vector<LuaTableKeys> all = lua_table_keys();
  for (const LuaLibrary& library : program_lua_libraries()) {
    all.insert(all.end(), library.table_keys.begin(), library.table_keys.end());
  }
  return all;
}

}  // namespace reconsim
