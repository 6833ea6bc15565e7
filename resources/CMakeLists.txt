# The shipped models are copied beside the build's binaries (build/share/reconsim),
# where the programs find them relative to their own location, and installed to
# share/reconsim.
add_custom_target(reconsim_resources ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/models
          ${RECONSIM_SHARE_DIR}/models
  COMMENT "Copying shipped models")
install(DIRECTORY models DESTINATION share/reconsim)
