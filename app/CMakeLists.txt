find_package(CLI11 REQUIRED)

# The command-line front end; works without a display.
add_library(reconsim_cli STATIC
  cli/ResourcePaths.cpp
  cli/InfoCommand.cpp
  cli/CheckCommand.cpp
  cli/ConvertCommand.cpp
  cli/EvalCommand.cpp
  cli/SweepCommand.cpp
  cli/ModelArguments.cpp
  cli/ModelJson.cpp
  cli/RunCommand.cpp)
target_include_directories(reconsim_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(reconsim_cli PUBLIC reconsim_io reconsim_script nlohmann_json::nlohmann_json
                      CLI11::CLI11)
# Pictures (reconsim render/animate, rs.render/rs.animate) with the render layer.
if(TARGET reconsim_render)
  target_sources(reconsim_cli PRIVATE cli/RenderCommand.cpp cli/LuaRenderFunctions.cpp)
  target_include_directories(reconsim_cli PRIVATE ${LUA_INCLUDE_DIR})
  target_link_libraries(reconsim_cli PUBLIC reconsim_render)
  target_compile_definitions(reconsim_cli PUBLIC RECONSIM_HAVE_RENDER)
endif()

add_executable(reconsim main.cpp)
target_link_libraries(reconsim PRIVATE reconsim_cli)
add_dependencies(reconsim reconsim_resources)
install(TARGETS reconsim RUNTIME DESTINATION bin)
