# error class: text after the end-of-document marker
waypoints: [[0, 0, 5], [100, 0, 5]]
...
guidance: {lookahead_m: -3}
