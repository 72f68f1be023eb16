# Helpers for the test suite.
include(Catch)

# auvlos_add_catch_test(<name> SOURCES <files...> [LIBS <targets...>] [NO_UNITY])
# One Catch2 executable whose test cases are registered one by one with ctest.
# Its files are compiled as one unity translation unit (unless NO_UNITY): the float and double
# autopilot, guidance and controller instantiations that most test files share are then
# compiled once per executable instead of once per file, which halves the suite's build time.
# So helpers in a test file's anonymous namespace must not share a name with another file's
# of the same folder; shared ones go to the folder's *_support.hpp.
function(auvlos_add_catch_test name)
  cmake_parse_arguments(ARG "NO_UNITY" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  if(NOT ARG_NO_UNITY)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
  target_link_libraries(${name} PRIVATE auvlos::core Catch2::Catch2WithMain ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  auvlos_set_warnings(${name})
  catch_discover_tests(${name} TEST_PREFIX "${name}: "
    PROPERTIES ENVIRONMENT "AUVLOS_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()
