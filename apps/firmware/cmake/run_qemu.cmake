# Run a semihosting image under qemu-system-arm with a deterministic instruction clock.
#
#   cmake -DQEMU=qemu-system-arm -DMACHINE=mps2-an386 -DCPU=cortex-m4 -DIMAGE=app.elf
#         [-DOUTPUT=file.txt] -P run_qemu.cmake
#
# Fails when QEMU exits non-zero (main returned non-zero, or a fault ended the run through
# the start-up code's semihosting exit) or does not finish within 60 s.
cmake_policy(VERSION 3.16)
foreach(v QEMU MACHINE CPU IMAGE)
  if(NOT ${v})
    message(FATAL_ERROR "run_qemu.cmake: -D${v}=... is required")
  endif()
endforeach()
execute_process(
  COMMAND ${QEMU} -M ${MACHINE} -cpu ${CPU} -nographic -monitor none -serial none
          -semihosting-config enable=on,target=native -icount shift=0,sleep=off -kernel ${IMAGE}
  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc TIMEOUT 60)
if(OUTPUT)
  file(WRITE ${OUTPUT} "${out}${err}")  # semihosting writes to stderr
endif()
message("${out}${err}")
if(NOT rc EQUAL 0)
  get_filename_component(image_name ${IMAGE} NAME)
  message(FATAL_ERROR "${image_name} under ${MACHINE}: exit status '${rc}' (fault or failure)")
endif()
