# Survey pattern: four 200 m legs 40 m apart joined by 40 m cross legs, at 10 m depth, 1.3 m/s.
# Corners: a 90-degree turn at speed U and yaw rate r has the radius U / r. The default
# heading reference model limits r to 3 deg/s, a 25 m radius: two such turns need 50 m, more
# than the 40 m between legs, and the vehicle overshot each corner by 28 m. The reference rate
# limit is raised to 5 deg/s, above the 3.4 deg/s the REMUS 100 turns at full rudder (15 deg)
# at 1.3 m/s (a 21.8 m radius, `auvsim --performance`), so the turns are flown at full rudder,
# and each leg is handed over when the remaining along-track distance drops below R = 20 m
# (switching: radius), so the turn starts about one turn radius before the corner instead of
# at it. Look-ahead 12 m.
# Expected: every leg captured again within a few metres after its corner, survey legs flown
# within about 1 m RMS.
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
guidance: {lookahead_m: 12, switching: radius, acceptance_radius_m: 20}
control:
  heading:
    reference: {rate_limit_deg_s: 5}
sim: {t_max_s: 1500}
