# reconsim_model: the musculoskeletal model and its evaluation (C++17 + Eigen only).
file(GLOB RECONSIM_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp)
add_library(reconsim_model ${RECONSIM_MODEL_SOURCES})
target_include_directories(reconsim_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(reconsim_model PUBLIC Eigen3::Eigen)
target_precompile_headers(reconsim_model PRIVATE <Eigen/Dense> <vector> <string> <optional>)

# reconsim_io: SIMM joint, muscle and bone files (uses the model only).
file(GLOB RECONSIM_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(reconsim_io ${RECONSIM_IO_SOURCES})
target_include_directories(reconsim_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(reconsim_io PUBLIC reconsim_model)
target_precompile_headers(reconsim_io REUSE_FROM reconsim_model)
