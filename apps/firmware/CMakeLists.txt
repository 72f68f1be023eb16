# auvlos firmware: Cortex-M images (cross builds with cmake/toolchains/*.cmake) and, in host
# builds, the host side of the host-vs-target comparison table. See README.md.
if(NOT CMAKE_CROSSCOMPILING)
  if(AUVLOS_BUILD_TESTS)
    add_subdirectory(host)
  endif()
  return()
endif()
if(NOT AUVLOS_BUILD_FIRMWARE)
  return()
endif()
if(NOT DEFINED AUVLOS_FW_SCALAR OR NOT DEFINED AUVLOS_FW_TARGET_NAME)
  message(FATAL_ERROR "auvlos firmware: configure with a toolchain file from cmake/toolchains")
endif()
include(ExternalProject)
cmake_policy(SET CMP0110 NEW)  # test names are sentences

set(fw ${AUVLOS_FW_TARGET_NAME})
set(fw_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(fw_linker_script ${fw_dir}/common/mps2.ld)

# Optimisation of every firmware translation unit, whatever CMAKE_BUILD_TYPE says (it comes
# last on the command line). The committed figures and ceilings are for -O2: -Os measured
# twice the instructions per tick for 5 % less code.
set(AUVLOS_FW_OPTIMIZATION -O2 CACHE STRING "Optimisation flag of the firmware images")

# Compile settings of every firmware translation unit: the project's warnings (-Werror with
# AUVLOS_WERROR, as the fw-* presets set), the build's scalar, the optimisation.
function(auvlos_fw_compile target)
  target_compile_options(${target} PRIVATE ${AUVLOS_FW_OPTIMIZATION})
  target_include_directories(${target} PRIVATE ${fw_dir})
  target_compile_definitions(${target} PRIVATE AUVLOS_FW_SCALAR=${AUVLOS_FW_SCALAR})
  auvlos_set_warnings(${target})
endfunction()

add_library(fw_startup_${fw} OBJECT common/startup.c)
auvlos_fw_compile(fw_startup_${fw})

# auvlos_fw_image(<name> <sources...>): a linked image <name>.elf with our start-up code.
function(auvlos_fw_image name)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:fw_startup_${fw}>)
  set_target_properties(${name} PROPERTIES SUFFIX ".elf" LINK_DEPENDS ${fw_linker_script})
  target_link_libraries(${name} PRIVATE auvlos::core)
  auvlos_fw_compile(${name})
  target_link_options(${name} PRIVATE -nostartfiles --specs=nano.specs -T ${fw_linker_script}
                      -Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map)
endfunction()

# The core alone, for its size and -fstack-usage figures: the full Mission (every feature, what
# the C API links) and the images' Mission (GncFeatures: what the demo flies, no LQR design;
# its frames are the stack figures).
foreach(core IN ITEMS core core_full)
  add_library(fw_${core}_${fw} OBJECT common/gnc_${core}.cpp)
  target_link_libraries(fw_${core}_${fw} PRIVATE auvlos::core)
  auvlos_fw_compile(fw_${core}_${fw})
  target_compile_options(fw_${core}_${fw} PRIVATE -fstack-usage)
endforeach()

