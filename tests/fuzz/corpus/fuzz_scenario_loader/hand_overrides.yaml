#set guidance.lookahead_m=20
#set waypoints=[[0, 0, 5], [100, 0, 5], [100, 100, 10]]
#set sim={dt_s: 0.05, t_max_s: 100}
name: hand_overrides
speed_mps: 1.2
