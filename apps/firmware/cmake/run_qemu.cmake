# Run a semihosting image under qemu-system-arm with a deterministic instruction clock.
#
#   cmake -DQEMU=qemu-system-arm -DMACHINE=mps2-an386 -DCPU=cortex-m4 -DIMAGE=app.elf
#         [-DOUTPUT=file.txt] [-DEXPECT_FAULT=ON] -P run_qemu.cmake
#
# Passes when the image ends the run itself within 60 s: by default with exit status 0 (main
# returned 0) and without the fault marker; with EXPECT_FAULT, through the start-up code's
# fault path: exit status 1 and the line AUVLOS_FW_FAULT_MARKER (common/startup.h) on the
# semihosting console. A run that does not end in time fails in both modes, so a fault handler
# that hangs fails the fault test instead of passing it.
cmake_policy(VERSION 3.16)
foreach(v QEMU MACHINE CPU IMAGE)
  if(NOT ${v})
    message(FATAL_ERROR "run_qemu.cmake: -D${v}=... is required")
  endif()
endforeach()
set(timeout_s 60)
# The marker, from the header the start-up code prints it from (one definition).
file(STRINGS ${CMAKE_CURRENT_LIST_DIR}/../common/startup.h marker_line
     REGEX "^#define AUVLOS_FW_FAULT_MARKER \"[^\"]+\"$")
if(NOT marker_line MATCHES "\"([^\"]+)\"")
  message(FATAL_ERROR "run_qemu.cmake: no AUVLOS_FW_FAULT_MARKER in common/startup.h")
endif()
set(marker "${CMAKE_MATCH_1}")
execute_process(
  COMMAND ${QEMU} -M ${MACHINE} -cpu ${CPU} -nographic -monitor none -serial none
          -semihosting-config enable=on,target=native -icount shift=0,sleep=off -kernel ${IMAGE}
  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc TIMEOUT ${timeout_s})
if(OUTPUT)
  file(WRITE ${OUTPUT} "${out}${err}")  # semihosting writes to stderr
endif()
message("${out}${err}")
get_filename_component(image_name ${IMAGE} NAME)
string(FIND "${out}${err}" "${marker}" marker_at)
if(NOT rc MATCHES "^[0-9]+$")
  message(FATAL_ERROR "${image_name} under ${MACHINE}: did not end within ${timeout_s} s (${rc})")
endif()
if(marker_at EQUAL -1)
  set(seen "without")
else()
  set(seen "with")
endif()
if(EXPECT_FAULT)
  if(NOT rc EQUAL 1 OR marker_at EQUAL -1)
    message(FATAL_ERROR "${image_name} under ${MACHINE}: exit status ${rc} ${seen} the fault marker "
                        "'${marker}'; expected exit status 1 with it (the fault handler's path)")
  endif()
  message(STATUS "${image_name}: ended through the fault path (exit status 1, '${marker}')")
elseif(NOT rc EQUAL 0 OR NOT marker_at EQUAL -1)
  message(FATAL_ERROR "${image_name} under ${MACHINE}: exit status ${rc} ${seen} the fault marker (fault or failure)")
endif()