# Every core header compiles for this target with the warning set and -Werror: one translation
# unit that includes them all (that each one also compiles on its own is the host build's
# header check, tests/CMakeLists.txt).
file(GLOB_RECURSE fw_core_headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
     ${PROJECT_SOURCE_DIR}/include/auvlos/*.hpp)
list(FILTER fw_core_headers EXCLUDE REGEX "^auvlos/sim/")
set(fw_header_includes "")
foreach(header IN LISTS fw_core_headers)
  string(APPEND fw_header_includes "#include \"${header}\"\n")
endforeach()
set(fw_header_tu ${CMAKE_CURRENT_BINARY_DIR}/header_check/all_core_headers.cpp)
file(CONFIGURE OUTPUT ${fw_header_tu} CONTENT "${fw_header_includes}")
add_library(fw_header_check_${fw} OBJECT ${fw_header_tu})
target_link_libraries(fw_header_check_${fw} PRIVATE auvlos::core)
target_compile_options(fw_header_check_${fw} PRIVATE ${AUVLOS_FW_OPTIMIZATION} ${AUVLOS_WARNING_FLAGS}
                       -Werror)

# Images: the example (what a vehicle port copies), the semihosting test image, two canaries.
auvlos_fw_image(fw_example_${fw} example/main.cpp example/board_stub.cpp)
auvlos_fw_image(fw_table_${fw} target_test/main.cpp)
auvlos_fw_image(fw_fault_canary_${fw} target_test/fault_canary.cpp)
auvlos_fw_image(fw_heap_canary_${fw} target_test/heap_canary.cpp)
# The C example: the same loop written in C against the C API (auvlos::c, built for this
# target with the firmware optimisation).
target_compile_options(auvlos_c PRIVATE ${AUVLOS_FW_OPTIMIZATION})
auvlos_fw_image(fw_example_c_${fw} example_c/main.c)
target_link_libraries(fw_example_c_${fw} PRIVATE auvlos::c)
set_target_properties(fw_example_c_${fw} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                      C_EXTENSIONS OFF LINKER_LANGUAGE CXX)
target_link_options(fw_heap_canary_${fw} PRIVATE --specs=nosys.specs)
# Firmware-in-the-loop images (fil/, docs/firmware-in-the-loop.md): the images' tick (C++) and
# the C API (C99) behind the auvlos link, served on the board's UART and Ethernet controller
# (whose address differs between the two MPS2 machines).
if(AUVLOS_FW_QEMU_MACHINE STREQUAL "mps2-an500")
  set(fil_eth_base 0xA0000000u)
else()
  set(fil_eth_base 0x40200000u)
endif()
add_library(fw_fil_board_${fw} OBJECT fil/mps2_board.c fil/link_server.c)
target_link_libraries(fw_fil_board_${fw} PRIVATE auvlos::core)
auvlos_fw_compile(fw_fil_board_${fw})
target_compile_definitions(fw_fil_board_${fw} PRIVATE FIL_ETH_BASE=${fil_eth_base})
set_target_properties(fw_fil_board_${fw} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
auvlos_fw_image(fw_fil_${fw} fil/fil_main.cpp $<TARGET_OBJECTS:fw_fil_board_${fw}>)
auvlos_fw_image(fw_fil_c_${fw} fil/fil_main_c.c $<TARGET_OBJECTS:fw_fil_board_${fw}>)
target_link_libraries(fw_fil_c_${fw} PRIVATE auvlos::c)
set_target_properties(fw_fil_c_${fw} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                      LINKER_LANGUAGE CXX)
add_custom_target(fw_${fw} ALL DEPENDS fw_core_${fw} fw_core_full_${fw} fw_header_check_${fw})

# The host table program: the one of a host build when AUVLOS_FW_HOST_TABLE names it (cmake/check.sh
# passes the release tree's), else built here with the host compiler by a small sub-build, so
# that ctest in this directory can compare host and target without a second build tree.
set(AUVLOS_FW_HOST_TABLE "" CACHE FILEPATH
    "A built fw_table_host of a host build (apps/firmware/host) to compare with; empty: build one here")
if(AUVLOS_FW_HOST_TABLE)
  if(NOT EXISTS ${AUVLOS_FW_HOST_TABLE})
    message(FATAL_ERROR "AUVLOS_FW_HOST_TABLE=${AUVLOS_FW_HOST_TABLE}: no such file")
  endif()
  set(fw_host_exe ${AUVLOS_FW_HOST_TABLE})
else()
  set(fw_host_dir ${CMAKE_CURRENT_BINARY_DIR}/host-table)
  ExternalProject_Add(fw_host_table
    SOURCE_DIR ${fw_dir}/host
    BINARY_DIR ${fw_host_dir}
    CMAKE_ARGS -DCMAKE_BUILD_TYPE=Release -DAUVLOS_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON
    USES_TERMINAL_BUILD ON)
  set(fw_host_exe ${fw_host_dir}/fw_table_host)
endif()

# auvsim for the firmware-in-the-loop tests: the one of a host build when AUVLOS_FW_HOST_AUVSIM names
# it (cmake/check.sh passes the release tree's), else built here by a host sub-build of auvlos
# (the simulator and auvsim only).
set(AUVLOS_FW_HOST_AUVSIM "" CACHE FILEPATH
    "A built auvsim of a host build, for the firmware-in-the-loop tests; empty: build one here")
if(AUVLOS_FW_HOST_AUVSIM)
  if(NOT EXISTS ${AUVLOS_FW_HOST_AUVSIM})
    message(FATAL_ERROR "AUVLOS_FW_HOST_AUVSIM=${AUVLOS_FW_HOST_AUVSIM}: no such file")
  endif()
  set(fw_auvsim ${AUVLOS_FW_HOST_AUVSIM})
else()
  set(fw_auvsim_dir ${CMAKE_CURRENT_BINARY_DIR}/host-auvsim)
  ExternalProject_Add(fw_host_auvsim
    SOURCE_DIR ${PROJECT_SOURCE_DIR}
    BINARY_DIR ${fw_auvsim_dir}
    CMAKE_ARGS -DCMAKE_BUILD_TYPE=Release -DAUVLOS_BUILD_TESTS=OFF -DAUVLOS_BUILD_BENCHMARKS=OFF
               -DAUVLOS_BUILD_PYTHON=OFF -DAUVLOS_INSTALL=OFF
    BUILD_COMMAND ${CMAKE_COMMAND} --build . --target auvsim
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON
    USES_TERMINAL_BUILD ON)
  set(fw_auvsim ${fw_auvsim_dir}/apps/auvsim/auvsim)
endif()
find_program(AUVLOS_FW_PYTHON NAMES python3 REQUIRED)

# --- tests (ctest in this build directory) ---------------------------------------------------
enable_testing()
set(fw_qemu_args -DQEMU=${AUVLOS_FW_QEMU} -DMACHINE=${AUVLOS_FW_QEMU_MACHINE}
                 -DCPU=${AUVLOS_FW_QEMU_CPU})
set(fw_table_out ${CMAKE_CURRENT_BINARY_DIR}/table_${fw}.txt)
# The closed loop's figures (check_fil.py): through the C++ image and through the C API image.
set(fw_fil_figures ${CMAKE_CURRENT_BINARY_DIR}/fil_figures_${fw}.txt)
set(fw_fil_c_figures ${CMAKE_CURRENT_BINARY_DIR}/fil_c_figures_${fw}.txt)
set(p "fw_${fw}: ")

foreach(image fw_example_${fw} fw_example_c_${fw} fw_table_${fw} fw_fil_${fw} fw_fil_c_${fw})
  add_test(NAME "${p}${image} links no heap or C++ runtime symbols"
           COMMAND ${CMAKE_COMMAND} -DNM=${AUVLOS_FW_NM} -DIMAGE=$<TARGET_FILE:${image}>
                   -P ${fw_dir}/cmake/check_symbols.cmake)
endforeach()
add_test(NAME "${p}symbol check names malloc in the heap canary"
         COMMAND ${CMAKE_COMMAND} -DNM=${AUVLOS_FW_NM} -DIMAGE=$<TARGET_FILE:fw_heap_canary_${fw}>
                 -DEXPECT=malloc -P ${fw_dir}/cmake/check_symbols.cmake)
# The images' core leaves out what the demo does not fly: no LQR heading law, DARE solver,
# depth hold or vector field is compiled into it. The full core, which has them all, shows
# that the check finds them.
set(fw_left_out "LqrHeading;solveDare;designLqrHeading;DepthHold;LineField;OrbitField")
add_test(NAME "${p}the images' core links no LQR, DARE, depth-hold or field code"
         COMMAND ${CMAKE_COMMAND} -DNM=${AUVLOS_FW_NM} -DIMAGE=$<TARGET_OBJECTS:fw_core_${fw}>
                 "-DABSENT=${fw_left_out}" -P ${fw_dir}/cmake/check_symbols.cmake)
add_test(NAME "${p}the left-out check finds the LQR and DARE code in the full core"
         COMMAND ${CMAKE_COMMAND} -DNM=${AUVLOS_FW_NM} -DIMAGE=$<TARGET_OBJECTS:fw_core_full_${fw}>
                 "-DABSENT=${fw_left_out}" -DEXPECT=solveDare -P ${fw_dir}/cmake/check_symbols.cmake)
# The fault canary must end through the fault handler's own path (its marker and exit status
# 1): a hang, a main that returned or a run that ended otherwise fails.
add_test(NAME "${p}a fault ends the QEMU run through the fault handler"
         COMMAND ${CMAKE_COMMAND} ${fw_qemu_args} -DIMAGE=$<TARGET_FILE:fw_fault_canary_${fw}>
                 -DEXPECT_FAULT=ON -P ${fw_dir}/cmake/run_qemu.cmake)

add_test(NAME "${p}example image runs its interrupt-driven loop under QEMU"
         COMMAND ${CMAKE_COMMAND} ${fw_qemu_args} -DIMAGE=$<TARGET_FILE:fw_example_${fw}>
                 -P ${fw_dir}/cmake/run_qemu.cmake)
add_test(NAME "${p}C example image runs its interrupt-driven loop under QEMU"
         COMMAND ${CMAKE_COMMAND} ${fw_qemu_args} -DIMAGE=$<TARGET_FILE:fw_example_c_${fw}>
                 -P ${fw_dir}/cmake/run_qemu.cmake)
add_test(NAME "${p}table image runs under QEMU"
         COMMAND ${CMAKE_COMMAND} ${fw_qemu_args} -DIMAGE=$<TARGET_FILE:fw_table_${fw}>
                 -DOUTPUT=${fw_table_out} -P ${fw_dir}/cmake/run_qemu.cmake)
set_tests_properties("${p}table image runs under QEMU" PROPERTIES FIXTURES_SETUP fw_table_${fw})
# Each value of the target's table within the ULP the target is allowed (ceilings.cmake,
# table_max_ulps): the comparison prints the worst distance it saw and the allowance.
include(${fw_dir}/ceilings.cmake)
set(fw_table_ulps_var AUVLOS_FW_CEILING_${fw}_table_max_ulps)
if(NOT DEFINED ${fw_table_ulps_var})
  message(FATAL_ERROR "apps/firmware/ceilings.cmake sets no ${fw_table_ulps_var}")
endif()
add_test(NAME "${p}target table matches the host table"
         COMMAND ${fw_host_exe} --scalar ${AUVLOS_FW_SCALAR} --compare ${fw_table_out}
                 --ulps ${${fw_table_ulps_var}})
add_test(NAME "${p}figures stay within the committed ceilings"
         COMMAND ${CMAKE_COMMAND} -DTARGET=${fw} -DFIGURES=${fw_table_out}
                 -DSIZE=${AUVLOS_FW_SIZE} -DCORE_OBJECT=$<TARGET_OBJECTS:fw_core_full_${fw}>
                 -DMIN_CORE_OBJECT=$<TARGET_OBJECTS:fw_core_${fw}>
                 -DFIL_FIGURES=${fw_fil_figures},${fw_fil_c_figures}
                 -DCEILINGS=${fw_dir}/ceilings.cmake
                 -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/figures_${fw}.txt
                 -P ${fw_dir}/cmake/check_figures.cmake)
set_tests_properties("${p}target table matches the host table"
                     "${p}figures stay within the committed ceilings"
                     PROPERTIES FIXTURES_REQUIRED fw_table_${fw})

# Firmware in the loop (docs/firmware-in-the-loop.md): auvsim flies three_wp through the images
# under QEMU over the link; each case's expected outcome is derived in check_fil.py.
set(fw_fil_out ${CMAKE_CURRENT_BINARY_DIR}/fil)
set(fw_three_wp ${PROJECT_SOURCE_DIR}/scenarios/three_wp.yaml)
# auvlos_fw_fil_test(<name> <case> <image> [args...])
function(auvlos_fw_fil_test name case image)
  add_test(NAME "${p}${name}"
           COMMAND ${AUVLOS_FW_PYTHON} ${fw_dir}/cmake/check_fil.py ${case} --auvsim ${fw_auvsim}
                   --image $<TARGET_FILE:${image}> --scenario ${fw_three_wp}
                   --out ${fw_fil_out}/${image}-${case} ${ARGN})
  set_tests_properties("${p}${name}" PROPERTIES TIMEOUT 900)
endfunction()
if(AUVLOS_FW_SCALAR STREQUAL "float")
  set(fil_case float-three-wp)
else()
  set(fil_case double-three-wp)
endif()
auvlos_fw_fil_test("three_wp flown through the firmware-in-the-loop image completes like the host run"
                   ${fil_case} fw_fil_${fw} --figures ${fw_fil_figures})
set_tests_properties("${p}three_wp flown through the firmware-in-the-loop image completes like the host run"
                     PROPERTIES FIXTURES_SETUP fw_fil_${fw})
set_tests_properties("${p}figures stay within the committed ceilings" PROPERTIES FIXTURES_REQUIRED
                     "fw_table_${fw};fw_fil_${fw}")
auvlos_fw_fil_test("three_wp flown through the C API firmware-in-the-loop image completes like the host run"
                   ${fil_case} fw_fil_c_${fw} --figures ${fw_fil_c_figures} --figure-prefix fil_c)
set_tests_properties("${p}three_wp flown through the C API firmware-in-the-loop image completes like the host run"
                     PROPERTIES FIXTURES_SETUP fw_fil_${fw})
if(AUVLOS_FW_SCALAR STREQUAL "float")
  # The link's faults, the UART, the budget and the failure paths: once, on the M4F image.
  auvlos_fw_fil_test("a dropped NAV frame: one dead-reckoned tick, the mission completes" fault-drop fw_fil_${fw})
  auvlos_fw_fil_test("a late NAV frame: counted late by the image, one dead-reckoned tick" fault-late fw_fil_${fw})
  auvlos_fw_fil_test("a corrupted byte: the image's CRC refuses the frame, one dead-reckoned tick"
                     fault-corrupt fw_fil_${fw})
  auvlos_fw_fil_test("a stuck link for 5 s: commands held, the image dead-reckons and goes stale, resynchronises"
                     fault-stuck fw_fil_${fw})
  auvlos_fw_fil_test("the image hung mid-mission: its watchdog resets it, the host resumes the mission"
                     fault-reset fw_fil_${fw})
  auvlos_fw_fil_test("the UART link flies the same ticks as the Ethernet link" uart fw_fil_${fw})
  auvlos_fw_fil_test("a tick over the budget is flagged" budget fw_fil_${fw})
  auvlos_fw_fil_test("an image that does not answer is refused within the timeout" no-answer fw_fil_${fw}
                     --other-image $<TARGET_FILE:fw_example_${fw}>)
  auvlos_fw_fil_test("SIGTERM stops the run and QEMU with it" sigterm fw_fil_${fw})
  auvlos_fw_fil_test("QEMU killed mid-mission ends the run as link_lost with its outputs" qemu-killed fw_fil_${fw})
endif()
