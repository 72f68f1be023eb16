# Fuzz targets (docs/fuzzing.md). Each target file defines LLVMFuzzerTestOneInput.
#  - Always (with the tests): a corpus replay runner per target, `fuzz_corpus_<target>` under
#    ctest, which feeds every file of tests/fuzz/corpus/<target>/ once (any compiler).
#  - With AUVLOS_BUILD_FUZZERS=ON and clang: the libFuzzer binaries `<target>` themselves
#    (preset `asan`; cmake/check.sh fuzz runs them for a bounded time).
set(AUVLOS_FUZZ_TARGETS fuzz_guidance_tick fuzz_field_planner)
if(TARGET auvlos::sim)
  list(APPEND AUVLOS_FUZZ_TARGETS fuzz_scenario_loader fuzz_navlog_reader)
  find_package(CLI11 2.1 QUIET)
  if(CLI11_FOUND)
    list(APPEND AUVLOS_FUZZ_TARGETS fuzz_command_line)
  endif()
endif()

function(auvlos_fuzz_link target name)
  target_link_libraries(${target} PRIVATE auvlos::core)
  if(name MATCHES "^fuzz_(scenario_loader|navlog_reader|command_line)$")
    target_link_libraries(${target} PRIVATE auvlos::sim)
  endif()
  if(name STREQUAL "fuzz_command_line")
    target_link_libraries(${target} PRIVATE CLI11::CLI11)
  endif()
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
  auvlos_set_warnings(${target})
endfunction()

set(fuzzers OFF)
if(AUVLOS_BUILD_FUZZERS)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(fuzzers ON)
  else()
    message(WARNING "AUVLOS_BUILD_FUZZERS needs clang (libFuzzer); got ${CMAKE_CXX_COMPILER_ID}: "
                    "only the corpus replay runners are built")
  endif()
endif()

# Each target file is compiled once (an object library) and linked twice: with the replay
# main, and, with libFuzzer, as the fuzzer itself. For the fuzzer its code carries the
# coverage hooks; the replay runner gets the sanitizer runtime's no-op ones.
foreach(name IN LISTS AUVLOS_FUZZ_TARGETS)
  add_library(${name}_obj OBJECT ${name}.cpp)
  auvlos_fuzz_link(${name}_obj ${name})
  add_executable(${name}_replay corpus_runner.cpp $<TARGET_OBJECTS:${name}_obj>)
  auvlos_fuzz_link(${name}_replay ${name})
  add_test(NAME fuzz_corpus_${name}
           COMMAND ${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(fuzzers)
    target_compile_options(${name}_obj PRIVATE -fsanitize=fuzzer-no-link
      -fsanitize-coverage-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/coverage_ignorelist.txt)
    add_executable(${name} $<TARGET_OBJECTS:${name}_obj>)
    auvlos_fuzz_link(${name} ${name})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  endif()
endforeach()
