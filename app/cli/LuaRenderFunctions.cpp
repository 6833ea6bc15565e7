// rs.render{...} and rs.animate{...}: the render layer's pictures for Lua scripts,
// added to the `reconsim` module through core/script's extension point.
#include "cli/LuaRenderFunctions.h"

#include <lauxlib.h>
#include <lua.h>

#include <memory>
#include <set>
#include <stdexcept>

#include "cli/ModelArguments.h"
#include "render/PrivateDisplay.h"
#include "render/Render.h"
#include "script/LuaExtensions.h"

namespace reconsim {

namespace {

// One private X server for all the pictures of a run (each would otherwise start
// its own); stopped when the program exits.
void ensure_display() {
  static std::unique_ptr<render::PrivateDisplay> display;
  if (!display && !render::PrivateDisplay::display_available()) {
    display = std::make_unique<render::PrivateDisplay>();
  }
}

// The keys of an argument table, checked: a misspelt key is an error, not a
// silently ignored option.
class ArgumentTable {
 public:
  ArgumentTable(lua_State* L, const char* function, std::set<std::string> known)
      : L_(L), function_(function) {
    luaL_checktype(L, 1, LUA_TTABLE);
    lua_pushnil(L);
    while (lua_next(L, 1) != 0) {
      lua_pop(L, 1);
      if (lua_type(L, -1) != LUA_TSTRING || !known.count(lua_tostring(L, -1))) {
        const std::string key = luaL_tolstring(L, -1, nullptr);
        lua_pop(L, 1);
        std::string list;
        for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
        throw std::invalid_argument(std::string(function) + ": unknown option '" + key +
                                    "' (known: " + list + ")");
      }
    }
  }

  bool has(const char* key) const {
    const bool present = lua_getfield(L_, 1, key) != LUA_TNIL;
    lua_pop(L_, 1);
    return present;
  }
  std::string string(const char* key, const std::string& fallback) const {
    if (!has(key)) return fallback;
    lua_getfield(L_, 1, key);
    if (lua_type(L_, -1) != LUA_TSTRING) fail(key, "a string");
    std::string value = lua_tostring(L_, -1);
    lua_pop(L_, 1);
    return value;
  }
  double number(const char* key, double fallback) const {
    if (!has(key)) return fallback;
    lua_getfield(L_, 1, key);
    if (lua_type(L_, -1) != LUA_TNUMBER) fail(key, "a number");
    const double value = lua_tonumber(L_, -1);
    lua_pop(L_, 1);
    return value;
  }
  int integer(const char* key, int fallback) const {
    if (!has(key)) return fallback;
    lua_getfield(L_, 1, key);
    if (!lua_isinteger(L_, -1)) fail(key, "an integer");
    const lua_Integer value = lua_tointeger(L_, -1);
    lua_pop(L_, 1);
    if (value < -(1 << 30) || value > (1 << 30)) fail(key, "a reasonable integer");
    return static_cast<int>(value);
  }
  bool boolean(const char* key, bool fallback) const {
    if (!has(key)) return fallback;
    lua_getfield(L_, 1, key);
    if (lua_type(L_, -1) != LUA_TBOOLEAN) fail(key, "true or false");
    const bool value = lua_toboolean(L_, -1);
    lua_pop(L_, 1);
    return value;
  }
  std::vector<std::string> strings(const char* key) const {
    std::vector<std::string> items;
    if (!has(key)) return items;
    lua_getfield(L_, 1, key);
    if (lua_type(L_, -1) == LUA_TSTRING) {  // one name alone
      items.emplace_back(lua_tostring(L_, -1));
    } else if (lua_type(L_, -1) == LUA_TTABLE) {
      const lua_Integer n = luaL_len(L_, -1);
      for (lua_Integer i = 1; i <= n; ++i) {
        lua_geti(L_, -1, i);
        if (lua_type(L_, -1) != LUA_TSTRING) fail(key, "a list of names");
        items.emplace_back(lua_tostring(L_, -1));
        lua_pop(L_, 1);
      }
    } else {
      fail(key, "a name or a list of names");
    }
    lua_pop(L_, 1);
    return items;
  }
  LuaModelView model() const {
    if (lua_getfield(L_, 1, "model") == LUA_TNIL) {
      lua_pop(L_, 1);
      throw std::invalid_argument(function_ + ": needs model = a model (rs.load_default())");
    }
    LuaModelView view = check_lua_model(L_, lua_gettop(L_));
    lua_pop(L_, 1);
    return view;
  }

