# error class: several YAML documents (only the first would be flown)
waypoints: [[0, 0, 5], [100, 0, 5]]
---
waypoints: [[0, 0, 5], [900, 0, 5]]
