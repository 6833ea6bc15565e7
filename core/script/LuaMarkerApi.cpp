// A model's markers as scripts read them: the named landmarks (the sacroiliac joint,
// the shaft axis) that procedures place cuts and axes by, instead of copying numbers.
#include <stdexcept>
#include <string>
#include <vector>

#include "reconsim/script/LuaBinding.h"

namespace reconsim::lua {

namespace {

struct FoundMarker {
  int segment = -1;
  const Marker* marker = nullptr;
};

// A marker names one point in the model (the joint file's reader checks that), so a
// name finds it whatever segment holds it, before or after an osteotomy.
FoundMarker find_marker(const Model& model, const std::string& name) {
  for (std::size_t s = 0; s < model.segments.size(); ++s) {
    for (const Marker& marker : model.segments[s].markers) {
      if (marker.name == name) return {static_cast<int>(s), &marker};
    }
  }
  throw std::runtime_error("unknown marker '" + name + "'");
}

void push_vector(lua_State* L, const Eigen::Vector3d& v) {
  lua_createtable(L, 3, 0);
  for (int i = 0; i < 3; ++i) {
    lua_pushnumber(L, v[i]);
    lua_rawseti(L, -2, i + 1);
  }
}

}  // namespace

int model_markers(lua_State* L) {
  const Model& model = check_model(L, 1)->model();
  lua_newtable(L);
  lua_Integer n = 0;
  for (const Segment& segment : model.segments) {
    for (const Marker& marker : segment.markers) {
      lua_pushstring(L, marker.name.c_str());
      lua_rawseti(L, -2, ++n);
    }
  }
  return 1;
}

int model_marker(lua_State* L) {
  const Model& model = check_model(L, 1)->model();
  const FoundMarker found = find_marker(model, luaL_checkstring(L, 2));
  lua_createtable(L, 0, 5);
  lua_pushstring(L, model.segments[found.segment].name.c_str());
  lua_setfield(L, -2, "segment");
  push_vector(L, found.marker->position);
  lua_setfield(L, -2, "position");
  lua_pushnumber(L, found.marker->weight);
  lua_setfield(L, -2, "weight");
  lua_pushboolean(L, found.marker->fixed);
  lua_setfield(L, -2, "fixed");
  lua_pushboolean(L, found.marker->hidden);
  lua_setfield(L, -2, "hidden");
  return 1;
}

int model_marker_position(lua_State* L) {
  ScriptModel& m = *check_model(L, 1);
  const FoundMarker found = find_marker(m.model(), luaL_checkstring(L, 2));
  const State& state = m.evaluated_state();
  push_vector(L, state.segment_to_root.at(found.segment).apply(found.marker->position));
  return 1;
}

}  // namespace reconsim::lua
