# Collect the firmware figures of one target and fail if any grows past its committed
# ceiling (apps/firmware/ceilings.cmake).
#
#   cmake -DTARGET=m4 -DFIGURES=table_m4.txt -DSIZE=arm-none-eabi-size -DCORE_OBJECT=gnc_core_full.o
#         -DMIN_CORE_OBJECT=gnc_core.o -DCEILINGS=ceilings.cmake [-DOUTPUT=figures_m4.txt]
#         [-DFIL_FIGURES=fil_figures_m4.txt,fil_c_figures_m4.txt]
#         -P check_figures.cmake
#
# Figures:
#  core_text_bytes, core_data_bytes, core_bss_bytes   arm-none-eabi-size of the full core object
#                                 (every feature)
#  min_core_text_bytes, min_core_data_bytes, min_core_bss_bytes   the same of the images' core
#                                 (the demo's feature set)
#  stack_static_max_frame_bytes   largest frame in the images' core object's -fstack-usage file
#  stack_static_tick_frame_bytes  frame of Mission::update itself (callees not included)
#  tick_stack_painted_bytes       deepest stack of one tick under QEMU, libm included
#  tick_instructions_max/_mean    instructions per tick under QEMU -icount shift=0
#  fil_tick_instructions_max/_mean  the same in the closed loop: three_wp flown through the
#                                 firmware-in-the-loop image; fil_c_*: the C API image
#                                 (-DFIL_FIGURES=<files, comma-separated>, written by check_fil.py)
cmake_policy(VERSION 3.16)
foreach(v TARGET FIGURES SIZE CORE_OBJECT MIN_CORE_OBJECT CEILINGS)
  if(NOT ${v})
    message(FATAL_ERROR "check_figures.cmake: -D${v}=... is required")
  endif()
endforeach()

set(names "")
macro(add_figure name value)
  set(figure_${name} ${value})
  list(APPEND names ${name})
endmacro()

# Sizes of the core objects.
macro(add_size_figures prefix object)
  execute_process(COMMAND ${SIZE} -B ${object} OUTPUT_VARIABLE size_out RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT size_out MATCHES "\n *([0-9]+)[ \t]+([0-9]+)[ \t]+([0-9]+)")
    message(FATAL_ERROR "cannot read the size of ${object}: ${size_out}")
  endif()
  add_figure(${prefix}_text_bytes ${CMAKE_MATCH_1})
  add_figure(${prefix}_data_bytes ${CMAKE_MATCH_2})
  add_figure(${prefix}_bss_bytes ${CMAKE_MATCH_3})
endmacro()
add_size_figures(core ${CORE_OBJECT})
add_size_figures(min_core ${MIN_CORE_OBJECT})

# Largest frame in the -fstack-usage file written next to the images' core object (what flies).
string(REGEX REPLACE "\\.[^./]+$" ".su" su_file "${MIN_CORE_OBJECT}")
if(NOT EXISTS ${su_file})
  message(FATAL_ERROR "no stack-usage file ${su_file} (is the core built with -fstack-usage?)")
endif()
file(STRINGS ${su_file} su_lines)
set(max_frame 0)
set(max_frame_fn "")
set(tick_frame "")
foreach(line IN LISTS su_lines)
  if(line MATCHES "^(.*)\t([0-9]+)\t([a-z,]+)$")
    set(fn "${CMAKE_MATCH_1}")
    set(frame ${CMAKE_MATCH_2})
    set(kind ${CMAKE_MATCH_3})
    if(NOT kind STREQUAL "static")
      message(WARNING "frame of ${fn} is ${kind}, not static")
    endif()
    if(frame GREATER max_frame)
      set(max_frame ${frame})
      set(max_frame_fn "${fn}")
    endif()
    if(fn MATCHES "Mission<T, N(, Features)?>::update\\(")
      set(tick_frame ${frame})
    endif()
  endif()
endforeach()
add_figure(stack_static_max_frame_bytes ${max_frame})
if(NOT tick_frame STREQUAL "")
  add_figure(stack_static_tick_frame_bytes ${tick_frame})
endif()

# Figures printed by the test image under QEMU, and those of the closed loop.
file(STRINGS ${FIGURES} figure_lines REGEX "^figure ")
string(REPLACE "," ";" fil_files "${FIL_FIGURES}")
foreach(fil_file IN LISTS fil_files)
  if(NOT EXISTS ${fil_file})
    message(FATAL_ERROR "no closed-loop figures ${fil_file} (the firmware-in-the-loop three_wp tests write them)")
  endif()
  file(STRINGS ${fil_file} fil_lines REGEX "^figure ")
  list(APPEND figure_lines ${fil_lines})
endforeach()
foreach(line IN LISTS figure_lines)
  if(line MATCHES "^figure ([a-z_]+) ([0-9]+)$")
    add_figure(${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
  endif()
endforeach()

include(${CEILINGS})
set(report "auvlos firmware figures, target ${TARGET}:\n")
set(failed "")
foreach(name IN LISTS names)
  set(ceiling_var AUVLOS_FW_CEILING_${TARGET}_${name})
  if(DEFINED ${ceiling_var})
    set(ceiling ${${ceiling_var}})
    if(figure_${name} GREATER ceiling)
      set(verdict "OVER CEILING")
      list(APPEND failed ${name})
    else()
      set(verdict "ok")
    endif()
    string(APPEND report "  ${name} = ${figure_${name}} (ceiling ${ceiling}) ${verdict}\n")
  else()
    string(APPEND report "  ${name} = ${figure_${name}}\n")
  endif()
endforeach()
string(APPEND report "  largest static frame: ${max_frame_fn}\n")
set(required_figures tick_instructions_max tick_stack_painted_bytes core_text_bytes min_core_text_bytes
                     stack_static_tick_frame_bytes)
if(FIL_FIGURES)
  list(APPEND required_figures fil_tick_instructions_max fil_tick_instructions_mean fil_c_tick_instructions_max
       fil_c_tick_instructions_mean)
endif()
foreach(required IN LISTS required_figures)
  if(NOT DEFINED figure_${required})
    list(APPEND failed "${required} (missing)")
  endif()
endforeach()
if(OUTPUT)
  file(WRITE ${OUTPUT} "${report}")
endif()
message("${report}")
if(failed)
  message(FATAL_ERROR "figures past their ceiling: ${failed}")
endif()
