# Orbit vector field (Nelson et al. 2007): start 30 m outside an 80 m circle and converge onto
# it clockwise at 8 m depth; the mission ends after 800 m flown.
# The field commands the course chi_d; the simulator steers the heading psi_d = chi_d - beta_c
# with the crab angle beta_c = atan2(v, u) (Fossen 2021, chi = psi + beta_c).
# Tuning: on the circle the course turns at U/rho = 1.3/80 = 0.0163 rad/s, and the heading
# reference model (critically damped, natural frequency w) lags a ramp by 2/w * U/rho. The
# field turns a steady offset e into a course correction of about k e / rho, so the vehicle
# settles e = 2 U / (w k) outside the circle: 3.3 m with the defaults w = 0.4 rad/s, k = 2.
# With w = 1 rad/s and k = 4: e = 0.65 m (measured 0.64 m).
initial: {position_ned_m: [0, -110, 8], heading_deg: 0, speed_mps: 1.3}
path_field:
  shape: orbit
  origin_ned_m: [0, 0, 0]
  radius_m: 80
  clockwise: true
  k: 4
  depth_m: 8
  length_m: 800
control:
  heading:
    reference: {natural_frequency_radps: 1.0}
guidance: {capture_m: 1}
sim: {t_max_s: 900}
