# reconsim_geometry: bone-surface algorithms on VTK: implicit shapes polygonized into
# smooth closed meshes, and the surrogate bone surfaces of the shipped model.
file(GLOB RECONSIM_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(reconsim_geometry ${RECONSIM_GEOMETRY_SOURCES})
target_include_directories(reconsim_geometry PUBLIC ${RECONSIM_CORE_INCLUDE_DIR})
target_link_libraries(reconsim_geometry
  PUBLIC reconsim_io
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersCore)

# Writes the surrogate bone files of a model (resources/models/lower_limb_1990/bones).
add_executable(reconsim_make_bones tools/make_surrogate_bones.cpp)
target_link_libraries(reconsim_make_bones PRIVATE reconsim_geometry)
target_compile_definitions(reconsim_make_bones PRIVATE
  RECONSIM_DEFAULT_MODEL="${PROJECT_SOURCE_DIR}/resources/models/lower_limb_1990/lower_limb_1990.jnt")
