# error class: a name that is not valid UTF-8 (byte 0xFF)
name: "badÿname"
waypoints: [[0, 0, 5], [100, 0, 5]]
