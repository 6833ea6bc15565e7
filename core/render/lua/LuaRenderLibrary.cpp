#include "reconsim/render/lua/LuaRenderLibrary.h"

#include <memory>

#include "reconsim/render/PrivateDisplay.h"
#include "reconsim/render/lua/LuaPictureFunctions.h"
#include "reconsim/script/LuaExtensions.h"

namespace reconsim::render {

namespace lua {

void ensure_display() {
  // One private X server for all the pictures of a run; stopped when the program exits.
  static std::unique_ptr<PrivateDisplay> display;
  if (!display && !PrivateDisplay::display_available()) {
    display = std::make_unique<PrivateDisplay>();
  }
}

}  // namespace lua

LuaLibrary picture_lua_library() {
  LuaLibrary library;
  library.functions = {{"render", protect_lua_call<lua::render>},
                       {"animate", protect_lua_call<lua::animate>},
                       {"plot", protect_lua_call<lua::plot>}};
  library.table_keys = lua::picture_table_keys();
  library.table_keys.push_back(lua::plot_table_keys());
  library.plot_files = &lua::kPlotFileWriter;
  return library;
}

}  // namespace reconsim::render
