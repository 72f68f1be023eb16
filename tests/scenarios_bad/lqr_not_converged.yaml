# The core's Riccati iteration does not converge for these weights at a 1 ms step.
waypoints: [[0, 0, 5], [200, 0, 5]]
control:
  heading:
    law: lqr
    lqr: {q_heading: 1.0e-9, q_rate: 0, q_integral: 0, r_rudder: 1.0e9}
sim: {dt_s: 0.001, log_rate_hz: 1}
