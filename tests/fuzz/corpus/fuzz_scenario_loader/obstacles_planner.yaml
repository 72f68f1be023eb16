# Potential-field planning (seed sec. 2, Khatib 1986): the planner follows the field from the
# start to the goal around two spherical obstacles placed off the straight line, decimates
# the streamline into waypoints, and LOS flies them. Expected: goal reached.
initial: {position_ned_m: [0, 0, 10], speed_mps: 1.3}
planner:
  goal_ned_m: [400, 0, 10]
  obstacles:
    - {center: [130, 12, 10], radius_m: 15}
    - {center: [270, -15, 10], radius_m: 15}
  attractive_gain: 1.0
  conic_distance_m: 50
  repulsive_gain: 5000
  influence_m: 30
  step_m: 1.0
  waypoint_spacing_m: 40
sim: {t_max_s: 900}
