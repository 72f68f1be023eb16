# auvreplay: a scenario's guidance (and controllers) replayed on a navigation log.
if(NOT TARGET auvlos::sim)
  return()
endif()
add_executable(auvreplay main.cpp)
target_link_libraries(auvreplay PRIVATE auvlos::sim CLI11::CLI11)
auvlos_set_warnings(auvreplay)
auvlos_tool(auvreplay)

# The command-line tests in test_sim run the built auvreplay. test_sim is created later (tests/
# comes after apps/), so hand the path over once the top-level directory is processed.
function(auvlos_replay_hand_to_tests)
  if(TARGET test_sim AND TARGET auvreplay)
    target_compile_definitions(test_sim PRIVATE AUVREPLAY_EXE="$<TARGET_FILE:auvreplay>")
    add_dependencies(test_sim auvreplay)
  endif()
endfunction()
if(CMAKE_VERSION VERSION_GREATER_EQUAL 3.19)
  cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL auvlos_replay_hand_to_tests)
endif()
