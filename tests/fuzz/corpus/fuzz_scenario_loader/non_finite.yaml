# error class: non-finite value
waypoints:
  - [0, 0, 5]
  - [100, .nan, 5]
