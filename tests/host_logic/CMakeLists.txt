# The host's logic without widgets or a display (reconsim_host_logic): documents,
# their undo steps and the session tools are given. GoogleTest, with a
# QCoreApplication of its own (HostLogicTestMain.cpp).
file(GLOB _host_logic_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_host_logic ${_host_logic_sources})
target_link_libraries(test_host_logic PRIVATE reconsim_sdk reconsim_host_logic GTest::gtest)
target_compile_definitions(test_host_logic PRIVATE ${RECONSIM_TEST_DEFINES})
target_include_directories(test_host_logic PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(test_host_logic TEST_PREFIX "host_logic." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS "core" ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
