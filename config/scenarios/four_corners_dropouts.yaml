# four_corners with imperfect sensing: 1 mm position noise, 50 ms latency, 15 Hz, and dropouts
# (each robot loses its measurements for 1 s, on average once every 20 s). The others grow
# a robot's disc while it goes unmeasured; a robot unmeasured for 0.5 s stops.
# The paper's four-corners experiment (Section V-A): four Create robots at the corners of a
# 3 m square swap diagonal corners; 15 Hz sensing and acting, 0.25 m/s preferred speed.
name: four_corners_dropouts
time_step: 0.0666667
max_time: 60.0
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
  - {id: 1, start: [-1.500000, -1.500000, 0.785398], goal: [1.500000, 1.500000]}
  - {id: 2, start: [1.500000, -1.500000, 2.356194], goal: [-1.500000, 1.500000]}
  - {id: 3, start: [1.500000, 1.500000, -2.356194], goal: [-1.500000, -1.500000]}
  - {id: 4, start: [-1.500000, 1.500000, -0.785398], goal: [1.500000, -1.500000]}
sensing:
  position_sigma: 0.001      # m
  latency: 0.05              # s
  rate_hz: 15
  dropout_rate: 0.05         # 1/s per robot
  dropout_duration: 1.0      # s
