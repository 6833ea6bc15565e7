# The SDK (label "sdk"): the host's check of a plugin's API version, the order and
# freshness of the session's signals that docs/plugins.md describes, and the
# installed SDK, of which every header compiles on its own out of tree against
# find_package(ReconSim). (The example plugin built the same way is tests/gui's
# gui.sdk.out_of_tree_example.)
if(NOT TARGET reconsim_sdk)  # RECONSIM_BUILD_GUI=OFF: no SDK
  return()
endif()

# Plugins that declare a newer and an older minor version of the host's API: made
# from one template, each with its own metadata file beside its header.
function(reconsim_versioned_test_plugin name api_version)
  set(PLUGIN_NAME ${name})
  set(PLUGIN_API_VERSION ${api_version})
  string(MAKE_C_IDENTIFIER "Plugin_${name}" PLUGIN_CLASS)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/versioned_plugins/${name})
  configure_file(plugins/VersionedPlugin.h.in ${dir}/${name}.h @ONLY)
  configure_file(plugins/versioned_plugin.json.in ${dir}/${name}.json @ONLY)
  reconsim_add_plugin(reconsim_test_plugin_${name} SOURCES ${dir}/${name}.h ${dir}/${name}.json
    OUTPUT_DIRECTORY ${dir})
endfunction()
math(EXPR _newer_minor "${RECONSIM_SDK_API_MINOR} + 1")
reconsim_versioned_test_plugin(newer_minor ${RECONSIM_SDK_API_MAJOR}.${_newer_minor})
set(_plugin_definitions
  RECONSIM_NEWER_MINOR_PLUGIN="$<TARGET_FILE:reconsim_test_plugin_newer_minor>")
if(RECONSIM_SDK_API_MINOR GREATER 0)  # an older minor version exists
  math(EXPR _older_minor "${RECONSIM_SDK_API_MINOR} - 1")
  reconsim_versioned_test_plugin(older_minor ${RECONSIM_SDK_API_MAJOR}.${_older_minor})
  list(APPEND _plugin_definitions
    RECONSIM_OLDER_MINOR_PLUGIN="$<TARGET_FILE:reconsim_test_plugin_older_minor>")
endif()

# The host's side of the SDK: the API version check and the session's signals.
add_executable(test_sdk test_plugin_api_version.cpp test_session_signals.cpp)
target_link_libraries(test_sdk PRIVATE reconsim_host_logic GTest::gtest GTest::gtest_main)
target_compile_definitions(test_sdk PRIVATE ${RECONSIM_TEST_DEFINES} ${_plugin_definitions})
add_dependencies(test_sdk reconsim_test_plugin_newer_minor)
if(TARGET reconsim_test_plugin_older_minor)
  add_dependencies(test_sdk reconsim_test_plugin_older_minor)
endif()
gtest_discover_tests(test_sdk TEST_PREFIX "sdk." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "sdk")

add_test(NAME sdk.every_installed_header_compiles COMMAND ${CMAKE_COMMAND}
  -DBUILD_DIR=${CMAKE_BINARY_DIR}
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/every_installed_header
  -DGENERATOR=${CMAKE_GENERATOR}
  -DAPI_VERSION=${RECONSIM_SDK_API_VERSION}
  -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/EveryInstalledHeader.cmake)
# RUN_SERIAL: it installs the whole build and compiles with both cores.
set_tests_properties(sdk.every_installed_header_compiles PROPERTIES LABELS sdk TIMEOUT 900
                     RUN_SERIAL ON)
