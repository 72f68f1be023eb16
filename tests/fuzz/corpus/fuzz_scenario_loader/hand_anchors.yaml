name: &n hand_anchors
description: *n
wp: &w [0, 0, 5]
waypoints:
  - *w
  - [50, 0, 5]
  - {x: 1}
guidance: &g
  <<: {lookahead_m: 12}
  law: !!str ilos
