# reconsim_add_plugin(NAME SOURCES src... [OUTPUT_DIRECTORY dir] [INSTALL_DESTINATION dir])
#
# Builds a ReconSim tool plugin: a MODULE library with automoc, linked to the
# SDK (ReconSim::sdk), whose metadata file (named by Q_PLUGIN_METADATA's FILE in
# a header) sits beside its sources. Used for the built-in tools in the source
# tree and, installed with the SDK, for tools built outside it.
function(reconsim_add_plugin name)
  cmake_parse_arguments(ARG "" "OUTPUT_DIRECTORY;INSTALL_DESTINATION" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "reconsim_add_plugin(${name}): no SOURCES")
  endif()
  add_library(${name} MODULE ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC ON PREFIX "lib")
  target_link_libraries(${name} PRIVATE ReconSim::sdk ${ARG_LIBRARIES})
  if(ARG_OUTPUT_DIRECTORY)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY})
  endif()
  if(ARG_INSTALL_DESTINATION)
    install(TARGETS ${name} LIBRARY DESTINATION ${ARG_INSTALL_DESTINATION})
  endif()
endfunction()
