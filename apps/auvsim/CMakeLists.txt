# auvsim: fly one YAML scenario through the closed loop, write log.csv and summary.json.
if(NOT TARGET auvlos::sim)
  return()
endif()
add_executable(auvsim main.cpp)
target_link_libraries(auvsim PRIVATE auvlos::sim CLI11::CLI11)
target_compile_definitions(auvsim PRIVATE AUVSIM_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_run.py")
auvlos_set_warnings(auvsim)
