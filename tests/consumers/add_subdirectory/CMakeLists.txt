# A parent project that vendors auvlos with add_subdirectory(): it gets auvlos::core under
# the same name as an installed package, and none of auvlos's tests, apps or install rules.
cmake_minimum_required(VERSION 3.16)
project(auvlos_add_subdirectory_consumer LANGUAGES CXX)

if(NOT AUVLOS_SOURCE_DIR)
  message(FATAL_ERROR "pass -DAUVLOS_SOURCE_DIR=<auvlos source tree>")
endif()
add_subdirectory(${AUVLOS_SOURCE_DIR} auvlos)

foreach(target auvlos_sim test_math auvsim)
  if(TARGET ${target})
    message(FATAL_ERROR "auvlos as a subproject must not define '${target}'")
  endif()
endforeach()

add_executable(follow_line ${AUVLOS_SOURCE_DIR}/docs/examples/follow_line.cpp)
target_link_libraries(follow_line PRIVATE auvlos::core)
