# The geometry suite: implicit shapes, polygonizing, mesh checks and the surrogate bones of the
# shipped model (compared with OpenSim's bones in ../shared/data when they are there).
file(GLOB geometry_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_geometry ${geometry_test_sources})
target_link_libraries(test_geometry PRIVATE reconsim_geometry VTK::CommonCore VTK::CommonDataModel
                      VTK::IOXML GTest::gtest GTest::gtest_main)
target_compile_definitions(test_geometry PRIVATE ${RECONSIM_TEST_DEFINES}
                           RECONSIM_MAKE_BONES="$<TARGET_FILE:reconsim_make_bones>")
target_include_directories(test_geometry PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_dependencies(test_geometry reconsim_make_bones)
gtest_discover_tests(test_geometry TEST_PREFIX "geometry." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS "core")
