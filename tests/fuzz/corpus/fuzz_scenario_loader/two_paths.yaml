# error class: conflicting path sources
waypoints: [[0, 0, 5], [100, 0, 5]]
planner:
  goal_ned_m: [200, 0, 5]
