# Symbol check of a linked firmware image: fails, naming each symbol, when the image
# contains heap, C++ runtime-support or abort/assert symbols.
#
#   cmake -DNM=arm-none-eabi-nm -DIMAGE=app.elf [-DEXPECT=malloc] -P check_symbols.cmake
#   cmake -DNM=arm-none-eabi-nm -DIMAGE=core.o "-DABSENT=LqrHeading;solveDare" [-DEXPECT=solveDare]
#         -P check_symbols.cmake
#
# With ABSENT, the forbidden symbols are instead those whose demangled name contains one of
# the listed words (code a reduced feature set must leave out; an object file works too).
# With EXPECT, the check is inverted for a canary: it passes only when a found symbol is, or
# (with ABSENT) contains, EXPECT (so the check itself is shown to work).
cmake_policy(VERSION 3.16)
if(NOT NM OR NOT IMAGE)
  message(FATAL_ERROR "usage: cmake -DNM=<nm> -DIMAGE=<elf> [-DABSENT=<words>] [-DEXPECT=<symbol>] -P check_symbols.cmake")
endif()
execute_process(COMMAND ${NM} -C ${IMAGE} OUTPUT_VARIABLE listing RESULT_VARIABLE rc
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NM} failed on ${IMAGE}: ${err}")
endif()

# Exact names (also their newlib reentrant forms _name_r) and prefixes.
set(forbidden_names malloc free realloc calloc _sbrk abort __assert_func __assert)
set(forbidden_prefixes "operator new" "operator delete" "__cxa_" "_Unwind_" "__gxx_personality")
set(forbidden_words "")  # anywhere in the name
if(DEFINED ABSENT)
  set(forbidden_names "")
  set(forbidden_prefixes "")
  set(forbidden_words ${ABSENT})
endif()

set(found "")
string(REPLACE "\n" ";" lines "${listing}")
foreach(line IN LISTS lines)
  # nm line: [address] type name ; the name may contain spaces after demangling.
  if(NOT line MATCHES "^[0-9a-fA-F]* *[A-Za-z] (.+)$")
    continue()
  endif()
  set(name "${CMAKE_MATCH_1}")
  set(hit FALSE)
  foreach(f IN LISTS forbidden_names)
    if(name STREQUAL f OR name STREQUAL "_${f}_r")
      set(hit TRUE)
    endif()
  endforeach()
  foreach(p IN LISTS forbidden_prefixes forbidden_words)
    string(FIND "${name}" "${p}" pos)
    if(pos EQUAL 0 OR (NOT pos EQUAL -1 AND p IN_LIST forbidden_words))
      set(hit TRUE)
    endif()
  endforeach()
  if(hit)
    list(APPEND found "${name}")
  endif()
endforeach()
list(REMOVE_DUPLICATES found)

get_filename_component(image_name ${IMAGE} NAME)
if(DEFINED EXPECT)
  set(expected_found FALSE)
  foreach(name IN LISTS found)
    if(name STREQUAL EXPECT OR (DEFINED ABSENT AND name MATCHES "${EXPECT}"))
      set(expected_found TRUE)
    endif()
  endforeach()
  if(expected_found)
    message(STATUS "symbol check of ${image_name} found ${EXPECT}, as a canary must: ${found}")
  else()
    message(FATAL_ERROR "symbol check of canary ${image_name} did not find ${EXPECT} (found: ${found})")
  endif()
  return()
endif()
if(found)
  string(REPLACE ";" "\n  " pretty "${found}")
  message(FATAL_ERROR "${image_name} links forbidden symbols:\n  ${pretty}")
endif()
if(DEFINED ABSENT)
  message(STATUS "${image_name}: no symbol containing any of ${ABSENT}")
else()
  message(STATUS "${image_name}: no heap, C++ runtime-support, abort or assert symbols")
endif()
