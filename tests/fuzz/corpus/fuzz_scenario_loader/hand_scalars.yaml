name: "hand \u00e9 scalars"
speed_mps: 1e400
initial:
  position_ned_m: [0x10, 0o7, -.inf]
  heading_deg: 9223372036854775808
sim:
  seed: -1
  dt_s: !!binary AAAA
  log_rate_hz: ~
waypoints: [[0, 0, 5], [0.5, 0, 5]]
