# error class: inconsistent keys (more log rows than control ticks)
waypoints: [[0, 0, 5], [100, 0, 5]]
sim:
  dt_s: 0.1
  log_rate_hz: 50
