# error class: key without a value
waypoints: [[0, 0, 5], [100, 0, 5]]
current:
  speed_mps:
