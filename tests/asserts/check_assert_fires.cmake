# cmake -DPROGRAM=assert_fires -P check_assert_fires.cmake: the program must end abnormally and
# print the assertion (file, line, expression) on stderr.
execute_process(COMMAND ${PROGRAM} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR rc EQUAL 2)
  message(FATAL_ERROR "assert_fires exited with ${rc} (stdout: ${out}): the assertion did not stop it")
endif()
if(NOT err MATCHES "waypoint_path\\.hpp:[0-9]+: AUVLOS_ASSERT\\(i < size_\\) failed")
  message(FATAL_ERROR "assert_fires ended (${rc}) without the assertion's message; stderr: ${err}")
endif()
message(STATUS "assert_fires: ${rc}; ${err}")
