# error class: missing required value (a planner needs a goal)
planner:
  obstacles:
    - {center: [50, 0, 5], radius_m: 5}
