# Runs `reconsim plugins --json` on a folder holding a plugin of another API
# version and a corrupt library, with no display, and checks both are refused
# with their reasons while the built-in tools load.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(COPY ${WRONG_API} DESTINATION ${WORK})
file(WRITE ${WORK}/libcorrupt.so "not a library")
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=RECONSIM_PLUGIN_PATH
                        ${RECONSIM} plugins --json --plugin-path ${WORK}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "reconsim plugins failed (${rc}): ${err}")
endif()
message("${out}")
foreach(expected "built for tool API 2.0" "libcorrupt.so" "cannot read the plugin metadata"
                 "\"id\": \"viewer\"" "\"status\": \"loaded\"")
  string(FIND "${out}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "missing from the listing: ${expected}")
  endif()
endforeach()
