# Survey pattern: four 200 m legs 40 m apart joined by short cross legs, at 10 m depth.
initial: {position_ned_m: [0, 0, 10], speed_mps: 1.3}
waypoints:
  - [0, 0, 10]
  - [200, 0, 10]
  - [200, 40, 10]
  - [0, 40, 10]
  - [0, 80, 10]
  - [200, 80, 10]
  - [200, 120, 10]
  - [0, 120, 10]
guidance: {lookahead_m: 12}
sim: {t_max_s: 1500}
