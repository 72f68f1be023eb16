# The test suite. Layout mirrors the headers: include/auvlos/<area>/x.hpp is tested in
# tests/<area>/test_x.cpp. Each first-level folder becomes one Catch2 executable
# `test_<area>` from its test_*.cpp files, unless the folder has its own CMakeLists.txt.
# Tests under tests/sim link auvlos::sim. Files in tests/support are shared helpers.
# Catch2 test names must not contain ; (CMake's list separator: ctest would get two entries
# that run nothing) nor \ " * (test-spec syntax the discovery does not escape; it escapes
# , [ ]): cmake/check_test_names.cmake refuses them when the test executable is built.
find_package(Catch2 2.13 REQUIRED)
include(AuvlosTesting)

file(GLOB AUVLOS_TEST_AREAS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area IN LISTS AUVLOS_TEST_AREAS)
  set(dir ${CMAKE_CURRENT_SOURCE_DIR}/${area})
  if(NOT IS_DIRECTORY ${dir} OR area STREQUAL "support")
    continue()
  endif()
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${area})
    continue()
  endif()
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/test_*.cpp)
  if(NOT sources)
    continue()
  endif()
  set(libs "")
  set(unity "")
  if(area STREQUAL "sim")
    if(NOT TARGET auvlos::sim)
      continue()
    endif()
    set(libs auvlos::sim)
    set(unity NO_UNITY)  # its files keep same-named local helpers
  endif()
  auvlos_add_catch_test(test_${area} SOURCES ${sources} LIBS ${libs} ${unity})
endforeach()

# Every public header compiles on its own. Core headers are compiled the way firmware
# compiles them: no exceptions, no RTTI, the full warning set, warnings as errors.
# Off in the sanitizer preset: a compile-only check the release build already makes.
if(AUVLOS_HEADER_CHECK)
  file(GLOB_RECURSE AUVLOS_PUBLIC_HEADERS CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
       ${PROJECT_SOURCE_DIR}/include/auvlos/*.hpp)
  set(core_tus "")
  set(sim_tus "")
  foreach(header IN LISTS AUVLOS_PUBLIC_HEADERS)
    string(MAKE_C_IDENTIFIER "${header}" id)
    set(tu ${CMAKE_CURRENT_BINARY_DIR}/header_check/${id}.cpp)
    file(CONFIGURE OUTPUT ${tu} CONTENT "#include \"${header}\"\n#include \"${header}\"\n")
    if(header MATCHES "^auvlos/sim/")
      list(APPEND sim_tus ${tu})
    else()
      list(APPEND core_tus ${tu})
    endif()
  endforeach()
  add_library(auvlos_header_check_core OBJECT ${core_tus})
  target_link_libraries(auvlos_header_check_core PRIVATE auvlos::core)
  target_compile_options(auvlos_header_check_core PRIVATE
    -fno-exceptions -fno-rtti ${AUVLOS_WARNING_FLAGS} -Werror)
  if(sim_tus AND TARGET auvlos::sim)
    add_library(auvlos_header_check_sim OBJECT ${sim_tus})
    target_link_libraries(auvlos_header_check_sim PRIVATE auvlos::sim)
    auvlos_set_warnings(auvlos_header_check_sim)
  endif()
endif()
