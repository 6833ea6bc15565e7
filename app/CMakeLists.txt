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
set(RECONSIM_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR})
set(RECONSIM_SDK_API_VERSION 1.2)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# reconsim_sdk: the tool-plugin SDK. A shared library holding the moc of the SDK's
# QObjects and, whole, the core static libraries, so that the host and every
# plugin use one copy of the model code. Versioned with the tool API.
set(RECONSIM_CORE_LIBRARIES reconsim_model reconsim_io reconsim_surgery reconsim_script
    reconsim_plot reconsim_render)
add_library(reconsim_sdk SHARED sdk/ModelSession.cpp
  sdk/reconsim/sdk/ModelSession.h sdk/reconsim/sdk/ModelChange.h sdk/reconsim/sdk/ToolPlugin.h
  sdk/reconsim/sdk/SdkVersion.h sdk/reconsim/sdk/SdkExport.h)
target_sources(reconsim_sdk PRIVATE sdk/ToolWidgets.cpp sdk/reconsim/sdk/ToolWidgets.h)
add_library(ReconSim::sdk ALIAS reconsim_sdk)
set_target_properties(reconsim_sdk PROPERTIES
  AUTOMOC ON
  VERSION ${RECONSIM_SDK_API_VERSION}.0
  SOVERSION 1
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
target_include_directories(reconsim_sdk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/sdk)
target_link_libraries(reconsim_sdk PUBLIC Qt5::Core Qt5::Gui Qt5::Widgets ${RECONSIM_CORE_LIBRARIES})
# Every object of the core archives goes in, not only those the SDK calls: the
# plugins call the rest. (The archives also follow on consumers' link lines, but
# the shared library comes first and already defines everything.)
set(_whole "")
foreach(lib ${RECONSIM_CORE_LIBRARIES})
  list(APPEND _whole $<TARGET_FILE:${lib}>)
endforeach()
target_link_options(reconsim_sdk PRIVATE -Wl,--whole-archive ${_whole} -Wl,--no-whole-archive)
install(TARGETS reconsim_sdk LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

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

# The installed SDK: headers, the library, and the CMake package.
install(DIRECTORY sdk/reconsim DESTINATION ${RECONSIM_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
foreach(part model io surgery plot render script)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/${part} DESTINATION ${RECONSIM_INSTALL_INCLUDEDIR}/reconsim
          FILES_MATCHING PATTERN "*.h")
endforeach()
include(CMakePackageConfigHelpers)
set(RECONSIM_SDK_FILE_NAME libreconsim_sdk.so.${RECONSIM_SDK_API_VERSION}.0)
set(RECONSIM_SDK_SONAME libreconsim_sdk.so.1)
set(RECONSIM_INSTALL_LIBDIR ${CMAKE_INSTALL_LIBDIR})
set(_cmakedir ${CMAKE_INSTALL_LIBDIR}/cmake/ReconSim)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ReconSimConfig.cmake.in
  ${CMAKE_BINARY_DIR}/cmake/ReconSimConfig.cmake
  INSTALL_DESTINATION ${_cmakedir}
  PATH_VARS RECONSIM_INSTALL_INCLUDEDIR RECONSIM_INSTALL_LIBDIR RECONSIM_INSTALL_PLUGINDIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/ReconSimConfigVersion.cmake
  VERSION ${RECONSIM_SDK_API_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake/ReconSimConfig.cmake
              ${CMAKE_BINARY_DIR}/cmake/ReconSimConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/ReconSimPlugin.cmake
        DESTINATION ${_cmakedir})
