# auvsim: fly one YAML scenario through the closed loop, write log.csv and summary.json.
if(NOT TARGET auvlos::sim)
  return()
endif()
add_executable(auvsim main.cpp)
target_link_libraries(auvsim PRIVATE auvlos::sim auvlos_tool_common CLI11::CLI11)
auvlos_set_warnings(auvsim)
auvlos_tool(auvsim SCRIPTS plot_run.py ${AUVLOS_VIEW_FILES})
