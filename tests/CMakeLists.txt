find_package(GTest REQUIRED)
include(GoogleTest)

# Where tests find their fixtures and the shipped model (both in the source tree),
# and OpenSim's data beside the checkout (tests using it skip when it is absent).
set(RECONSIM_TEST_DEFINES
  RECONSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RECONSIM_FIXTURE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
  RECONSIM_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

function(reconsim_add_test_suite name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  add_executable(test_${name} ${sources})
  target_link_libraries(test_${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_${name} PRIVATE ${RECONSIM_TEST_DEFINES})
  target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(test_${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "core")
endfunction()

# core/model; reconsim_io reads the shipped model that most of its tests evaluate.
reconsim_add_test_suite(model reconsim_io)
# The .osim tests read the files' XML themselves, for a reference of their own.
find_package(pugixml REQUIRED)
reconsim_add_test_suite(io reconsim_io pugixml::pugixml)
reconsim_add_test_suite(script reconsim_script)
# The library tests write Lua functions of their own (test_lua_libraries.cpp).
target_include_directories(test_script PRIVATE ${LUA_INCLUDE_DIR})
# With the render layer the script tests open the picture library too (rs.render, rs.plot),
# and the API reference test checks its names.
if(TARGET reconsim_render_lua)
  target_link_libraries(test_script PRIVATE reconsim_render_lua)
  target_compile_definitions(test_script PRIVATE RECONSIM_HAVE_RENDER)
endif()
reconsim_add_test_suite(surgery reconsim_surgery reconsim_io)
# The dependency rule of docs/architecture.md, read off every source file's includes.
reconsim_add_test_suite(architecture)

# The plot maker's curves (core) and, with the render layer, its charts and files.
add_subdirectory(plot)

# The VTK layers: each folder's suites are defined in its own CMakeLists.txt.
if(RECONSIM_BUILD_RENDER)
  add_subdirectory(geometry)
  add_subdirectory(render)
endif()

# The Qt host and its tool plugins (label gui), defined in tests/gui/; the host's
# logic without widgets in tests/host_logic/; the tools' logic classes, without
# widgets, in tests/plugins/.
if(RECONSIM_BUILD_GUI)
  add_subdirectory(gui)
  add_subdirectory(host_logic)
  add_subdirectory(plugins)
  add_subdirectory(sdk)
endif()

# The command-line program, run as a user runs it.
if(TARGET reconsim)
  file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
  add_executable(test_cli ${cli_sources})
  target_link_libraries(test_cli PRIVATE reconsim_cli GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_cli PRIVATE ${RECONSIM_TEST_DEFINES}
                             RECONSIM_EXECUTABLE="$<TARGET_FILE:reconsim>")
  target_include_directories(test_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(test_cli reconsim)
  gtest_discover_tests(test_cli TEST_PREFIX "cli." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "cli")
endif()

# Lua scripts in tests/lua/, each run by the program as a user runs it; a script
# fails its test by raising an error. arg[1] is its output folder.
if(TARGET reconsim)
  file(GLOB lua_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lua/*.lua)
  foreach(script ${lua_tests})
    get_filename_component(name ${script} NAME_WE)
    # render_*.lua draw pictures: only with the render layer.
    set(labels "lua")
    if(name MATCHES "^render_")
      if(NOT TARGET reconsim_render)
        continue()
      endif()
      set(labels "lua;rendering")
    endif()
    if(name MATCHES "^render_plot")
      set(labels "${labels};plot")
    endif()
    set(out ${CMAKE_CURRENT_BINARY_DIR}/lua_out/${name})
    # Scripts that play OpenSim's walk read it from the shared data, when it is there.
    set(data ${PROJECT_SOURCE_DIR}/../shared/data/opensim-models)
    if(name STREQUAL "api_motion" AND EXISTS ${data}/subject01_walk1_ik.mot)
      add_test(NAME lua.${name} COMMAND reconsim run ${script} --out ${out} --read ${data}
               -- ${out} ${data}/subject01_walk1_ik.mot)
      set_tests_properties(lua.${name} PROPERTIES LABELS "${labels}")
      continue()
    endif()
    add_test(NAME lua.${name} COMMAND reconsim run ${script} --out ${out} -- ${out})
    set_tests_properties(lua.${name} PROPERTIES LABELS "${labels}")
  endforeach()
  # Plots are drawn without a display of their own: the program starts its Xvfb.
  if(TEST lua.render_plot)
    set_tests_properties(lua.render_plot PROPERTIES ENVIRONMENT "DISPLAY=")
  endif()
endif()

# Benchmarks run once, briefly, so that they keep working; their figures are read
# from a full run of the bench_* programs, never asserted here.
if(TARGET bench_io)
  add_test(NAME bench_io.smoke COMMAND bench_io --benchmark_min_time=0.01)
  set_tests_properties(bench_io.smoke PROPERTIES LABELS "bench")
endif()
if(TARGET bench_engine)
  add_test(NAME bench_engine.smoke COMMAND bench_engine --benchmark_min_time=0.01)
  set_tests_properties(bench_engine.smoke PROPERTIES LABELS "bench")
endif()
if(TARGET bench_script)
  add_test(NAME bench_script.smoke COMMAND bench_script --benchmark_min_time=0.01)
  set_tests_properties(bench_script.smoke PROPERTIES LABELS "bench")
endif()
if(TARGET bench_osteotomy)
  add_test(NAME bench_osteotomy.smoke COMMAND bench_osteotomy --benchmark_min_time=0.01)
  set_tests_properties(bench_osteotomy.smoke PROPERTIES LABELS "bench")
endif()
