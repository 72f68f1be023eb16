# AUVLOS_ASSERT in a build with AUVLOS_ASSERTS (the debug and asan presets): a violated
# precondition of the core stops the program with one line naming the assertion. Only such a
# build has checked assertions (include/auvlos/config.hpp), so only such a build has the test.
if(NOT AUVLOS_ASSERTS)
  return()
endif()
add_executable(assert_fires assert_fires.cpp)
target_link_libraries(assert_fires PRIVATE auvlos::core)
auvlos_set_warnings(assert_fires)
add_test(NAME asserts_a_violated_core_precondition_aborts_with_its_expression
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:assert_fires>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_assert_fires.cmake)
