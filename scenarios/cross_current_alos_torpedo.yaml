# cross_current_alos.yaml flown by the torpedo: adaptive LOS (Fossen 2023) estimates the crab
# angle online and the steady cross-track offset of cross_current_los_torpedo.yaml vanishes.
vehicle: {model: torpedo}
initial: {position_ned_m: [0, 0, 5], speed_mps: 1.3}
waypoints: [[0, 0, 5], [600, 0, 5]]
current: {speed_mps: 0.4, direction_deg: 90}
guidance: {law: alos, lookahead_m: 15, adaptive_gain_h: 0.002, adaptive_gain_v: 0.002}
sim: {t_max_s: 800}
