find_package(CLI11 REQUIRED)

# The command-line front end; works without a display.
add_library(reconsim_cli STATIC
  common/ResourcePaths.cpp
  cli/CommandLine.cpp
  cli/InfoCommand.cpp
  cli/PrintError.cpp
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
# Motions (reconsim motion, animate --motion): core/plot's series; plotted with the render
# layer when it is built.
target_sources(reconsim_cli PRIVATE cli/MotionArguments.cpp cli/MotionCommand.cpp)
target_link_libraries(reconsim_cli PUBLIC reconsim_plot)
# Pictures (reconsim render/animate) with the render layer, and for `reconsim run` the
# picture library of the Lua API (rs.render, rs.animate, rs.plot), which it opens for
# its scripts.
if(TARGET reconsim_render)
  target_sources(reconsim_cli PRIVATE cli/RenderCommand.cpp)
  target_link_libraries(reconsim_cli PUBLIC reconsim_render reconsim_render_lua)
  target_compile_definitions(reconsim_cli PUBLIC RECONSIM_HAVE_RENDER)
endif()

add_executable(reconsim main.cpp)
add_dependencies(reconsim reconsim_resources)
install(TARGETS reconsim RUNTIME DESTINATION bin)

if(NOT RECONSIM_BUILD_GUI)
  target_link_libraries(reconsim PRIVATE reconsim_cli)
  return()
endif()

include(GNUInstallDirs)
# Where built plugins go in the build tree, and where they are installed: the host
# looks in <its folder>/../lib/reconsim/plugins, which is both.
set(RECONSIM_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib/reconsim/plugins CACHE INTERNAL "")
set(RECONSIM_INSTALL_PLUGINDIR ${CMAKE_INSTALL_LIBDIR}/reconsim/plugins CACHE INTERNAL "")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# The tool-plugin API's version, set here only: it makes reconsim/sdk/SdkVersion.h
# (what the host checks a plugin's "api_version" against), the SDK library's version
# and soname, and the CMake package's version. (Cached so that tests/sdk sees it.)
set(RECONSIM_SDK_API_VERSION 1.2 CACHE INTERNAL "the tool-plugin API's MAJOR.MINOR")
string(REPLACE "." ";" _api_parts ${RECONSIM_SDK_API_VERSION})
list(GET _api_parts 0 _api_major)
list(GET _api_parts 1 _api_minor)
set(RECONSIM_SDK_API_MAJOR ${_api_major} CACHE INTERNAL "")
set(RECONSIM_SDK_API_MINOR ${_api_minor} CACHE INTERNAL "")
set(RECONSIM_SDK_GENERATED_INCLUDE_DIR ${CMAKE_CURRENT_BINARY_DIR}/sdk-include)
configure_file(sdk/SdkVersion.h.in ${RECONSIM_SDK_GENERATED_INCLUDE_DIR}/reconsim/sdk/SdkVersion.h
               @ONLY)

# reconsim_sdk: the tool-plugin SDK. A shared library holding the moc of the SDK's
# QObjects and, whole, the core static libraries, so that the host and every
# plugin use one copy of the model code. Versioned with the tool API.
#
# An installed consumer links the SDK alone (the core's code is inside it) and gets
# from it the installed headers and what they need: Qt, Eigen, and VTK's data model
# for render/BoneGeometry.h. In the build tree the core archives also follow the SDK
# on each consumer's link line ($<BUILD_INTERFACE>, so the export leaves them out),
# which keeps the SDK ahead of any archive that the host's own libraries bring:
# the linker then takes the core from the SDK and pulls no second copy of it (with
# its own globals) into the program.
set(RECONSIM_CORE_LIBRARIES reconsim_model reconsim_io reconsim_surgery reconsim_script
    reconsim_plot reconsim_render)
add_library(reconsim_sdk SHARED sdk/ModelSession.cpp
  sdk/reconsim/sdk/ModelSession.h sdk/reconsim/sdk/ModelChange.h sdk/reconsim/sdk/ToolPlugin.h
  ${RECONSIM_SDK_GENERATED_INCLUDE_DIR}/reconsim/sdk/SdkVersion.h sdk/reconsim/sdk/SdkExport.h
  sdk/ToolWidgets.cpp sdk/reconsim/sdk/ToolWidgets.h)
add_library(ReconSim::sdk ALIAS reconsim_sdk)
set_target_properties(reconsim_sdk PROPERTIES
  AUTOMOC ON
  EXPORT_NAME sdk
  VERSION ${RECONSIM_SDK_API_VERSION}.0
  SOVERSION ${RECONSIM_SDK_API_MAJOR}
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
target_include_directories(reconsim_sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/sdk>
  $<BUILD_INTERFACE:${RECONSIM_SDK_GENERATED_INCLUDE_DIR}>
  $<BUILD_INTERFACE:${RECONSIM_CORE_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(reconsim_sdk PUBLIC cxx_std_17)
target_link_libraries(reconsim_sdk
  PUBLIC Qt5::Core Qt5::Gui Qt5::Widgets Eigen3::Eigen VTK::CommonCore VTK::CommonDataModel)
foreach(lib ${RECONSIM_CORE_LIBRARIES})
  target_link_libraries(reconsim_sdk PUBLIC $<BUILD_INTERFACE:${lib}>)
endforeach()
# Every object of the core archives goes in, not only those the SDK calls: the
# plugins call the rest.
set(_whole "")
foreach(lib ${RECONSIM_CORE_LIBRARIES})
  list(APPEND _whole $<TARGET_FILE:${lib}>)
endforeach()
target_link_options(reconsim_sdk PRIVATE -Wl,--whole-archive ${_whole} -Wl,--no-whole-archive)
install(TARGETS reconsim_sdk EXPORT ReconSimTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# The host's logic (documents, undo, plugins, recovery): no windows, so the tests
# and `reconsim plugins` use it without a display.
add_library(reconsim_host_logic STATIC
  gui/logic/ActiveSession.cpp gui/logic/DocumentSession.cpp gui/logic/OperationCommand.cpp
  common/PluginRegistry.cpp gui/logic/ProblemLog.cpp gui/logic/RecoveryStore.cpp
  gui/logic/Workspace.cpp)
set_target_properties(reconsim_host_logic PROPERTIES AUTOMOC ON)
target_include_directories(reconsim_host_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(reconsim_host_logic PUBLIC reconsim_sdk)
target_compile_definitions(reconsim_host_logic PRIVATE
  RECONSIM_INSTALLED_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${RECONSIM_INSTALL_PLUGINDIR}")

# The host's widgets: main window, model browser, dialogs.
add_library(reconsim_gui STATIC
  gui/GuiMain.cpp gui/widgets/MainWindow.cpp gui/widgets/ModelBrowser.cpp
  gui/widgets/PluginsDialog.cpp gui/widgets/LuaConsole.cpp gui/logic/DocumentScript.cpp
  gui/logic/ProcedureExport.cpp)
set_target_properties(reconsim_gui PROPERTIES AUTOMOC ON)
target_link_libraries(reconsim_gui PUBLIC reconsim_host_logic reconsim_cli reconsim_render_lua
                      VTK::GUISupportQt)
target_compile_definitions(reconsim_gui PRIVATE RECONSIM_VERSION="${PROJECT_VERSION}")

target_sources(reconsim_cli PRIVATE cli/PluginsCommand.cpp)
target_link_libraries(reconsim_cli PUBLIC reconsim_host_logic)
target_compile_definitions(reconsim_cli PUBLIC RECONSIM_HAVE_GUI)

# The SDK first, so that the core comes from it and not from the archives.
target_link_libraries(reconsim PRIVATE reconsim_sdk reconsim_gui reconsim_cli)
set_target_properties(reconsim PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# The installed SDK: the headers a plugin needs (cmake/ReconSimSdkHeaders.cmake
# works them out at install time), the library, and the CMake package with the
# exported target ReconSim::sdk.
install(CODE "include(\"${PROJECT_SOURCE_DIR}/cmake/ReconSimSdkHeaders.cmake\")
reconsim_install_sdk_headers(\"${PROJECT_SOURCE_DIR}\" \"${RECONSIM_SDK_GENERATED_INCLUDE_DIR}\"
  \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_INCLUDEDIR}\")")
include(CMakePackageConfigHelpers)
set(_cmakedir ${CMAKE_INSTALL_LIBDIR}/cmake/ReconSim)
install(EXPORT ReconSimTargets NAMESPACE ReconSim:: DESTINATION ${_cmakedir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ReconSimConfig.cmake.in
  ${CMAKE_BINARY_DIR}/cmake/ReconSimConfig.cmake
  INSTALL_DESTINATION ${_cmakedir}
  PATH_VARS RECONSIM_INSTALL_PLUGINDIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/ReconSimConfigVersion.cmake
  VERSION ${RECONSIM_SDK_API_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake/ReconSimConfig.cmake
              ${CMAKE_BINARY_DIR}/cmake/ReconSimConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/ReconSimPlugin.cmake
        DESTINATION ${_cmakedir})
