# circle_16 with imperfect sensing: 1 mm position noise, 50 ms latency, 15 Hz, and dropouts
# (each robot loses its measurements for 0.5 s, on average once every 20 s). The others grow
# a robot's disc while it goes unmeasured; a robot unmeasured for 0.5 s stops. Dropouts of 1 s
# in this crowd still end in a contact for about 1 seed in 6 (services/batch_sim/README.md).
# 16 Create robots swap places across a circle (the dense case where plain RVO oscillates).
# Antipodal swap: robot k starts at angle 2*pi*k/16 on a circle of radius 3.0 m and
# goes to the opposite point.
name: circle_16_dropouts
time_step: 0.0666667
max_time: 120.0
kinematics: differential_drive
defaults:
  radius: 0.17
  pref_speed: 0.25
  max_speed: 0.5
  wheel_base: 0.26
  goal_radius: 0.05
  neighbor_dist: 5.0
  max_neighbors: 10
robots:
  - {id: 1, start: [3.000000, 0.000000, -3.141593], goal: [-3.000000, -0.000000]}
  - {id: 2, start: [2.771639, 1.148050, -2.748894], goal: [-2.771639, -1.148050]}
  - {id: 3, start: [2.121320, 2.121320, -2.356194], goal: [-2.121320, -2.121320]}
  - {id: 4, start: [1.148050, 2.771639, -1.963495], goal: [-1.148050, -2.771639]}
  - {id: 5, start: [0.000000, 3.000000, -1.570796], goal: [-0.000000, -3.000000]}
  - {id: 6, start: [-1.148050, 2.771639, -1.178097], goal: [1.148050, -2.771639]}
  - {id: 7, start: [-2.121320, 2.121320, -0.785398], goal: [2.121320, -2.121320]}
  - {id: 8, start: [-2.771639, 1.148050, -0.392699], goal: [2.771639, -1.148050]}
  - {id: 9, start: [-3.000000, 0.000000, -0.000000], goal: [3.000000, -0.000000]}
  - {id: 10, start: [-2.771639, -1.148050, 0.392699], goal: [2.771639, 1.148050]}
  - {id: 11, start: [-2.121320, -2.121320, 0.785398], goal: [2.121320, 2.121320]}
  - {id: 12, start: [-1.148050, -2.771639, 1.178097], goal: [1.148050, 2.771639]}
  - {id: 13, start: [0.000000, -3.000000, 1.570796], goal: [-0.000000, 3.000000]}
  - {id: 14, start: [1.148050, -2.771639, 1.963495], goal: [-1.148050, 2.771639]}
  - {id: 15, start: [2.121320, -2.121320, 2.356194], goal: [-2.121320, 2.121320]}
  - {id: 16, start: [2.771639, -1.148050, 2.748894], goal: [-2.771639, 1.148050]}
sensing:
  position_sigma: 0.001      # m
  latency: 0.05              # s
  rate_hz: 15
  dropout_rate: 0.05         # 1/s per robot
  dropout_duration: 0.5      # s
