find_package(benchmark REQUIRED)

add_executable(bench_io bench_io.cpp)
target_link_libraries(bench_io PRIVATE reconsim_io benchmark::benchmark)
target_compile_definitions(bench_io PRIVATE
  RECONSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_engine bench_engine.cpp)
target_link_libraries(bench_engine PRIVATE reconsim_io benchmark::benchmark)
target_compile_definitions(bench_engine PRIVATE
  RECONSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_script bench_script.cpp)
target_link_libraries(bench_script PRIVATE reconsim_script benchmark::benchmark)
target_compile_definitions(bench_script PRIVATE
  RECONSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Rendering (VTK, off-screen; starts its own Xvfb when DISPLAY is unset).
if(TARGET reconsim_render)
  add_executable(bench_render bench_render.cpp)
  target_link_libraries(bench_render PRIVATE reconsim_render benchmark::benchmark
    VTK::CommonCore VTK::RenderingCore)
  target_compile_definitions(bench_render PRIVATE
    RECONSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RECONSIM_EXECUTABLE="$<TARGET_FILE:reconsim>")
  add_dependencies(bench_render reconsim)
endif()

# The plot maker: curves and chart updates after an edit, and drawing off-screen.
if(TARGET reconsim_render)
  add_executable(bench_plot bench_plot.cpp)
  target_link_libraries(bench_plot PRIVATE reconsim_render benchmark::benchmark
    VTK::CommonCore VTK::RenderingCore VTK::ViewsContext2D)
  target_compile_definitions(bench_plot PRIVATE RECONSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The Chiari osteotomy sweep of Chapter 6: 539 cut models, 31 abduction angles each.
add_executable(bench_osteotomy bench_osteotomy.cpp)
target_link_libraries(bench_osteotomy PRIVATE reconsim_surgery reconsim_io benchmark::benchmark)
target_compile_definitions(bench_osteotomy PRIVATE RECONSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
