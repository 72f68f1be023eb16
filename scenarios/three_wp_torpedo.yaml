# The seed's three-waypoint mission (three_wp.yaml) flown by the torpedo: the REMUS 100 hull
# and propeller with four independently driven tail fins (docs/simulator.md, Vehicles). The
# autopilot's rudder and stern-plane commands are allocated onto the fins as
# (delta_r, -delta_r, -delta_s, delta_s); the fins make the same side force and moments as the
# REMUS 100's pairs and no drag, so the default gains fit unchanged.
# Expected: as three_wp, all three waypoints reached, small cross-track error after capture.
name: three_wp_torpedo
vehicle:
  model: torpedo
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
