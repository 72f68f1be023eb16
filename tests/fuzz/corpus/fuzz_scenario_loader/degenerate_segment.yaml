# error class: degenerate waypoints (closer than the minimum segment length)
waypoints:
  - [0, 0, 5]
  - [100, 0, 5]
  - [100.2, 0, 5]
