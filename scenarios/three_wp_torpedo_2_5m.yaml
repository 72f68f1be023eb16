# A user-defined torpedo-shaped vehicle: the published torpedo stretched to a 2.5 m, 0.3 m hull
# (the geometry of the torpedo's second set of reference rows). Mass (121 kg), inertia, added
# mass, damping and hull lift/drag follow from L and d as in the published model; the fins sit
# at -L/2 and, as there, keep their area, lift slope and 0.1 m radius; the propeller is the
# REMUS 100's. Flies the three-waypoint mission of three_wp.yaml.
name: three_wp_torpedo_2_5m
vehicle:
  model: torpedo
  length_m: 2.5
  diameter_m: 0.3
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
