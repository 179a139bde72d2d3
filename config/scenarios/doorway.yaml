# Eight robots swap sides of a room through one door 0.8 m wide in the wall between them: wide
# enough for one robot (0.34 m, 0.5 m with the margin) at a time, not for two abreast. Robots from
# both sides meet at the door and take turns. An 8 m x 6 m room.
name: doorway
time_step: 0.0666667
max_time: 180.0
kinematics: differential_drive
arena: [[-4, -3], [4, -3], [4, 3], [-4, 3]]
obstacles:
  # The wall x in [-0.1, 0.1], from the arena's walls to the door y in [-0.4, 0.4].
  - [[-0.1, -3.2], [0.1, -3.2], [0.1, -0.4], [-0.1, -0.4]]
  - [[-0.1, 0.4], [0.1, 0.4], [0.1, 3.2], [-0.1, 3.2]]
defaults:
  radius: 0.17
  pref_speed: 0.25
  max_speed: 0.5
  wheel_base: 0.26
  goal_radius: 0.05
robots:
  - {id: 1, start: [-2.5, -1.8, 0.000000], goal: [2.5, -1.8]}
  - {id: 2, start: [-2.5, -0.6, 0.000000], goal: [2.5, -0.6]}
  - {id: 3, start: [-2.5, 0.6, 0.000000], goal: [2.5, 0.6]}
  - {id: 4, start: [-2.5, 1.8, 0.000000], goal: [2.5, 1.8]}
  - {id: 5, start: [2.5, -1.8, 3.141593], goal: [-2.5, -1.8]}
  - {id: 6, start: [2.5, -0.6, 3.141593], goal: [-2.5, -0.6]}
  - {id: 7, start: [2.5, 0.6, 3.141593], goal: [-2.5, 0.6]}
  - {id: 8, start: [2.5, 1.8, 3.141593], goal: [-2.5, 1.8]}
