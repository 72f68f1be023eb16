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
# Each bound below is one of two kinds, and its comment says which:
# - derived: it follows from the set-up's physics or geometry, as the comment works out;
# - margin: a regression margin over the figure measured when it was set (named): tracking RMS
#   and a few maxima that no simple model predicts; it fails a change that makes them clearly
#   worse, it does not say what the figure should be.
# Turn geometry used below: a turn of Delta chi started at the corner (along-track switching)
# cannot end closer to the new leg than R_min (1 - cos Delta chi), R_min = 21.8 m the REMUS 100's
# (and the torpedo's) full-rudder circle at 1.3 m/s (docs/simulator.md, "Measured figures").
#
# three_wp, the seed's mission: all three waypoints reached, none passed (derived: the legs are
# captured long before their ends). Corner overshoot: derived from below, 45 deg turns:
# 21.8 x (1 - cos 45 deg) = 6.4 m; from above a margin, under 10 m (measured 9.28 m: the 3 deg/s
# reference's arc, 24.8 x 0.293 = 7.3 m, plus the turn's delays). Cross-track RMS under 3 m
# (margin, measured 2.62 m), vertical-track under 0.5 m on the 5 -> 15 m dive (margin, measured
# 0.17 m). Final error under 0.5 m (derived: LOS closes |y_e| <= Delta at a rate of at least
# U / (sqrt(2) Delta), a time constant of 16 s, and after the last corner's overshoot (about
# 25 s into the 200 m leg) more than 120 s remain: 10 m x e^-7 = 0.01 m, the rest of the bound
# room for the heading loop's lag).
auvlos_scenario_test(three_wp 0 "vehicle=remus100" "reached=true" "waypoints_reached=3" "waypoints_passed=0" "cross_track_rms_m<3" "cross_track_max_m>6.3" "cross_track_max_m<10"
                     "vertical_track_max_m<0.5" "final_position_error_m<0.5")
# The torpedo: its fins allocated as (delta_r, -delta_r, -delta_s, delta_s) make the REMUS 100's
# side force and moments without its fin drag (docs/simulator.md, "Measured figures": full-rudder
# turn 3.40 against 3.35 deg/s), so the same mission flown with the same gains meets the same bounds.
auvlos_scenario_test(three_wp_torpedo 0 "vehicle=torpedo" "reached=true" "waypoints_reached=3" "waypoints_passed=0" "cross_track_rms_m<3"
                     "cross_track_max_m>6.3" "cross_track_max_m<10" "vertical_track_max_m<0.5" "final_position_error_m<0.5")
# A 2.5 m, 0.3 m hull with the published (unscaled) fins turns at 15 deg rudder on a radius of
# R = 85 m at 1.25 m/s (docs/simulator.md, measured). Switching at the corner, a 45 deg turn at
# that radius ends R (1 - cos 45 deg) = 25 m off the new leg: the overshoot cannot be smaller
# (derived; checked with 20 m for the radius at the leg's own speed) and the mission still
# completes with every waypoint reached; under 35 m a margin (measured 27.6 m), as are the
# vertical and final bounds (measured 0.32 m and 0.13 m).
auvlos_scenario_test(three_wp_torpedo_2_5m 0 "reached=true" "waypoints_reached=3" "waypoints_passed=0"
                     "cross_track_max_m>20" "cross_track_max_m<35" "vertical_track_max_m<0.5" "final_position_error_m<0.5")
# depth_3d: every waypoint reached. Its two corners each turn 33.7 deg (atan(100 / 150)), so the
# horizontal overshoot is at least 21.8 x (1 - cos 33.7 deg) = 3.66 m (derived) and under 6.5 m
# (margin, measured 5.66 m). Vertical-track RMS and max on the dives and climbs under 0.5 m and
# 1 m (margins, measured 0.29 m and 0.65 m).
auvlos_scenario_test(depth_3d 0 "reached=true" "waypoints_reached=3" "cross_track_max_m>3.6" "cross_track_max_m<6.5"
                     "vertical_track_rms_m<0.5" "vertical_track_max_m<1")
