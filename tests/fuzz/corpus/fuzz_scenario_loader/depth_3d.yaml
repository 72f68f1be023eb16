# 3-D path: dives and climbs between waypoints at different depths (coupled vertical LOS,
# seed eq. 10b). Expected: all waypoints reached, vertical-track error small after capture.
initial: {position_ned_m: [0, 0, 2], speed_mps: 1.3}
waypoints:
  - [0, 0, 2]
  - [150, 0, 20]
  - [300, 100, 20]
  - [450, 100, 5]
guidance: {lookahead_m: 15, lookahead_vertical_m: 20, vertical: coupled, max_pitch_deg: 25}
sim: {t_max_s: 800}
