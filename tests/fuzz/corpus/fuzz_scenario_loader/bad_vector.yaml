# error class: wrong shape (a position needs three numbers)
waypoints: [[0, 0, 5], [100, 0, 5]]
initial:
  position_ned_m: [1, 2]
