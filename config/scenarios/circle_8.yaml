# The lab's larger case: 8 Create robots swap places across a circle of radius 1.8 m (robot k
# starts at angle 2*pi*k/8 and goes to the opposite point), so all meet in the middle at once.
# Sized for the simulated lab's default 1024x768 overhead camera (tags ~23 px wide).
name: circle_8
time_step: 0.0666667
max_time: 90.0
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
  - {id: 1, start: [1.800000, 0.000000, -3.141593], goal: [-1.800000, 0.000000]}
  - {id: 2, start: [1.272792, 1.272792, -2.356194], goal: [-1.272792, -1.272792]}
  - {id: 3, start: [0.000000, 1.800000, -1.570796], goal: [0.000000, -1.800000]}
  - {id: 4, start: [-1.272792, 1.272792, -0.785398], goal: [1.272792, -1.272792]}
  - {id: 5, start: [-1.800000, 0.000000, 0.000000], goal: [1.800000, 0.000000]}
  - {id: 6, start: [-1.272792, -1.272792, 0.785398], goal: [1.272792, 1.272792]}
  - {id: 7, start: [0.000000, -1.800000, 1.570796], goal: [0.000000, 1.800000]}
  - {id: 8, start: [1.272792, -1.272792, 2.356194], goal: [-1.272792, 1.272792]}
