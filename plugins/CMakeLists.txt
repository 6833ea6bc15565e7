# The tool plugins: one folder each, every one a MODULE library in the build's
# plugin folder (where the host finds them), built with the same helper a third
# party uses against the installed SDK.
include(${PROJECT_SOURCE_DIR}/cmake/ReconSimPlugin.cmake)
# Installed plugins find the SDK two folders up (lib/reconsim/plugins -> lib).
set(CMAKE_INSTALL_RPATH "$ORIGIN/../..")

# Every folder here with a CMakeLists.txt is a tool (so adding a tool touches no
# shared file).
file(GLOB _tool_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(_list ${_tool_lists})
  get_filename_component(_folder ${_list} DIRECTORY)
  add_subdirectory(${_folder})
endforeach()
