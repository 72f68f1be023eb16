cmake_minimum_required(VERSION 3.16)
project(auvlos VERSION 0.1.0 DESCRIPTION "Vector-field / LOS path following for AUVs" LANGUAGES C CXX)

# Options are on by default only when auvlos is the top-level project, so that a parent
# project using add_subdirectory() gets the core and nothing else.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(AUVLOS_TOP_LEVEL ON)
else()
  set(AUVLOS_TOP_LEVEL OFF)
endif()
if(CMAKE_CROSSCOMPILING)
  set(AUVLOS_HOST_DEFAULT OFF)   # firmware builds: the core and the firmware images only
else()
  set(AUVLOS_HOST_DEFAULT ${AUVLOS_TOP_LEVEL})
endif()

option(AUVLOS_BUILD_SIM "Build the simulator library auvlos::sim (host only)" ${AUVLOS_HOST_DEFAULT})
option(AUVLOS_BUILD_TESTS "Build the test suite" ${AUVLOS_HOST_DEFAULT})
option(AUVLOS_BUILD_APPS "Build auvsim and the other apps" ${AUVLOS_HOST_DEFAULT})
option(AUVLOS_BUILD_BENCHMARKS "Build the Google Benchmark app" ${AUVLOS_HOST_DEFAULT})
# The firmware images need one of auvlos's own toolchain files (cmake/toolchains): a parent
# project cross-compiling with its own toolchain gets the core and auvlos::c only.
if(CMAKE_CROSSCOMPILING AND AUVLOS_TOP_LEVEL)
  set(AUVLOS_FIRMWARE_DEFAULT ON)
else()
  set(AUVLOS_FIRMWARE_DEFAULT OFF)
endif()
option(AUVLOS_BUILD_FIRMWARE "Build the Cortex-M firmware images (cross builds with cmake/toolchains)" ${AUVLOS_FIRMWARE_DEFAULT})
option(AUVLOS_BUILD_PYTHON "Build the Python module auvlos (python/; needs auvlos::sim and pybind11)" ${AUVLOS_HOST_DEFAULT})
option(AUVLOS_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(AUVLOS_HEADER_CHECK "With the tests: compile every public header on its own" ON)
option(AUVLOS_INSTALL "Generate the install rules" ${AUVLOS_TOP_LEVEL})
option(AUVLOS_WERROR "Treat warnings on auvlos's own targets as errors" OFF)
option(AUVLOS_ASSERTS "Check AUVLOS_ASSERT in this build: print and abort (host test builds; include/auvlos/config.hpp)" OFF)

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
# The fuzzers and the code they cover are built with libFuzzer's coverage hooks, which only a
# sanitizer runtime provides to the other programs of the tree: fuzz in a sanitizer build.
if(AUVLOS_BUILD_FUZZERS AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
  message(FATAL_ERROR "AUVLOS_BUILD_FUZZERS=ON needs an AddressSanitizer build: use the asan preset "
                      "(cmake --preset asan), or add -fsanitize=address,undefined to CMAKE_CXX_FLAGS, "
                      "CMAKE_C_FLAGS and CMAKE_EXE_LINKER_FLAGS")
endif()
include(AuvlosWarnings)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# --- auvlos::core: header-only, fixed-size Eigen, no heap, no exceptions -------------------
add_library(auvlos_core INTERFACE)
add_library(auvlos::core ALIAS auvlos_core)
set_target_properties(auvlos_core PROPERTIES EXPORT_NAME core)
target_compile_features(auvlos_core INTERFACE cxx_std_17)
target_include_directories(auvlos_core INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(auvlos_core INTERFACE Eigen3::Eigen)
if(AUVLOS_ASSERTS)
  if(CMAKE_CROSSCOMPILING)
    message(FATAL_ERROR "AUVLOS_ASSERTS is for host test builds; firmware routes AUVLOS_ASSERT itself (config.hpp)")
  endif()
  # In the build tree only: an installed auvlos compiles its assertions out, as it always did.
  target_compile_definitions(auvlos_core INTERFACE $<BUILD_INTERFACE:AUVLOS_ASSERT_ABORT>)
endif()

# --- auvlos::c: the C API (include/auvlos/auvlos.h), a small static library over the core ---
# Built in every build, host and cross. auvlos_real_t is float with AUVLOS_C_FLOAT, double
# otherwise; the choice is a PUBLIC definition, so every user of auvlos::c compiles with the
# library's scalar. The default is float where the target's FPU is single precision only
# (Cortex-M4F, M33: __ARM_FP has the single- but not the double-precision bit), so no double
# arithmetic is emulated in software; double elsewhere (host, double-precision FPUs, no FPU).
include(AuvlosCScalar)
auvlos_single_precision_fpu(AUVLOS_C_FLOAT_DEFAULT)
option(AUVLOS_C_FLOAT "auvlos::c uses float as auvlos_real_t (else double)" ${AUVLOS_C_FLOAT_DEFAULT})
add_library(auvlos_c STATIC src/capi/auvlos_capi.cpp)
add_library(auvlos::c ALIAS auvlos_c)
set_target_properties(auvlos_c PROPERTIES EXPORT_NAME c)
target_include_directories(auvlos_c PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(auvlos_c PRIVATE auvlos::core)
target_compile_options(auvlos_c PRIVATE -fno-exceptions -fno-rtti -ffp-contract=off)
# Clang's -fsanitize=function (part of -fsanitize=undefined) makes every indirect call refer to
# the C++ runtime's type info (__cxxabiv1::__function_type_info), which a C program does not
# link; the sanitizer build leaves that one check out of the C API so a C-only consumer links.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*(undefined|function)")
  target_compile_options(auvlos_c PRIVATE -fno-sanitize=function)
endif()
# The library calls sin, atan2, tanh...: libm is in its link interface, so a pure-C program
# linking auvlos::c (built or installed) links.
if(NOT MSVC)
  target_link_libraries(auvlos_c PRIVATE m)
endif()
if(AUVLOS_C_FLOAT)
  target_compile_definitions(auvlos_c PUBLIC AUVLOS_C_USE_FLOAT)
endif()
auvlos_set_warnings(auvlos_c)

if(AUVLOS_BUILD_SIM)
  add_subdirectory(src)
endif()
if(AUVLOS_BUILD_FIRMWARE AND CMAKE_CROSSCOMPILING)
  enable_testing()  # the firmware checks run under ctest (apps/firmware)
endif()
if(AUVLOS_BUILD_APPS OR AUVLOS_BUILD_BENCHMARKS OR AUVLOS_BUILD_FIRMWARE)
  add_subdirectory(apps)
endif()
if(AUVLOS_BUILD_PYTHON AND AUVLOS_BUILD_SIM)
  add_subdirectory(python)  # left out with a note where pybind11 is missing
endif()
if(AUVLOS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AUVLOS_INSTALL)
  include(AuvlosInstall)
endif()
