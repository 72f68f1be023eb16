# error class: wrong type (a word where a number belongs)
waypoints: [[0, 0, 5], [100, 0, 5]]
guidance:
  lookahead_m: fifteen
