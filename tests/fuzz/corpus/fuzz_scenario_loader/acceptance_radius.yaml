# error class: acceptance radius not shorter than every segment
waypoints:
  - [0, 0, 5]
  - [200, 0, 5]
  - [200, 30, 5]
guidance:
  switching: radius
  acceptance_radius_m: 50
