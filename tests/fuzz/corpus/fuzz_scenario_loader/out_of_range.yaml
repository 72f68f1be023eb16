# error class: value out of range
waypoints: [[0, 0, 5], [100, 0, 5]]
guidance:
  law: los
  lookahead_m: -3
