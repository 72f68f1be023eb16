# error class: value not among the choices
waypoints: [[0, 0, 5], [100, 0, 5]]
guidance:
  law: pid
