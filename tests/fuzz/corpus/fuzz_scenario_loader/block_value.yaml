# error class: a wrong value written in block style (the message stays on one line)
waypoints: [[0, 0, 5], [100, 0, 5]]
guidance:
  lookahead_m: |
    ten
    metres