# Plain LOS in the 0.4 m/s cross current settles where its heading atan(y_e / Delta) crabs
# against the current: sin(psi) = V_c / u_r with u_r = 1.3 + 0.4 sin(psi) through the water,
# psi = 16.4 deg, y_e = 15 m * tan(psi) = 4.4 m (derived, the bounds 4 and 5 m around it). ALOS
# removes the offset: final error under 0.5 m and RMS under 1.5 m (margins, measured 0.03 m and
# 1.05 m; the RMS is the adaptation's transient).
auvlos_scenario_test(cross_current_los 0 "reached=true" "final_position_error_m>4" "final_position_error_m<5"
                     "cross_track_rms_m>4")
auvlos_scenario_test(cross_current_alos 0 "reached=true" "final_position_error_m<0.5" "cross_track_rms_m<1.5")
# The crab geometry does not depend on the vehicle: the torpedo settles at the same 4.4 m.
auvlos_scenario_test(cross_current_los_torpedo 0 "reached=true" "final_position_error_m>4" "final_position_error_m<5"
                     "cross_track_rms_m>4")
auvlos_scenario_test(cross_current_alos_torpedo 0 "reached=true" "final_position_error_m<0.5" "cross_track_rms_m<1.5")
# Survey: the radius rule switches when the remaining along-track distance is R = 20 m, so each
# corner is left at sqrt(R^2 + y_e^2) from it: a hair over R (passed) or at R (reached); never
# more than 20.5 m with the leg captured (|y_e| < 4.5 m) (derived). Legs re-captured after each
# corner and flown within 1.5 m RMS and 4 m at most (margins, measured 1.06 m and 3.57 m).
auvlos_scenario_test(lawnmower 0 "reached=true" "waypoints_total=7" "worst_miss_m<20.5" "cross_track_rms_m<1.5"
                     "cross_track_max_m<4" "final_position_error_m<20.5")
# The planned path is flown to the goal: final error under 1 m and RMS under 2 m (margins,
# measured 0.02 m and 1.53 m).
auvlos_scenario_test(obstacles_planner 0 "reached=true" "final_position_error_m<1" "cross_track_rms_m<2")
auvlos_scenario_test(local_minimum 1 "status=local_minimum" "reached=false")
# Orbit: settles e = 2 U / (w k) = 0.65 m outside the circle (derived in the scenario header from
# the heading reference's lag on the circle's course ramp). The estimate leaves out the heading
# loop's own tracking error and the speed change in the turn: the offset flown at the end must be
# within 20 % of it, [0.52, 0.78] m (measured 0.64 m); it would be 3.3 m with the default
# reference (w = 0.4 rad/s, k = 2) and 0 with the lag compensated. Captured at |y_e| < 1 m
# (guidance.capture_m), it settles without passing 1.2 m (margin, measured 1.00 m).
auvlos_scenario_test(orbit_field 0 "reached=true" "captured=true" "cross_track_max_m<1.2" "final_position_error_m>0.52"
                     "final_position_error_m<0.78")
# Navigation faults: each kind reported (1 s of NaN at 50 Hz held; drop and freeze stale after
# 1 s; the jump and its end each taken over) (derived from the fault schedule), and the mission
# still completed, within 1 m of the last waypoint (margin, measured 0.35 m).
auvlos_scenario_test(nav_faults 0 "reached=true" "waypoints_reached=2" "nav_non_finite_ticks=50" "nav_held_ticks=50"
                     "nav_stale_ticks>0" "nav_jumps_accepted=2" "nav_jump_ticks>0" "final_position_error_m<1")

# The command-line tests parse the JSON the tools write (RFC 8259) with nlohmann/json.
if(TARGET test_sim)
  find_package(nlohmann_json 3.10 REQUIRED)
  target_link_libraries(test_sim PRIVATE nlohmann_json::nlohmann_json)
endif()
