# A C-only project (no C++ enabled) that finds an installed auvlos and links its C API: the
# C99 mission test of tests/capi, built and run against the install.
cmake_minimum_required(VERSION 3.16)
project(auvlos_c_consumer LANGUAGES C)

find_package(auvlos 0.1 REQUIRED COMPONENTS c)
if(NOT TARGET auvlos::c)
  message(FATAL_ERROR "find_package(auvlos COMPONENTS c) gave no auvlos::c")
endif()
add_executable(capi_mission ${AUVLOS_SOURCE_DIR}/tests/capi/capi_mission.c)
target_link_libraries(capi_mission PRIVATE auvlos::c)  # nothing else: libm comes with it
