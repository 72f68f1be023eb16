# The seed's Fig. 3: two close obstacles side by side across the way to the goal. Their
# repulsion cancels the attraction between them and the potential-field plan stalls in a
# local minimum; auvsim reports status local_minimum and exits with code 1.
initial: {position_ned_m: [0, 0, 10], speed_mps: 1.3}
planner:
  goal_ned_m: [300, 0, 10]
  obstacles:
    - {center: [150, 14, 10], radius_m: 10}
    - {center: [150, -14, 10], radius_m: 10}
  attractive_gain: 1.0
  conic_distance_m: 50
  repulsive_gain: 20000
  influence_m: 40
sim: {t_max_s: 600}
