planner:
  goal_ned_m: [100, 0, 10]
  obstacles:
    - {center_ned_m: [50, 0], radius_m: 5}
    - {center_ned_m: [70, 5, 10], radius_m: -1}
path_field: {shape: orbit}
