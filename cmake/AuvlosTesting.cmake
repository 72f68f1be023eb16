# Helpers for the test suite.
include(Catch)

# auvlos_add_catch_test(<name> SOURCES <files...> [LIBS <targets...>] [NO_UNITY])
# One Catch2 executable whose test cases are registered one by one with ctest.
# Its files are compiled as one unity translation unit (unless NO_UNITY): the float and double
# autopilot, guidance and controller instantiations that most test files share are then
# compiled once per executable instead of once per file, which halves the suite's build time.
# So helpers in a test file's anonymous namespace must not share a name with another file's
# of the same folder; shared ones go to the folder's *_support.hpp.
# Once linked, its test names are checked (cmake/check_test_names.cmake: a name ctest cannot
# pass back to Catch2 fails the build), and each ctest entry runs its case with
# `--warn NoTests`: an entry whose name matches no test case fails instead of passing empty.
function(auvlos_add_catch_test name)
  cmake_parse_arguments(ARG "NO_UNITY" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  if(NOT ARG_NO_UNITY)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
  target_link_libraries(${name} PRIVATE auvlos::core Catch2::Catch2WithMain ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  auvlos_set_warnings(${name})
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DTEST_EXECUTABLE=$<TARGET_FILE:${name}>
            -P ${PROJECT_SOURCE_DIR}/cmake/check_test_names.cmake
    VERBATIM)
  catch_discover_tests(${name} TEST_PREFIX "${name}: " EXTRA_ARGS --warn NoTests
    PROPERTIES ENVIRONMENT "AUVLOS_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()
