# error class: an absurd magnitude for an unbounded key
waypoints: [[0, 0, 5], [100, 0, 5]]
guidance:
  lookahead_m: 1e300
