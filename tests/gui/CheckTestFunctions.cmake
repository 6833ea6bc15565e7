# cmake -DPROGRAM=test_gui_x -DEXPECTED=a,b,c -P CheckTestFunctions.cmake
#
# The test functions CMake read from a GUI test's source (EXPECTED, comma-separated)
# are the ones the program has: QTest's `-functions` lists them. A slot the reading
# missed would have no ctest of its own and never run; this names it.
execute_process(COMMAND ${PROGRAM} -functions
                OUTPUT_VARIABLE output ERROR_VARIABLE errors RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} -functions failed (${result}):\n${output}${errors}")
endif()
string(REGEX MATCHALL "[A-Za-z0-9_]+\\(\\)" listed "${output}")
string(REPLACE "()" "" listed "${listed}")
string(REPLACE "," ";" expected "${EXPECTED}")
list(SORT listed)
list(SORT expected)
if(NOT listed)
  message(FATAL_ERROR "${PROGRAM} -functions listed nothing:\n${output}${errors}")
endif()
set(missing ${listed})
list(REMOVE_ITEM missing ${expected})
set(extra ${expected})
list(REMOVE_ITEM extra ${listed})
if(missing OR extra)
  message(FATAL_ERROR "the test functions read from the source differ from the program's:\n"
          "  not read (no ctest runs them): ${missing}\n"
          "  read but not in the program: ${extra}")
endif()
list(LENGTH listed count)
message(STATUS "${count} test functions, each with its ctest")
