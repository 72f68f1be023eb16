# The two ways users consume auvlos, each built from scratch and run by ctest:
#  consumer_find_package      install this build tree into a fresh prefix, then build
#                             docs/examples (find_package(auvlos)) against that prefix, and
#                             find_sim/ (COMPONENTS sim) when the simulator was installed;
#  consumer_add_subdirectory  build a parent project that add_subdirectory()s this source tree;
#  consumer_c_only            a C-only project (find_package(auvlos COMPONENTS c)) builds and
#                             runs the C99 mission test against an install of this tree;
#  consumer_cross_subdirectory  a firmware project with its own arm-none-eabi toolchain file
#                             add_subdirectory()s this tree: it configures, builds auvlos::c
#                             in float with no soft-double calls (where the toolchain is).
# Both compile docs/examples/follow_line.cpp, the example shown in the README, and run it;
# readme_example_in_sync checks that the README shows those files as they are.
# The consumers use this build's compiler, generator, build type and flags (so the
# sanitizer build builds sanitized consumers).
set(consumer_args
  -DAUVLOS_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  -DGENERATOR=${CMAKE_GENERATOR}
  -DC_COMPILER=${CMAKE_C_COMPILER}
  -DC_FLAGS=${CMAKE_C_FLAGS}
  -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
  -DCXX_FLAGS=${CMAKE_CXX_FLAGS}
  -DEXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}
  -DBUILD_TYPE=$<CONFIG>)

# consumer(<mode> [-Dvar=value...]): the test consumer_<mode>, run_consumer.cmake in MODE <mode>.
function(consumer mode)
  add_test(NAME consumer_${mode}
    COMMAND ${CMAKE_COMMAND} ${consumer_args} -DMODE=${mode} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${mode} ${ARGN}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
  set_tests_properties(consumer_${mode} PROPERTIES TIMEOUT 300)
endfunction()

if(AUVLOS_INSTALL)
  consumer(find_package -DAUVLOS_BINARY_DIR=${PROJECT_BINARY_DIR})
  consumer(c_only -DAUVLOS_BINARY_DIR=${PROJECT_BINARY_DIR})
  # The installed tools (auvsim with its plots) from a moved prefix and another directory;
  # needs /usr/bin/python3 with matplotlib (cmake/deps.sh plots), as the plots do.
  if(TARGET auvsim AND TARGET auvcampaign AND TARGET auvreplay AND TARGET auvfields)
    consumer(installed_tools -DAUVLOS_BINARY_DIR=${PROJECT_BINARY_DIR})
  endif()
endif()
consumer(add_subdirectory)
find_program(AUVLOS_CROSS_GCC arm-none-eabi-gcc)
find_program(AUVLOS_CROSS_NM arm-none-eabi-nm)
if(AUVLOS_CROSS_GCC AND AUVLOS_CROSS_NM)
  consumer(cross_subdirectory -DNM=${AUVLOS_CROSS_NM})
else()
  message(STATUS "auvlos: no arm-none-eabi-gcc/nm; consumer_cross_subdirectory is left out (cmake/deps.sh firmware)")
endif()

add_test(NAME readme_example_in_sync
  COMMAND ${CMAKE_COMMAND} -DAUVLOS_SOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_snippets.cmake)

