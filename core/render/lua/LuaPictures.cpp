// rs.render{...} and rs.animate{...}: the render layer's pictures of a model for Lua
// scripts (docs/lua-api.md, "Pictures").
#include <lauxlib.h>
#include <lua.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "reconsim/model/Units.h"
#include "reconsim/render/Render.h"
#include "reconsim/render/lua/LuaPictureFunctions.h"
#include "reconsim/script/LuaArgumentTable.h"
#include "reconsim/script/LuaExtensions.h"

namespace reconsim::render::lua {

namespace {

// How rs.render and rs.animate draw (docs/glossary.md).
const std::vector<std::string> kPictureKeys = {
    "view",       "width",       "height",     "color_by",        "highlight",
    "wireframe",  "show_bones",  "show_points", "show_frames",    "show_floor",
    "show_joint_axes", "show_wraps", "hide_wraps", "geometry_path"};

std::vector<std::string> with(std::vector<std::string> keys, const std::vector<std::string>& more) {
  keys.insert(keys.end(), more.begin(), more.end());
  return keys;
}

RenderOptions picture_options(lua_State* L, const LuaArgumentTable& args) {
  RenderOptions o;
  o.view = args.string("view", o.view);
  o.width = args.integer("width", o.width);
  o.height = args.integer("height", o.height);
  o.color_by = args.string("color_by", o.color_by);
  o.highlight = args.strings("highlight");
  o.wireframe = args.boolean("wireframe", o.wireframe);
  o.show_bones = args.boolean("show_bones", o.show_bones);
  o.show_points = args.boolean("show_points", o.show_points);
  o.show_frames = args.boolean("show_frames", o.show_frames);
  o.show_floor = args.boolean("show_floor", o.show_floor);
  o.show_joint_axes = args.boolean("show_joint_axes", o.show_joint_axes);
  o.show_wraps = args.boolean("show_wraps", o.show_wraps);
  o.hide_wraps = args.strings("hide_wraps");
  for (const std::string& folder : args.strings("geometry_path")) {
    o.geometry_path.push_back(lua_readable_path(L, folder));
  }
  return o;
}

void print_warnings(const RenderResult& result) {
  for (const std::string& w : result.warnings) lua_writestringerror("%s\n", w.c_str());
}

}  // namespace

int render(lua_State* L) {
  const LuaArgumentTable args(L, "rs.render");
  const LuaModelView view = args.model();
  if (!args.has("file")) throw std::invalid_argument("rs.render: needs file = \"out/NAME.png\"");
  const std::string file = lua_writable_path(L, args.string("file", ""));
  const RenderOptions options = picture_options(L, args);
  validate_options(options, view.model);
  ensure_display();
  print_warnings(render_image(*view.model, *view.pose, view.folder, options, file));
  lua_pushstring(L, file.c_str());
  return 1;
}

int animate(lua_State* L) {
  const LuaArgumentTable args(L, "rs.animate");
  const LuaModelView view = args.model();
  if (!args.has("out")) throw std::invalid_argument("rs.animate: needs out = a folder or a .ogv");
  if (!args.has("coordinate")) {
    throw std::invalid_argument("rs.animate: needs coordinate = NAME");
  }
  if (!args.has("from") || !args.has("to")) {
    throw std::invalid_argument("rs.animate: needs from = and to = (degrees or metres)");
  }
  const std::string out = lua_writable_path(L, args.string("out", ""));
  AnimationOptions animation;
  animation.coordinate = args.string("coordinate", "");
  const int c = view.model->find_coordinate(animation.coordinate);
  if (c < 0) throw std::invalid_argument("unknown coordinate '" + animation.coordinate + "'");
  const Coordinate& coordinate = view.model->coordinates[c];
  animation.from = coordinate_from_user(coordinate, args.number("from", 0));
  animation.to = coordinate_from_user(coordinate, args.number("to", 0));
  animation.frames = args.integer("frames", animation.frames);
  animation.frames_per_second = args.integer("fps", animation.frames_per_second);
  const bool movie = out.size() > 4 && out.compare(out.size() - 4, 4, ".ogv") == 0;
  animation.format = args.string("format", movie ? "ogv" : "png");
  const RenderOptions options = picture_options(L, args);
  validate_options(options, view.model);
  ensure_display();
  const RenderResult result =
      render_animation(*view.model, *view.pose, view.folder, options, animation, out);
  print_warnings(result);
  lua_createtable(L, static_cast<int>(result.files.size()), 0);
  for (std::size_t i = 0; i < result.files.size(); ++i) {
    lua_pushstring(L, result.files[i].c_str());
    lua_seti(L, -2, static_cast<lua_Integer>(i + 1));
  }
  return 1;
}

std::vector<LuaTableKeys> picture_table_keys() {
  return {
      {"rs.render", with({"model", "file"}, kPictureKeys)},
      {"rs.animate", with({"model", "coordinate", "from", "to", "out", "frames", "format", "fps"},
                          kPictureKeys)}};
}

}  // namespace reconsim::render::lua
