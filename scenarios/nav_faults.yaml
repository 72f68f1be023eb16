# Navigation faults (docs/simulator.md, "Navigation faults"): the seed's first two legs with
# noisy navigation (0.2 m per axis, 0.5 deg heading) and one fault of each kind. The
# navigation-health check in front of the tick reports each one; the tick holds its last
# command on the NaN samples, flies a dead-reckoned position through the dropped and frozen
# updates and while a jump is unconfirmed, and takes over the jumped track after 10
# consistent fixes (the guidance then re-captures it). When the jump ends, the position
# jumps back and the same happens again.
# Expected: mission completed, every fault reported, no non-finite command.
initial: {position_ned_m: [0, 0, 5], speed_mps: 1.3}
waypoints:
  - [0, 0, 5]
  - [200, 0, 5]
  - [350, 150, 15]
guidance: {lookahead_m: 15, lookahead_vertical_m: 15}
navigation:
  noise_pos_m: 0.2
  noise_heading_deg: 0.5
  faults:
    - {type: drop, t_s: 40, duration_s: 3}
    - {type: freeze, t_s: 80, duration_s: 5}
    - {type: nan, t_s: 120, duration_s: 1}
    - {type: jump, t_s: 200, duration_s: 60, offset_m: [0, 8, 0]}
sim: {t_max_s: 600}
