# The tool plugins: one folder each, every one a MODULE library in the build's
# plugin folder (where the host finds them), built with the same helper a third
# party uses against the installed SDK.
include(${PROJECT_SOURCE_DIR}/cmake/ReconSimPlugin.cmake)
# Installed plugins find the SDK two folders up (lib/reconsim/plugins -> lib).
set(CMAKE_INSTALL_RPATH "$ORIGIN/../..")

add_subdirectory(viewer)
add_subdirectory(example_moment_table)
