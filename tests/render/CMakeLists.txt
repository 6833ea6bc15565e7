# The rendering tests: geometry search and reading, the scene, image regression
# against baselines/, the private X display, animations. Label "rendering".
#
# They need an X server; when DISPLAY is unset, the test program starts a private
# Xvfb itself (RenderTestMain.cpp), so ctest needs no xvfb-run. Listing the tests
# (gtest_discover_tests, at build time) opens no display.
#
# Baselines are (re)made only on request: RECONSIM_UPDATE_BASELINES=1 test_render.
# A failing image and its difference are written to render_failures/ in this
# build folder, and their paths printed.
file(GLOB test_render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# Cutting bones (and an osteotomy's fragments) needs no display: their own program
# below, without the Xvfb main.
set(test_bone_cut_sources ${CMAKE_CURRENT_SOURCE_DIR}/test_bone_cut.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_osteotomy_bones.cpp)
list(REMOVE_ITEM test_render_sources ${test_bone_cut_sources})
add_executable(test_render ${test_render_sources})
target_link_libraries(test_render PRIVATE reconsim_render GTest::gtest
  VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::IOGeometry VTK::IOPLY VTK::IOXML
  VTK::FiltersSources VTK::RenderingCore)
target_compile_definitions(test_render PRIVATE ${RECONSIM_TEST_DEFINES}
  RECONSIM_RENDER_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/baselines"
  RECONSIM_RENDER_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/render_failures")
target_include_directories(test_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
gtest_discover_tests(test_render TEST_PREFIX "render." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS "rendering" TIMEOUT 300)

# Bone cutting (render/BoneCut.h, render/OsteotomyBones.h): VTK's clipping, no
# display; label "core" like the geometry suite, so the sanitizer run covers it.
add_executable(test_bone_cut ${test_bone_cut_sources})
target_link_libraries(test_bone_cut PRIVATE reconsim_render reconsim_io GTest::gtest
  GTest::gtest_main VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
target_compile_definitions(test_bone_cut PRIVATE ${RECONSIM_TEST_DEFINES})
target_include_directories(test_bone_cut PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
gtest_discover_tests(test_bone_cut TEST_PREFIX "render." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS "core" TIMEOUT 300)

# bench/ is configured before tests/, so the target exists by now when built.
if(TARGET bench_render)
  add_test(NAME bench_render.smoke COMMAND bench_render --benchmark_min_time=0.01)
  set_tests_properties(bench_render.smoke PROPERTIES LABELS "bench")
endif()
