# The two ways users consume auvlos, each built from scratch and run by ctest:
#  consumer_find_package      install this build tree into a fresh prefix, then build
#                             docs/examples (find_package(auvlos)) against that prefix, and
#                             find_sim/ (COMPONENTS sim) when the simulator was installed;
#  consumer_add_subdirectory  build a parent project that add_subdirectory()s this source tree.
# Both compile docs/examples/follow_line.cpp, the example shown in the README, and run it;
# readme_example_in_sync checks that the README shows those files as they are.
# The consumers use this build's compiler, generator, build type and flags (so the
# sanitizer build builds sanitized consumers).
set(consumer_args
  -DAUVLOS_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  -DGENERATOR=${CMAKE_GENERATOR}
  -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
  -DCXX_FLAGS=${CMAKE_CXX_FLAGS}
  -DEXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}
  -DBUILD_TYPE=$<CONFIG>)

if(AUVLOS_INSTALL)
  add_test(NAME consumer_find_package
    COMMAND ${CMAKE_COMMAND} ${consumer_args}
            -DMODE=find_package
            -DAUVLOS_BINARY_DIR=${PROJECT_BINARY_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/find_package
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
endif()

add_test(NAME consumer_add_subdirectory
  COMMAND ${CMAKE_COMMAND} ${consumer_args}
          -DMODE=add_subdirectory
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/add_subdirectory
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)

add_test(NAME readme_example_in_sync
  COMMAND ${CMAKE_COMMAND} -DAUVLOS_SOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_snippets.cmake)

set_tests_properties(consumer_add_subdirectory PROPERTIES TIMEOUT 300)
if(AUVLOS_INSTALL)
  set_tests_properties(consumer_find_package PROPERTIES TIMEOUT 300)
endif()
