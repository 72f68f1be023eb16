# error class: a NUL in the name (would cut the folder name short)
name: "a\0b"
waypoints: [[0, 0, 5], [100, 0, 5]]
