# error class: unknown key inside a list item
waypoints:
  - [0, 0, 5]
  - {pos: [100, 0, 5], speed: 1.2}
