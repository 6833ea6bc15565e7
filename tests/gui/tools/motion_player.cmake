# The motion player tool (plugins/motion_player) in the host: the walk of ../shared/data
# (its tests skip when that is absent) and small motions written by the test.
reconsim_gui_test(test_gui_motion_player MotionPlayerTest.cpp)
add_dependencies(test_gui_motion_player reconsim_motion_player)

# Its play head without widgets or a clock (label "core"): MotionPlayback's sources are
# compiled into the test, which needs neither the plugin module nor a display.
add_executable(test_motion_playback ${PROJECT_SOURCE_DIR}/tests/plugins/test_motion_playback.cpp
               ${PROJECT_SOURCE_DIR}/plugins/motion_player/MotionPlayback.cpp)
target_link_libraries(test_motion_playback PRIVATE reconsim_io GTest::gtest GTest::gtest_main)
target_compile_definitions(test_motion_playback PRIVATE ${RECONSIM_TEST_DEFINES})
target_include_directories(test_motion_playback PRIVATE ${PROJECT_SOURCE_DIR}/plugins
                           ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(test_motion_playback TEST_PREFIX "plugins." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS "core")
