# Host table program: the comparison table computed on the host with the same tick, inputs
# and text format as the target test image. Used two ways:
#  - inside a host build of auvlos (add_subdirectory from apps/firmware, AUVLOS_BUILD_TESTS);
#  - as a stand-alone project, the host sub-build of a firmware cross build (ExternalProject),
#    with -DAUVLOS_SOURCE_DIR=<auvlos source tree>.
cmake_minimum_required(VERSION 3.16)
if(NOT TARGET auvlos::core)
  project(auvlos_fw_host_table LANGUAGES CXX)
  if(NOT AUVLOS_SOURCE_DIR)
    get_filename_component(AUVLOS_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../.. ABSOLUTE)
  endif()
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  add_library(auvlos_core INTERFACE)
  target_include_directories(auvlos_core INTERFACE ${AUVLOS_SOURCE_DIR}/include)
  target_link_libraries(auvlos_core INTERFACE Eigen3::Eigen)
  target_compile_features(auvlos_core INTERFACE cxx_std_17)
  add_library(auvlos::core ALIAS auvlos_core)
  include(${AUVLOS_SOURCE_DIR}/cmake/AuvlosWarnings.cmake)
  set(fw_host_standalone ON)
else()
  set(fw_host_standalone OFF)
endif()

add_executable(fw_table_host table_host.cpp)
target_link_libraries(fw_table_host PRIVATE auvlos::core)
target_include_directories(fw_table_host PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
# Same evaluation rules as the target: no fused multiply-add, sqrt without errno.
target_compile_options(fw_table_host PRIVATE -ffp-contract=off -fno-math-errno)
auvlos_set_warnings(fw_table_host)
if(fw_host_standalone)
  set_target_properties(fw_table_host PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
