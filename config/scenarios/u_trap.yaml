# One robot behind a U-shaped wall that opens away from its goal: straight at the goal it would
# press against the U's base for ever (the local minimum of velocity obstacles alone); its route
# on the static map leads it out of the opening and round. A 6 m x 6 m room.
name: u_trap
time_step: 0.0666667
max_time: 90.0
kinematics: differential_drive
arena: [[-3, -3], [3, -3], [3, 3], [-3, 3]]
obstacles:
  # The U: base y in [-1.2, -1], arms x in [-1.2, -1] and [1, 1.2] up to y = 1; counter-clockwise.
  - [[-1.2, -1.2], [1.2, -1.2], [1.2, 1.0], [1.0, 1.0], [1.0, -1.0], [-1.0, -1.0], [-1.0, 1.0],
     [-1.2, 1.0]]
defaults:
  radius: 0.17
  pref_speed: 0.25
  max_speed: 0.5
  wheel_base: 0.26
  goal_radius: 0.05
robots:
  - {id: 1, start: [0.0, -0.5, -1.570796], goal: [0.0, -2.3]}
