# cross_current_los.yaml flown by the torpedo: plain LOS in a 0.4 m/s current flowing east
# across a northbound leg settles with a steady cross-track offset (the crab geometry does not
# depend on the vehicle). Pair of cross_current_alos_torpedo.yaml (same current, ALOS).
vehicle: {model: torpedo}
initial: {position_ned_m: [0, 0, 5], speed_mps: 1.3}
waypoints: [[0, 0, 5], [600, 0, 5]]
current: {speed_mps: 0.4, direction_deg: 90}
guidance: {law: los, lookahead_m: 15}
sim: {t_max_s: 800}