 private:
  [[noreturn]] void fail(const char* key, const char* what) const {
    throw std::invalid_argument(function_ + ": " + key + " must be " + what);
  }

  lua_State* L_;
  std::string function_;
};

const std::set<std::string> kPictureKeys = {
    "model",       "view",      "width",      "height",          "color_by",
    "highlight",   "wireframe", "show_bones", "show_points",     "show_frames",
    "show_floor",  "show_joint_axes",         "geometry_path"};

render::RenderOptions picture_options(lua_State* L, const ArgumentTable& args) {
  render::RenderOptions o;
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
  for (const std::string& folder : args.strings("geometry_path")) {
    o.geometry_path.push_back(lua_readable_path(L, folder));
  }
  return o;
}

void print_warnings(const render::RenderResult& result) {
  for (const std::string& w : result.warnings) lua_writestringerror("%s\n", w.c_str());
}

int lua_render(lua_State* L) {
  std::set<std::string> keys = kPictureKeys;
  keys.insert("file");
  const ArgumentTable args(L, "rs.render", keys);
  const LuaModelView view = args.model();
  if (!args.has("file")) throw std::invalid_argument("rs.render: needs file = \"out/NAME.png\"");
  const std::string file = lua_writable_path(L, args.string("file", ""));
  const render::RenderOptions options = picture_options(L, args);
  render::validate_options(options, view.model);
  ensure_display();
  print_warnings(render::render_image(*view.model, *view.pose, view.folder, options, file));
  lua_pushstring(L, file.c_str());
  return 1;
}

int lua_animate(lua_State* L) {
  std::set<std::string> keys = kPictureKeys;
  keys.insert({"out", "coord", "from", "to", "frames", "format", "fps"});
  const ArgumentTable args(L, "rs.animate", keys);
  const LuaModelView view = args.model();
  if (!args.has("out")) throw std::invalid_argument("rs.animate: needs out = a folder or a .ogv");
  if (!args.has("coord")) throw std::invalid_argument("rs.animate: needs coord = NAME");
  if (!args.has("from") || !args.has("to")) {
    throw std::invalid_argument("rs.animate: needs from = and to = (degrees or metres)");
  }
  const std::string out = lua_writable_path(L, args.string("out", ""));
  render::AnimationOptions animation;
  animation.coordinate = args.string("coord", "");
  const int c = view.model->find_coordinate(animation.coordinate);
  if (c < 0) throw std::invalid_argument("unknown coordinate '" + animation.coordinate + "'");
  const Coordinate& coordinate = view.model->coordinates[c];
  animation.from = coordinate_from_user(coordinate, args.number("from", 0));
  animation.to = coordinate_from_user(coordinate, args.number("to", 0));
  animation.frames = args.integer("frames", animation.frames);
  animation.frames_per_second = args.integer("fps", animation.frames_per_second);
  const bool movie = out.size() > 4 && out.compare(out.size() - 4, 4, ".ogv") == 0;
  animation.format = args.string("format", movie ? "ogv" : "png");
  const render::RenderOptions options = picture_options(L, args);
  render::validate_options(options, view.model);
  ensure_display();
  const render::RenderResult result =
      render::render_animation(*view.model, *view.pose, view.folder, options, animation, out);
  print_warnings(result);
  lua_createtable(L, static_cast<int>(result.files.size()), 0);
  for (std::size_t i = 0; i < result.files.size(); ++i) {
    lua_pushstring(L, result.files[i].c_str());
    lua_seti(L, -2, static_cast<lua_Integer>(i + 1));
  }
  return 1;
}

}  // namespace

void add_render_lua_functions() {
  add_lua_module_function("render", protect_lua_call<lua_render>);
  add_lua_module_function("animate", protect_lua_call<lua_animate>);
}

}  // namespace reconsim
