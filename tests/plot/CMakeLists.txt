# The plot maker's tests. test_plot (label "plot;core"): the curves, snapshots and
# CSV, and muscle quantities along a motion; no VTK, so the sanitizer build runs
# them. test_plot_files (label "plot;rendering"): charts and files drawn
# off-screen; the program starts a private Xvfb when DISPLAY is unset.
add_executable(test_plot test_plot_data.cpp test_motion_series.cpp test_plot_legend.cpp)
target_link_libraries(test_plot PRIVATE reconsim_plot reconsim_io GTest::gtest GTest::gtest_main)
target_compile_definitions(test_plot PRIVATE ${RECONSIM_TEST_DEFINES})
target_include_directories(test_plot PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
gtest_discover_tests(test_plot TEST_PREFIX "plot." DISCOVERY_TIMEOUT 60)

# The SVG is checked with Qt's strict XML reader (QtCore).
find_package(Qt5 5.15 QUIET COMPONENTS Core)
if(TARGET reconsim_render AND TARGET Qt5::Core)
  add_executable(test_plot_files test_plot_files.cpp PlotFilesTestMain.cpp)
  target_link_libraries(test_plot_files PRIVATE reconsim_render Qt5::Core GTest::gtest
    VTK::CommonCore VTK::ChartsCore)
  target_compile_definitions(test_plot_files PRIVATE ${RECONSIM_TEST_DEFINES})
  target_include_directories(test_plot_files PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  gtest_discover_tests(test_plot_files TEST_PREFIX "plot." DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 300)
endif()

if(TARGET bench_plot)
  add_test(NAME bench_plot.smoke COMMAND bench_plot --benchmark_min_time=0.01)
  set_tests_properties(bench_plot.smoke PROPERTIES LABELS "bench")
endif()

# Two labels each: gtest_discover_tests flattens a list given in PROPERTIES, so the
# labels are set by a script ctest reads after the discovered tests.
set(_labels_script ${CMAKE_CURRENT_BINARY_DIR}/plot_test_labels.cmake)
file(WRITE ${_labels_script} [=[
foreach(_test IN LISTS test_plot_TESTS)
  set_tests_properties(${_test} PROPERTIES LABELS "plot;core")
endforeach()
foreach(_test IN LISTS test_plot_files_TESTS)
  set_tests_properties(${_test} PROPERTIES LABELS "plot;rendering")
endforeach()
]=])
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${_labels_script})
