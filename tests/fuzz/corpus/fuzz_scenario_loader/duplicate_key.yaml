# error class: duplicate key
waypoints: [[0, 0, 5], [100, 0, 5]]
sim:
  dt_s: 0.02
  dt_s: 0.05
