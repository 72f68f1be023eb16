# cmake -P script behind the consumer tests (see CMakeLists.txt beside it).
# In: MODE (find_package | add_subdirectory), AUVLOS_SOURCE_DIR, WORK_DIR, GENERATOR,
#     CXX_COMPILER, CXX_FLAGS, EXE_LINKER_FLAGS, BUILD_TYPE; for find_package AUVLOS_BINARY_DIR.
cmake_minimum_required(VERSION 3.16)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer (${MODE}): ${what} failed (${rc})")
  endif()
endfunction()

# consumer(<what> <source dir> <build dir> [cmake args...]): configure and build a project
# with this build's generator, compiler, flags and build type.
function(consumer what src bin)
  run("configure of ${what}" "${CMAKE_COMMAND}" -S "${src}" -B "${bin}" -G "${GENERATOR}"
      "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}" "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}"
      "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${EXE_LINKER_FLAGS}" ${ARGN})
  run("build of ${what}" "${CMAKE_COMMAND}" --build "${bin}" --config "${BUILD_TYPE}")
endfunction()

if(NOT BUILD_TYPE)
  set(BUILD_TYPE Release)
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
set(example_bin "${WORK_DIR}/example")

if(MODE STREQUAL "find_package")
  set(prefix "${WORK_DIR}/prefix")
  run("install of auvlos into ${prefix}"
      "${CMAKE_COMMAND}" --install "${AUVLOS_BINARY_DIR}" --prefix "${prefix}" --config "${BUILD_TYPE}")
  foreach(f include/auvlos/types.hpp include/auvlos/path/waypoint_path.hpp)
    if(NOT EXISTS "${prefix}/${f}")
      message(FATAL_ERROR "consumer (find_package): the install lacks ${f}")
    endif()
  endforeach()
  # The prefix is the only place auvlos can come from (no package registry).
  set(find_args "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
  consumer("docs/examples" "${AUVLOS_SOURCE_DIR}/docs/examples" "${example_bin}" ${find_args})
  # With the simulator installed, COMPONENTS sim must work too.
  file(GLOB_RECURSE sim_targets "${prefix}/*/auvlosSimTargets.cmake")
  if(sim_targets)
    consumer("find_sim (COMPONENTS sim)" "${AUVLOS_SOURCE_DIR}/tests/consumers/find_sim"
             "${WORK_DIR}/find_sim" ${find_args})
  endif()
elseif(MODE STREQUAL "add_subdirectory")
  consumer("add_subdirectory/" "${AUVLOS_SOURCE_DIR}/tests/consumers/add_subdirectory"
           "${example_bin}" "-DAUVLOS_SOURCE_DIR=${AUVLOS_SOURCE_DIR}")
else()
  message(FATAL_ERROR "unknown MODE '${MODE}'")
endif()

if(EXISTS "${example_bin}/${BUILD_TYPE}/follow_line")
  set(exe "${example_bin}/${BUILD_TYPE}/follow_line")
else()
  set(exe "${example_bin}/follow_line")
endif()
run("run of follow_line (non-zero means a wrong result)" "${exe}")
message(STATUS "consumer (${MODE}): ok")
