# Helpers for the test suite.
include(Catch)

# auvlos_add_catch_test(<name> SOURCES <files...> [LIBS <targets...>])
# One Catch2 executable whose test cases are registered one by one with ctest.
function(auvlos_add_catch_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE auvlos::core Catch2::Catch2WithMain ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  auvlos_set_warnings(${name})
  catch_discover_tests(${name} TEST_PREFIX "${name}: "
    PROPERTIES ENVIRONMENT "AUVLOS_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()
