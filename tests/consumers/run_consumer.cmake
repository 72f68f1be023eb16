# cmake -P script behind the consumer tests (see CMakeLists.txt beside it).
# In: MODE (find_package | c_only | add_subdirectory | cross_subdirectory), AUVLOS_SOURCE_DIR,
#     WORK_DIR, GENERATOR, C_COMPILER, C_FLAGS, CXX_COMPILER, CXX_FLAGS, EXE_LINKER_FLAGS,
#     BUILD_TYPE; for find_package and c_only AUVLOS_BINARY_DIR; for cross_subdirectory NM.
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
  set(host_args "-DCMAKE_C_COMPILER=${C_COMPILER}" "-DCMAKE_C_FLAGS=${C_FLAGS}"
      "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}" "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}"
      "-DCMAKE_EXE_LINKER_FLAGS=${EXE_LINKER_FLAGS}")
  if("${ARGN}" MATCHES "CMAKE_TOOLCHAIN_FILE")
    set(host_args "")  # a cross build: the toolchain file names compilers and flags
  endif()
  run("configure of ${what}" "${CMAKE_COMMAND}" -S "${src}" -B "${bin}" -G "${GENERATOR}"
      "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}" ${host_args} --no-warn-unused-cli ${ARGN})
  run("build of ${what}" "${CMAKE_COMMAND}" --build "${bin}" --config "${BUILD_TYPE}")
endfunction()

# The program `name` built in `bin`, for single- and multi-config generators.
function(built_program out bin name)
  if(EXISTS "${bin}/${BUILD_TYPE}/${name}")
    set(${out} "${bin}/${BUILD_TYPE}/${name}" PARENT_SCOPE)
  else()
    set(${out} "${bin}/${name}" PARENT_SCOPE)
  endif()
endfunction()

if(NOT BUILD_TYPE)
  set(BUILD_TYPE Release)
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
set(example_bin "${WORK_DIR}/example")

if(MODE STREQUAL "c_only")
  set(prefix "${WORK_DIR}/prefix")
  run("install of auvlos into ${prefix}"
      "${CMAKE_COMMAND}" --install "${AUVLOS_BINARY_DIR}" --prefix "${prefix}" --config "${BUILD_TYPE}")
  consumer("c_only/" "${AUVLOS_SOURCE_DIR}/tests/consumers/c_only" "${WORK_DIR}/c_only"
           "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
           "-DAUVLOS_SOURCE_DIR=${AUVLOS_SOURCE_DIR}")
  built_program(exe "${WORK_DIR}/c_only" capi_mission)
  run("run of the C program linked with the installed auvlos::c" "${exe}")
  message(STATUS "consumer (${MODE}): ok")
  return()
elseif(MODE STREQUAL "cross_subdirectory")
  set(src "${AUVLOS_SOURCE_DIR}/tests/consumers/cross_subdirectory")
  consumer("cross_subdirectory/ (the user's own toolchain)" "${src}" "${WORK_DIR}/cross"
           "-DCMAKE_TOOLCHAIN_FILE=${src}/toolchain.cmake" "-DAUVLOS_SOURCE_DIR=${AUVLOS_SOURCE_DIR}")
  # With float on the single-precision FPU, no double arithmetic is emulated in software.
  file(GLOB_RECURSE lib "${WORK_DIR}/cross/*libauvlos_c.a")
  if(NOT lib)
    message(FATAL_ERROR "consumer (${MODE}): libauvlos_c.a was not built")
  endif()
  execute_process(COMMAND "${NM}" -u ${lib} OUTPUT_VARIABLE undefined RESULT_VARIABLE rc)
  string(REGEX MATCHALL "__aeabi_d[a-z0-9]+" soft_double "${undefined}")
  if(NOT rc EQUAL 0 OR soft_double)
    message(FATAL_ERROR "consumer (${MODE}): libauvlos_c.a calls soft-double helpers: ${soft_double}")
  endif()
  message(STATUS "consumer (${MODE}): ok")
  return()
elseif(MODE STREQUAL "installed_tools")
  # Install, move the prefix elsewhere (nothing may point into the build tree or the old
  # prefix), then fly a scenario copied out of the source tree with the installed auvsim,
  # from a third directory, plots included.
  run("install of auvlos into ${WORK_DIR}/staging"
      "${CMAKE_COMMAND}" --install "${AUVLOS_BINARY_DIR}" --prefix "${WORK_DIR}/staging" --config "${BUILD_TYPE}")
  file(RENAME "${WORK_DIR}/staging" "${WORK_DIR}/opt")
  set(prefix "${WORK_DIR}/opt")
  foreach(f bin/auvsim bin/auvcampaign bin/auvreplay bin/auvfields bin/auvview share/auvlos/plot_run.py
            share/auvlos/plot_campaign.py share/auvlos/plot_fields.py share/auvlos/run_files.py
            share/auvlos/auvview.py share/auvlos/auvview_run.js)
    if(NOT EXISTS "${prefix}/${f}")
      message(FATAL_ERROR "consumer (installed_tools): the install lacks ${f}")
    endif()
  endforeach()
  file(MAKE_DIRECTORY "${WORK_DIR}/elsewhere")
  file(COPY "${AUVLOS_SOURCE_DIR}/scenarios/three_wp.yaml" DESTINATION "${WORK_DIR}/elsewhere")
  execute_process(COMMAND "${prefix}/bin/auvsim" three_wp.yaml --out run --set sim.t_max_s=120
                  WORKING_DIRECTORY "${WORK_DIR}/elsewhere" RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc MATCHES "^[01]$" OR out MATCHES "skipped" OR err MATCHES "plot")
    message(FATAL_ERROR "consumer (installed_tools): installed auvsim: exit ${rc}\n${out}\n${err}")
  endif()
  foreach(f scenario.json log.csv summary.json plan.png overview.png view.html)
    if(NOT EXISTS "${WORK_DIR}/elsewhere/run/${f}")
      message(FATAL_ERROR "consumer (installed_tools): the installed auvsim wrote no run/${f}\n${out}\n${err}")
    endif()
  endforeach()
  foreach(tool auvcampaign auvreplay auvfields)
    run("${tool} --help" "${prefix}/bin/${tool}" --help)
  endforeach()
  # The installed auvview finds its files in ../share/auvlos.
  file(REMOVE "${WORK_DIR}/elsewhere/run/view.html")
  run("installed auvview" "${prefix}/bin/auvview" --quiet "${WORK_DIR}/elsewhere/run")
  if(NOT EXISTS "${WORK_DIR}/elsewhere/run/view.html")
    message(FATAL_ERROR "consumer (installed_tools): the installed auvview wrote no run/view.html")
  endif()
  message(STATUS "consumer (${MODE}): ok")
  return()
elseif(MODE STREQUAL "find_package")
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

built_program(exe "${example_bin}" follow_line)
run("run of follow_line (non-zero means a wrong result)" "${exe}")
message(STATUS "consumer (${MODE}): ok")
