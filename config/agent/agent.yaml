# hrvo-agent settings (one file for every robot; the robot id comes from --robot-id).
# Keys and ranges: services/agent/README.md.
dds:
  profiles_file: ../dds/hrvo_qos.xml   # relative to this file
  profile: hrvo_default
  domain_id: 0
robot:
  wheel_base: 0.26        # m (Create 1: 0.258, Create 2: 0.235)
  max_wheel_speed: 0.5    # m/s
  goal_radius: 0.05       # m
avoidance:
  mode: hrvo              # hrvo | rvo | vo
  neighbor_dist: 5.0      # m
  max_neighbors: 10
  safety_margin: 0.08     # m added to every combined radius
  fallback_horizon: 10.0  # s, when no velocity avoids every collision
  tau_cycles: 3           # Section IV-B: tau = 3 dt
  time_horizon: 10.0      # s, collisions with robots further ahead are not avoided (0: all)
  wall_horizon: 2.0       # s, the same for walls and static obstacles
timing:
  command_period: 0.0667  # s, a command at least this often (15 Hz)
  stale_after: 0.5        # s, own robot last measured longer ago than this stops it
  slow_after: 0.1         # s, older than one frame period + this: the speed limit falls, 0 at stale_after
  max_clock_skew: 0.25    # s, a state stamped further ahead of this machine's clock is refused
  max_state_age: 2.0      # s, a state captured longer ago is refused
  health_period: 1.0      # s
unseen:                   # neighbours the camera has not measured lately are never ignored
  neighbor_max_speed: 0.5 # m/s, their disc grows by (this + their speed) * time unseen
  reciprocity_timeout: 0.5 # s, unseen longer: avoided as non-cooperative (their agent stopped them)
  cooperative_stop_within: 1.0 # s, a robot the camera lost stands still by then (its agent stops it)
ownership_strength: 10
# The lab's robots and moving obstacles: their states have a reader of their own that a flood of
# strange ids cannot fill (README "A flood of strange ids"). Must list this robot.
#lab_ids: [1, 2, 3, 4]
# The lab's walls and static obstacles (arena, obstacles: config/scenarios' keys), one file for
# every agent and the simulator; relative to this file. None: the open floor.
#map: ../lab/lab_map.yaml
