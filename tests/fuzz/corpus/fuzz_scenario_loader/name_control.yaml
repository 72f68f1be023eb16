# error class: a control character in the name
name: "line\nbreak"
waypoints: [[0, 0, 5], [100, 0, 5]]
