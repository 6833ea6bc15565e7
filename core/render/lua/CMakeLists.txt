# reconsim_render_lua: the picture library of the Lua API (LuaRenderLibrary.h).
file(GLOB RECONSIM_RENDER_LUA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(reconsim_render_lua ${RECONSIM_RENDER_LUA_SOURCES})
target_include_directories(reconsim_render_lua PUBLIC ${RECONSIM_CORE_INCLUDE_DIR})
target_include_directories(reconsim_render_lua PRIVATE ${LUA_INCLUDE_DIR})
target_link_libraries(reconsim_render_lua PUBLIC reconsim_render reconsim_script
                      PRIVATE ${LUA_CXX_LIBRARY})
