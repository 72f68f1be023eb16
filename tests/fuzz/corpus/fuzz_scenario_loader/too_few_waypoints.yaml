# error class: too few waypoints
waypoints:
  - [0, 0, 5]
