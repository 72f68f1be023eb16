# Plain LOS in a strong cross current (0.4 m/s flowing east across a northbound leg):
# without current compensation the vehicle settles with a steady cross-track offset.
# Pair of cross_current_alos.yaml (same current, ALOS).
initial: {position_ned_m: [0, 0, 5], speed_mps: 1.3}
waypoints: [[0, 0, 5], [600, 0, 5]]
current: {speed_mps: 0.4, direction_deg: 90}
guidance: {law: los, lookahead_m: 15}
sim: {t_max_s: 800}
