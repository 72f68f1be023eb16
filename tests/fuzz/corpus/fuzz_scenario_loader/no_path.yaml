# error class: missing required value (no waypoints, planner or path_field)
speed_mps: 1.3
sim:
  t_max_s: 100
