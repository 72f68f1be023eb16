# Refuse Catch2 test names that ctest cannot carry to the test they name.
#
#   cmake -DTEST_EXECUTABLE=<test exe> -P check_test_names.cmake
#
# Run after each Catch2 test executable is linked, before catch_discover_tests registers its
# test cases with ctest (cmake/AuvlosTesting.cmake). Each case becomes a ctest entry whose
# command passes the name back to the executable as a Catch2 test spec, so a name must
# survive both:
#   ;                 CMake's list separator: the discovery splits the name into several
#                     entries, none of which names a test case
#   \ " *             test-spec syntax the discovery does not escape (it escapes , [ ]):
#                     escapes, quotes, wildcards
#   leading - ~ # or exclude:, leading or trailing blanks
#                     an option to the executable, negation, a name the listing prints
#                     quoted, blanks the spec trims
# A refused name fails the build with the executable, every such name on its own line.
# (The entries also run with --warn NoTests, so an entry that still matches nothing fails.)
cmake_policy(VERSION 3.16)
if(NOT TEST_EXECUTABLE)
  message(FATAL_ERROR "check_test_names.cmake: -DTEST_EXECUTABLE=... is required")
endif()
execute_process(COMMAND "${TEST_EXECUTABLE}" --list-test-names-only
                OUTPUT_VARIABLE listing RESULT_VARIABLE rc ERROR_VARIABLE err)
# Catch2 exits with the number of test cases listed: only a signal or a missing program fails.
if(NOT rc MATCHES "^[0-9]+$")
  message(FATAL_ERROR "${TEST_EXECUTABLE} --list-test-names-only: ${rc}\n${err}")
endif()
get_filename_component(exe_name "${TEST_EXECUTABLE}" NAME)
# One name per line; a ';' must not split them here either, so it is spelt out first.
string(REPLACE ";" "<semicolon>" listing "${listing}")
string(REPLACE "\n" ";" names "${listing}")
set(refused "")
foreach(name IN LISTS names)
  if(name STREQUAL "")
    continue()
  endif()
  if(name MATCHES "(<semicolon>|[\\\"*])" OR name MATCHES "^([-~#]|exclude:|[ \t])" OR name MATCHES "[ \t]$")
    string(REPLACE "<semicolon>" ";" shown "${name}")
    string(APPEND refused "\n  '${shown}'")
  endif()
endforeach()
if(refused)
  message(FATAL_ERROR
    "${exe_name}: test names ctest cannot pass back to Catch2 (no ; \\ \" *, no leading - ~ # "
    "exclude: or blank, no trailing blank; cmake/check_test_names.cmake):${refused}")
endif()
