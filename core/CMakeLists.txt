# Every core header is included as "reconsim/<part>/Name.h", in the tree as when
# installed, so that no generic top-level folder (model/, io/) reaches a plugin's
# include path. In the tree, build/include/reconsim/<part> links to core/<part>.
set(RECONSIM_CORE_INCLUDE_DIR ${CMAKE_BINARY_DIR}/include CACHE INTERNAL "")
file(MAKE_DIRECTORY ${RECONSIM_CORE_INCLUDE_DIR}/reconsim)
foreach(part model io surgery plot script render geometry)
  if(NOT EXISTS ${RECONSIM_CORE_INCLUDE_DIR}/reconsim/${part})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${part} ${RECONSIM_CORE_INCLUDE_DIR}/reconsim/${part}
         SYMBOLIC)
  endif()
endforeach()

# reconsim_model: the musculoskeletal model and its evaluation (C++17 + Eigen only).
file(GLOB RECONSIM_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/model/wrap/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/model/muscles/*.cpp)
add_library(reconsim_model ${RECONSIM_MODEL_SOURCES})
target_include_directories(reconsim_model PUBLIC ${RECONSIM_CORE_INCLUDE_DIR})
target_link_libraries(reconsim_model PUBLIC Eigen3::Eigen)
target_precompile_headers(reconsim_model PRIVATE <Eigen/Dense> <vector> <string> <optional>)
# The pose evaluation is the inner loop of every slider drag and sweep: -O3 (after
# the configuration's -O2, so it wins) vectorizes Eigen's small products and
# inlines the solver's curve look-ups; about 15% on bench_engine.
target_compile_options(reconsim_model PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O3>)

# reconsim_io: SIMM joint, muscle and bone files and OpenSim models (uses the model only).
file(GLOB RECONSIM_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(reconsim_io ${RECONSIM_IO_SOURCES})
target_include_directories(reconsim_io PUBLIC ${RECONSIM_CORE_INCLUDE_DIR})
target_link_libraries(reconsim_io PUBLIC reconsim_model)
# OpenSim's .osim files are XML: read with pugixml (Debian's libpugixml-dev).
find_package(pugixml REQUIRED)
target_link_libraries(reconsim_io PRIVATE pugixml::pugixml)
target_precompile_headers(reconsim_io REUSE_FROM reconsim_model)

# reconsim_surgery: undoable operations on a model and the procedure log (model only).
# surgery/operations/ holds the operations, one file per family.
file(GLOB RECONSIM_SURGERY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/surgery/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/surgery/operations/*.cpp)
add_library(reconsim_surgery ${RECONSIM_SURGERY_SOURCES})
target_include_directories(reconsim_surgery PUBLIC ${RECONSIM_CORE_INCLUDE_DIR})
target_link_libraries(reconsim_surgery PUBLIC reconsim_model)

# reconsim_plot: the plot maker's curves, snapshots and CSV (section 3.3; model and
# io only, no VTK or Qt: the charts are in render/PlotChart.h).
file(GLOB RECONSIM_PLOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plot/*.cpp)
add_library(reconsim_plot ${RECONSIM_PLOT_SOURCES})
target_include_directories(reconsim_plot PUBLIC ${RECONSIM_CORE_INCLUDE_DIR})
target_link_libraries(reconsim_plot PUBLIC reconsim_model reconsim_io)

# reconsim_script: Lua 5.4 bindings and the sandboxed runner. Lua built as C++
# (Debian's lua5.4-c++) so that Lua errors unwind C++ frames properly.
find_path(LUA_INCLUDE_DIR lua.h PATH_SUFFIXES lua5.4 REQUIRED)
find_library(LUA_CXX_LIBRARY NAMES lua5.4-c++ REQUIRED)
file(GLOB RECONSIM_SCRIPT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/script/*.cpp)
add_library(reconsim_script ${RECONSIM_SCRIPT_SOURCES})
target_include_directories(reconsim_script PUBLIC ${RECONSIM_CORE_INCLUDE_DIR})
target_include_directories(reconsim_script PRIVATE ${LUA_INCLUDE_DIR})
# reconsim_plot for rs.plot_data and rs.motion (LuaPlotApi.h, LuaMotionApi.h): curves and
# series need no VTK; the picture library that draws them is core/render/lua.
target_link_libraries(reconsim_script PUBLIC reconsim_io reconsim_surgery reconsim_plot
                      PRIVATE ${LUA_CXX_LIBRARY})

# The VTK layers (no Qt): bone geometry, and the rendered scene of a model.
if(RECONSIM_BUILD_RENDER)
  add_subdirectory(geometry)
  add_subdirectory(render)
endif()
