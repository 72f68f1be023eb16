# Each scenario in scenarios/ flown by the built auvsim, its summary checked against what the
# scenario is meant to show. Also hands the auvsim path to the command-line tests of test_sim.
if(NOT TARGET auvsim)
  return()
endif()
if(TARGET test_sim)
  target_compile_definitions(test_sim PRIVATE AUVSIM_EXE="$<TARGET_FILE:auvsim>")
  add_dependencies(test_sim auvsim)
endif()

function(auvlos_scenario_test name expect_exit)
  add_test(NAME scenario_${name}
           COMMAND ${CMAKE_COMMAND} -DAUVSIM=$<TARGET_FILE:auvsim>
                   -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/${name}.yaml
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/${name} -DEXPECT_EXIT=${expect_exit}
                   "-DCHECKS=${ARGN}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_run.cmake)
endfunction()

# The seed's mission: all three waypoints, cross-track small after capture, no depth excursion.
auvlos_scenario_test(three_wp 0 "reached=true" "waypoints_reached=3" "cross_track_rms_m<4" "vertical_track_max_m<1"
                     "final_position_error_m<2")
auvlos_scenario_test(depth_3d 0 "reached=true" "waypoints_reached=3" "vertical_track_rms_m<1" "vertical_track_max_m<2")
# Plain LOS keeps a steady offset in the cross current; ALOS removes it (bounds from one run each,
# with a wide gap between them: the pair must stay on opposite sides of 2.5 m).
auvlos_scenario_test(cross_current_los 0 "reached=true" "final_position_error_m>2.5")
auvlos_scenario_test(cross_current_alos 0 "reached=true" "final_position_error_m<1" "cross_track_rms_m<2.5")
auvlos_scenario_test(lawnmower 0 "reached=true" "waypoints_reached=7" "waypoints_total=7")
auvlos_scenario_test(obstacles_planner 0 "reached=true" "final_position_error_m<3")
auvlos_scenario_test(local_minimum 1 "status=local_minimum" "reached=false")
# Orbit: settles about 2 U / (w k) = 0.65 m outside the circle (see the scenario header).
auvlos_scenario_test(orbit_field 0 "reached=true" "captured=true" "cross_track_max_m<1.2" "final_position_error_m<1")
