# auvfields's outputs: a complete run writes every file with no temporary left behind; a run
# that cannot write one file exits 3 in one line and leaves the earlier files as they were.
if(NOT TARGET auvfields)
  return()
endif()
add_test(NAME auvfields_outputs_whole_or_untouched
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:auvfields> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_fields_output.cmake)
set_tests_properties(auvfields_outputs_whole_or_untouched PROPERTIES TIMEOUT 120)
