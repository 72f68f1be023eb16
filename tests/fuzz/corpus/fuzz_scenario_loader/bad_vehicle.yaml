# error class: unknown plant model
vehicle:
  model: remus600
waypoints: [[0, 0, 5], [100, 0, 5]]
