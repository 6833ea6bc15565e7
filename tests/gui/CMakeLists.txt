# GUI tests (label "gui"): QTest programs that start a private Xvfb themselves
# when DISPLAY is unset, so ctest needs no xvfb-run. Each test function runs in
# its own process. The functions are read from the test's source when CMake
# configures (so listing the tests needs no display, and a new slot cannot be left
# out), and a test per program checks that reading against QTest's own -functions.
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

# The test functions of a QTest source, as QTest counts them: the `void name()` slots
# of its `private slots:` sections, less init, cleanup, initTestCase, cleanupTestCase
# and the *_data functions. The sources follow the house style (access specifiers
# indented one space, members two), which is what this reads.
function(reconsim_qtest_functions source out_var)
  file(STRINGS ${source} lines
       REGEX "^(  void [A-Za-z0-9_]+\\(\\)| [a-z_A-Z ]+:|[a-z_A-Z ]+:|};)")
  set(functions "")
  set(in_slots FALSE)
  foreach(line IN LISTS lines)
    if(line MATCHES "^ ?(public|private|protected|signals|Q_SIGNALS)[a-z_A-Z ]*:")
      set(in_slots FALSE)
      if(line MATCHES "^ ?private (slots|Q_SLOTS):")
        set(in_slots TRUE)
      endif()
    elseif(line MATCHES "^}")
      set(in_slots FALSE)
    elseif(in_slots AND line MATCHES "^  void ([A-Za-z0-9_]+)\\(\\)")
      set(fn ${CMAKE_MATCH_1})
      if(NOT fn MATCHES "^(init|cleanup|initTestCase|cleanupTestCase)$" AND NOT fn MATCHES "_data$")
        list(APPEND functions ${fn})
      endif()
    endif()
  endforeach()
  set(${out_var} ${functions} PARENT_SCOPE)
endfunction()

# reconsim_gui_test(NAME SOURCE): the program NAME and one ctest per test function of
# SOURCE, gui.NAME.FUNCTION.
function(reconsim_gui_test name source)
  if(ARGN)
    message(FATAL_ERROR "reconsim_gui_test(${name}): the test functions are read from "
            "${source}; drop the list (${ARGN})")
  endif()
  add_executable(${name} ${source} GuiTestMain.h)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE reconsim_sdk reconsim_gui Qt5::Test)
  target_compile_definitions(${name} PRIVATE ${_gui_test_definitions})
  add_dependencies(${name} reconsim_viewer reconsim_moment_table reconsim_resources
                   reconsim_test_plugin_wrong_api reconsim_test_plugin_throwing)
  get_filename_component(path ${source} ABSOLUTE)
  # A slot added to the source configures again, so its test exists at the next build.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path})
  reconsim_qtest_functions(${path} functions)
  if(NOT functions)
    message(FATAL_ERROR "reconsim_gui_test(${name}): no test functions in ${source}")
  endif()
  foreach(fn ${functions})
    add_test(NAME gui.${name}.${fn} COMMAND ${name} ${fn})
    set_tests_properties(gui.${name}.${fn} PROPERTIES LABELS gui TIMEOUT 120
      ENVIRONMENT "QT_QPA_PLATFORM=xcb")
  endforeach()
  # What was read equals what the program says it has (QTest's -functions).
  string(REPLACE ";" "," expected "${functions}")
  add_test(NAME gui.${name}.functions_are_discovered COMMAND ${CMAKE_COMMAND}
    -DPROGRAM=$<TARGET_FILE:${name}> -DEXPECTED=${expected}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckTestFunctions.cmake)
  set_tests_properties(gui.${name}.functions_are_discovered PROPERTIES LABELS gui TIMEOUT 120
    ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endfunction()

reconsim_gui_test(test_gui_host HostTest.cpp)
reconsim_gui_test(test_gui_layout LayoutTest.cpp)
add_dependencies(test_gui_layout reconsim_joint_editor reconsim_muscle_editor reconsim_plot_maker
                 reconsim_osteotomy reconsim_motion_player)
reconsim_gui_test(test_gui_script_document ScriptOnDocumentTest.cpp)
# The exported procedure is replayed by the program itself.
target_compile_definitions(test_gui_script_document PRIVATE
  RECONSIM_EXECUTABLE="$<TARGET_FILE:reconsim>")
add_dependencies(test_gui_script_document reconsim)
reconsim_gui_test(test_gui_plugins PluginTest.cpp)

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
