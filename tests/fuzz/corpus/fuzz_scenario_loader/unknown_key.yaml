# error class: unknown key (a typo in a section)
waypoints: [[0, 0, 5], [100, 0, 5]]
guidance:
  law: los
  lookahed_m: 15
