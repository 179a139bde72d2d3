# A lab room: a 4 m x 4 m arena with a table (1.2 m x 0.8 m) in the middle and six Create
# robots driving from random starts to random goals (drawn once with seed 18: each clear of walls
# and table by 0.15 m beyond its radius, starts and goals 0.7 m apart, every goal at least 2 m from
# its start), many of them across the table.
name: lab_room
time_step: 0.0666667
max_time: 120.0
kinematics: differential_drive
arena: [[-2, -2], [2, -2], [2, 2], [-2, 2]]
obstacles:
  - [[-0.6, -0.4], [0.6, -0.4], [0.6, 0.4], [-0.6, 0.4]]   # the table
defaults:
  radius: 0.17
  pref_speed: 0.25
  max_speed: 0.5
  wheel_base: 0.26
  goal_radius: 0.05
robots:
  - {id: 1, start: [-1.08, 0.55, -0.181468], goal: [1.1, 0.15]}
  - {id: 2, start: [-0.56, -1.03, 1.753907], goal: [-1.01, 1.4]}
  - {id: 3, start: [0.59, 0.98, -1.337272], goal: [1.08, -1.08]}
  - {id: 4, start: [1.24, 1.51, -2.156781], goal: [-0.28, -0.78]}
  - {id: 5, start: [-1.68, 1.62, -1.357501], goal: [-1.21, -0.55]}
  - {id: 6, start: [1.44, -1.21, 1.814670], goal: [0.91, 0.92]}
