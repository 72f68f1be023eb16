# The core Mission (include/auvlos/mission/mission.hpp). Its own target: the tests count the
# entries into the DARE solver, which the core compiles in only with AUVLOS_COUNT_DARE_SOLVES
# (test instrumentation; never defined in the library or firmware builds).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
auvlos_add_catch_test(test_mission SOURCES ${sources})
target_compile_definitions(test_mission PRIVATE AUVLOS_COUNT_DARE_SOLVES)
