cmake_policy(SET CMP0110 NEW)  # test names are sentences
# Tests of the C API (include/auvlos/auvlos.h, library auvlos::c):
#  - capi_mission: a C99 program (strict flags) flying a mission through the C API with a
#    kinematic vehicle, and its statuses on bad input;
#  - test_capi: Catch2, the C API against the C++ Mission on the same inputs, bit-equal.
add_executable(capi_mission capi_mission.c)
target_link_libraries(capi_mission PRIVATE auvlos::c m)
set_target_properties(capi_mission PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(capi_mission PRIVATE -Wall -Wextra -Wpedantic -Werror -ffp-contract=off)
add_test(NAME "capi_mission flies a mission through the C API and rejects bad input"
         COMMAND capi_mission)

auvlos_add_catch_test(test_capi SOURCES test_capi_matches_cpp.cpp LIBS auvlos::c)
target_compile_options(test_capi PRIVATE -ffp-contract=off)

# One mission, every front end: simulator, replay of its log, C API -- bit-equal commands.
if(TARGET auvlos::sim)
  auvlos_add_catch_test(test_capi_sim SOURCES test_one_mission_three_front_ends.cpp LIBS auvlos::c auvlos::sim)
endif()
