# error class: a scalar where a section belongs
waypoints: [[0, 0, 5], [100, 0, 5]]
guidance: 3
