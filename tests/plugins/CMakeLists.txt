# The tools' logic classes (label "core"): no widgets and no display. Each tool's
# logic sources are compiled into its test with the core libraries and QtCore, so
# the tests need neither the plugin module nor the host.
function(reconsim_tool_logic_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES} Qt5::Core GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ${RECONSIM_TEST_DEFINES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/plugins
                             ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(${name} TEST_PREFIX "plugins." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "core")
endfunction()

reconsim_tool_logic_test(test_joint_editor_logic
  SOURCES test_joint_editor_logic.cpp ${PROJECT_SOURCE_DIR}/plugins/joint_editor/JointEditorLogic.cpp
  LIBRARIES reconsim_surgery reconsim_io)
reconsim_tool_logic_test(test_muscle_editor_logic
  SOURCES test_muscle_editor_logic.cpp
          ${PROJECT_SOURCE_DIR}/plugins/muscle_editor/MuscleEditorLogic.cpp
  LIBRARIES reconsim_surgery reconsim_io)
reconsim_tool_logic_test(test_muscle_editor_wraps
  SOURCES test_muscle_editor_wraps.cpp
          ${PROJECT_SOURCE_DIR}/plugins/muscle_editor/MuscleEditorLogic.cpp
  LIBRARIES reconsim_surgery reconsim_io)
reconsim_tool_logic_test(test_osteotomy_analysis_wraps
  SOURCES test_osteotomy_analysis_wraps.cpp
          ${PROJECT_SOURCE_DIR}/plugins/osteotomy/OsteotomyAnalysis.cpp
  LIBRARIES reconsim_surgery reconsim_io)
