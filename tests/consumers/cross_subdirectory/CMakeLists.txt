# A firmware project with its own arm-none-eabi toolchain file (toolchain.cmake beside this
# file, not one of auvlos's) that vendors auvlos with add_subdirectory() and links its C API.
cmake_minimum_required(VERSION 3.16)
project(auvlos_cross_consumer LANGUAGES C CXX)

if(NOT AUVLOS_SOURCE_DIR)
  message(FATAL_ERROR "pass -DAUVLOS_SOURCE_DIR=<auvlos source tree>")
endif()
add_subdirectory(${AUVLOS_SOURCE_DIR} auvlos)

# auvlos as a subproject: the core and auvlos::c, no firmware images, tests or host tools.
foreach(option AUVLOS_BUILD_FIRMWARE AUVLOS_BUILD_SIM AUVLOS_BUILD_TESTS AUVLOS_BUILD_APPS)
  if(${option})
    message(FATAL_ERROR "auvlos as a subproject of a cross build must leave ${option} off")
  endif()
endforeach()
if(NOT TARGET auvlos::c OR NOT TARGET auvlos::core)
  message(FATAL_ERROR "auvlos as a subproject must give auvlos::core and auvlos::c")
endif()
# This toolchain's FPU is single precision: the C API's scalar defaults to float.
if(NOT AUVLOS_C_FLOAT)
  message(FATAL_ERROR "AUVLOS_C_FLOAT is off on a single-precision FPU (Cortex-M4F)")
endif()

add_library(my_firmware STATIC my_firmware.c)
target_link_libraries(my_firmware PRIVATE auvlos::c)
