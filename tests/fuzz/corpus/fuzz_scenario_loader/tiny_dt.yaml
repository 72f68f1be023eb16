# error class: a time step so small the step count overflows
waypoints: [[0, 0, 5], [100, 0, 5]]
sim:
  dt_s: 1e-300
