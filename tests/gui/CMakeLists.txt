# GUI tests (label "gui"): QTest programs that start a private Xvfb themselves
# when DISPLAY is unset, so ctest needs no xvfb-run. Each test function runs in
# its own process (listed here, so listing the tests needs no display).
if(NOT TARGET reconsim_gui)  # RECONSIM_BUILD_GUI=OFF
  return()
endif()

# Test plugins: one claiming another API version, one whose slots throw.
foreach(plugin wrong_api throwing)
  string(REPLACE "_" "" _camel ${plugin})
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plugins/${plugin}/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/plugins/${plugin}/*.h)
  reconsim_add_plugin(reconsim_test_plugin_${plugin} SOURCES ${_sources}
    OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/test_plugins/${plugin})
endforeach()

set(_gui_test_definitions
  RECONSIM_BUILD_PLUGIN_DIR="${RECONSIM_PLUGIN_OUTPUT_DIR}"
  RECONSIM_TEST_MODEL="${RECONSIM_SHARE_DIR}/models/lower_limb_1990"
  RECONSIM_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  RECONSIM_DOCS_IMAGES_DIR="${CMAKE_BINARY_DIR}/docs-images"
  RECONSIM_WRONG_API_PLUGIN="$<TARGET_FILE:reconsim_test_plugin_wrong_api>"
  RECONSIM_THROWING_PLUGIN="$<TARGET_FILE:reconsim_test_plugin_throwing>")

function(reconsim_gui_test name source)
  add_executable(${name} ${source} GuiTestMain.h)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE reconsim_sdk reconsim_gui Qt5::Test)
  target_compile_definitions(${name} PRIVATE ${_gui_test_definitions})
  add_dependencies(${name} reconsim_viewer reconsim_moment_table reconsim_resources
                   reconsim_test_plugin_wrong_api reconsim_test_plugin_throwing)
  foreach(fn ${ARGN})
    add_test(NAME gui.${name}.${fn} COMMAND ${name} ${fn})
    set_tests_properties(gui.${name}.${fn} PROPERTIES LABELS gui TIMEOUT 120
      ENVIRONMENT "QT_QPA_PLATFORM=xcb")
  endforeach()
endfunction()

reconsim_gui_test(test_gui_host HostTest.cpp
  startsWithViewerAndExample kneeSliderMovesKneeAndImage undoReturnsPose pickingSelectsMuscle
  jointFileKeysMoveCoordinate opensimModelOpensAndSavesAsOpenSim luaConsoleSeesCurrentModel
  twoModelsKeepSeparateUndoStacks closingModifiedModelAsks exportsProcedureAndImage layoutIsRestored
  failingSaveKeepsOriginal killedHostOffersEditBack)
reconsim_gui_test(test_gui_layout LayoutTest.cpp
  firstStartFillsScreenAroundViewer savedLayoutIsRestored resetLayoutRestoresDefault
  closedModelIsNotDrawn)
add_dependencies(test_gui_layout reconsim_joint_editor reconsim_muscle_editor reconsim_plot_maker
                 reconsim_osteotomy reconsim_motion_player)
reconsim_gui_test(test_gui_script_document ScriptOnDocumentTest.cpp
  scriptsRunEditsTheDocument consoleEditsTheDocument failingScriptLeavesTheDocument
  exportedProcedureReplays exportedProcedureOfAnotherModelReplays)
# The exported procedure is replayed by the program itself.
target_compile_definitions(test_gui_script_document PRIVATE
  RECONSIM_EXECUTABLE="$<TARGET_FILE:reconsim>")
add_dependencies(test_gui_script_document reconsim)
reconsim_gui_test(test_gui_plugins PluginTest.cpp
  wrongApiAndCorruptAreRefused duplicateIdIsRefused exceptionsFromToolsAreReported)

# The tests of each tool: tests/gui/tools/<tool>.cmake, calling reconsim_gui_test
# (and add_dependencies on the tool's plugin target).
file(GLOB _tool_test_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cmake)
foreach(_list ${_tool_test_lists})
  include(${_list})
endforeach()

# `reconsim plugins --json` lists the refused plugins with reasons, without a display.
add_test(NAME gui.cli.plugins_json COMMAND ${CMAKE_COMMAND}
  -DRECONSIM=$<TARGET_FILE:reconsim>
  -DWRONG_API=$<TARGET_FILE:reconsim_test_plugin_wrong_api>
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_plugins
  -P ${CMAKE_CURRENT_SOURCE_DIR}/PluginsCommandTest.cmake)
set_tests_properties(gui.cli.plugins_json PROPERTIES LABELS gui TIMEOUT 60)

# The SDK installed into a fresh prefix builds the example tool out of tree, and
# the installed host loads it.
add_test(NAME gui.sdk.out_of_tree_example COMMAND ${CMAKE_COMMAND}
  -DBUILD_DIR=${CMAKE_BINARY_DIR}
  -DSOURCE=${PROJECT_SOURCE_DIR}/plugins/example_moment_table
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/out_of_tree
  -DGENERATOR=${CMAKE_GENERATOR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/OutOfTreeTest.cmake)
set_tests_properties(gui.sdk.out_of_tree_example PROPERTIES LABELS gui TIMEOUT 600 RUN_SERIAL ON)
