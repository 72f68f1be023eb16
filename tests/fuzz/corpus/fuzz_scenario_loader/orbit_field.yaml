# Orbit vector field (Nelson et al. 2007): start 30 m outside an 80 m circle and converge onto
# it clockwise at 8 m depth (80 m radius); the mission ends after 800 m flown.
initial: {position_ned_m: [0, -110, 8], heading_deg: 0, speed_mps: 1.3}
path_field:
  shape: orbit
  origin_ned_m: [0, 0, 0]
  radius_m: 80
  clockwise: true
  k: 2
  depth_m: 8
  length_m: 800
guidance: {capture_m: 6}  # heading (not course) control leaves ~5 m outside the circle
sim: {t_max_s: 900}
