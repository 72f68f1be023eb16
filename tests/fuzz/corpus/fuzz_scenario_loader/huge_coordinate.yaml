# error class: finite but absurd coordinates (1e300 m)
waypoints: [[0, 0, 5], [1e300, 0, 5]]
