# error class: fractional integer
waypoints: [[0, 0, 5], [100, 0, 5]]
sim:
  seed: 1.5
