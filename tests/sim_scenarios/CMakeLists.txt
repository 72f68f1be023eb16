# Each scenario in scenarios/ flown by the built auvsim, its summary checked against what the
# scenario is meant to show. Also hands the auvsim and auvcampaign paths to the command-line
# tests of test_sim.
if(NOT TARGET auvsim)
  return()
endif()
if(TARGET test_sim)
  target_compile_definitions(test_sim PRIVATE AUVSIM_EXE="$<TARGET_FILE:auvsim>")
  add_dependencies(test_sim auvsim)
  if(TARGET auvcampaign)
    target_compile_definitions(test_sim PRIVATE AUVCAMPAIGN_EXE="$<TARGET_FILE:auvcampaign>")
    add_dependencies(test_sim auvcampaign)
  endif()
endif()

function(auvlos_scenario_test name expect_exit)
  add_test(NAME scenario_${name}
           COMMAND ${CMAKE_COMMAND} -DAUVSIM=$<TARGET_FILE:auvsim>
                   -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/${name}.yaml
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/${name} -DEXPECT_EXIT=${expect_exit}
                   "-DCHECKS=${ARGN}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_run.cmake)
endfunction()

# Statistics count each leg from its own capture (|y_e|, |z_e| < guidance.capture_m) to its end.
# The seed's mission: all three waypoints, corner overshoot (the turns start at the corners,
# along-track switching, 3 deg/s reference) under 10 m, no depth excursion on the 5 -> 15 m dive,
# the last waypoint met at its end plane.
auvlos_scenario_test(three_wp 0 "vehicle=remus100" "reached=true" "waypoints_reached=3" "waypoints_passed=0" "cross_track_rms_m<3" "cross_track_max_m<10"
                     "vertical_track_max_m<0.5" "final_position_error_m<0.5")
# The torpedo: its fins allocated as (delta_r, -delta_r, -delta_s, delta_s) make the REMUS 100's
# side force and moments without its fin drag (torpedo.md: full-rudder turn 3.40 against 3.35
# deg/s), so the same mission flown with the same gains meets the same bounds.
auvlos_scenario_test(three_wp_torpedo 0 "vehicle=torpedo" "reached=true" "waypoints_reached=3" "waypoints_passed=0" "cross_track_rms_m<3"
                     "cross_track_max_m<10" "vertical_track_max_m<0.5" "final_position_error_m<0.5")
# A 2.5 m, 0.3 m hull with the published (unscaled) fins turns at 15 deg rudder on a radius of
# R = 85 m at 1.25 m/s (docs/simulator.md, measured). Switching at the corner, a 45 deg turn at
# that radius ends R (1 - cos 45 deg) = 25 m off the new leg: the overshoot cannot be smaller and
# the mission still completes with every waypoint reached.
auvlos_scenario_test(three_wp_torpedo_2_5m 0 "reached=true" "waypoints_reached=3" "waypoints_passed=0"
                     "cross_track_max_m>20" "cross_track_max_m<35" "vertical_track_max_m<0.5" "final_position_error_m<0.5")
auvlos_scenario_test(depth_3d 0 "reached=true" "waypoints_reached=3" "vertical_track_rms_m<0.5" "vertical_track_max_m<1")
# Plain LOS in the 0.4 m/s cross current settles where its heading atan(y_e / Delta) crabs
# against the current: sin(psi) = V_c / u_r with u_r = 1.3 + 0.4 sin(psi) through the water,
# psi = 16.4 deg, y_e = 15 m * tan(psi) = 4.4 m. ALOS removes the offset.
auvlos_scenario_test(cross_current_los 0 "reached=true" "final_position_error_m>4" "final_position_error_m<5"
                     "cross_track_rms_m>4")
auvlos_scenario_test(cross_current_alos 0 "reached=true" "final_position_error_m<0.5" "cross_track_rms_m<1.5")
# The crab geometry does not depend on the vehicle: the torpedo settles at the same 4.4 m.
auvlos_scenario_test(cross_current_los_torpedo 0 "reached=true" "final_position_error_m>4" "final_position_error_m<5"
                     "cross_track_rms_m>4")
auvlos_scenario_test(cross_current_alos_torpedo 0 "reached=true" "final_position_error_m<0.5" "cross_track_rms_m<1.5")
# Survey: legs re-captured after each corner and flown within about 1 m RMS; the radius rule
# switches when the remaining along-track distance is R = 20 m, so each corner is left at
# sqrt(R^2 + y_e^2) from it: a hair over R (passed) or at R (reached); never more than
# 20.5 m with the leg captured (|y_e| < 4.5 m).
auvlos_scenario_test(lawnmower 0 "reached=true" "waypoints_total=7" "worst_miss_m<20.5" "cross_track_rms_m<1.5"
                     "cross_track_max_m<4" "final_position_error_m<20.5")
auvlos_scenario_test(obstacles_planner 0 "reached=true" "final_position_error_m<1" "cross_track_rms_m<2")
auvlos_scenario_test(local_minimum 1 "status=local_minimum" "reached=false")
# Orbit: settles about 2 U / (w k) = 0.65 m outside the circle (see the scenario header).
auvlos_scenario_test(orbit_field 0 "reached=true" "captured=true" "cross_track_max_m<1.2" "final_position_error_m<1")
# Navigation faults: each kind reported (1 s of NaN at 50 Hz held; drop and freeze stale after
# 1 s; the jump and its end each taken over), and the mission still completed.
auvlos_scenario_test(nav_faults 0 "reached=true" "waypoints_reached=2" "nav_non_finite_ticks=50" "nav_held_ticks=50"
                     "nav_stale_ticks>0" "nav_jumps_accepted=2" "nav_jump_ticks>0" "final_position_error_m<1")

# The command-line tests parse the JSON the tools write (RFC 8259) with nlohmann/json.
if(TARGET test_sim)
  find_package(nlohmann_json 3.10 REQUIRED)
  target_link_libraries(test_sim PRIVATE nlohmann_json::nlohmann_json)
endif()
