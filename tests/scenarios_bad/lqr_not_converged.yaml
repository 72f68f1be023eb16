# A rudder weight so small that the core's Riccati solution does not converge.
waypoints: [[0, 0, 5], [200, 0, 5]]
control:
  heading:
    law: lqr
    lqr: {r_rudder: 1.0e-300}
sim: {dt_s: 0.02}
