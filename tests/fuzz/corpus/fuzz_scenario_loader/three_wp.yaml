# The seed's mission (its Fig. 5): a REMUS 100 follows three consecutive waypoints at
# 1.3 m/s with LOS guidance and sliding-mode heading/pitch control.
# Choices (the paper gives no coordinates): start at the surface origin heading north; the
# path starts there (waypoint 0) and turns through three waypoints about 200 m apart, with
# a mild dive from 5 m to 15 m depth on the second leg. No current.
# Expected: all three waypoints reached, small cross-track error after capture.
name: three_wp
initial:
  position_ned_m: [0, 0, 5]
  heading_deg: 0
  speed_mps: 1.3
waypoints:
  - [0, 0, 5]
  - [200, 0, 5]
  - [350, 150, 15]
  - [550, 150, 15]
speed_mps: 1.3
guidance:
  law: los
  lookahead_m: 15
  lookahead_vertical_m: 15
sim:
  dt_s: 0.02
  t_max_s: 900
  log_rate_hz: 10
