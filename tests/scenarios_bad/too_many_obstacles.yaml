# 17 obstacles: the simulator's potential field holds 16.
planner:
  goal_ned_m: [400, 0, 0]
  obstacles: [{center: [0, 10, 0], radius_m: 2}, {center: [20, 30, 0], radius_m: 2}, {center: [40, 10, 0], radius_m: 2}, {center: [60, 30, 0], radius_m: 2}, {center: [80, 10, 0], radius_m: 2}, {center: [100, 30, 0], radius_m: 2}, {center: [120, 10, 0], radius_m: 2}, {center: [140, 30, 0], radius_m: 2}, {center: [160, 10, 0], radius_m: 2}, {center: [180, 30, 0], radius_m: 2}, {center: [200, 10, 0], radius_m: 2}, {center: [220, 30, 0], radius_m: 2}, {center: [240, 10, 0], radius_m: 2}, {center: [260, 30, 0], radius_m: 2}, {center: [280, 10, 0], radius_m: 2}, {center: [300, 30, 0], radius_m: 2}, {center: [320, 10, 0], radius_m: 2}]
