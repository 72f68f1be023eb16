# error class: YAML syntax
waypoints: [[0, 0, 5], [100, 0, 5]
guidance:
  lookahead_m: 15
