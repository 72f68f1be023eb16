# error class: a name that would leave out/ (path separator)
name: ../../etc/x
waypoints: [[0, 0, 5], [100, 0, 5]]
