# error class: too many steps (t_max_s / dt_s above 1e9)
waypoints: [[0, 0, 5], [100, 0, 5]]
sim:
  dt_s: 0.0001
  t_max_s: 1e6
