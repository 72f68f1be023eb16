waypoints: [[0, 0, 5], [200, 0, 5]]
navigation:
  faults:
    - {type: drop, t_s: 10, duration_s: 2}
    - {type: freeze, t_s: 20, duration_s: 2, offset_m: [0, 5, 0]}
