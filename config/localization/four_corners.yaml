# hrvo-localization for the paper's four-corners experiment with the simulator's default camera
# (schema: services/localization/README.md).
# The camera block is the simulator's default overhead camera for config/simulator/four_corners.yaml:
# bounding box of starts and goals [-1.5, 1.5]^2 grown by radius 0.17 + margin 0.5 -> 4.34 m square,
# 3.5 m above its centre, f = min(1024, 768) / 4.34 * 3.5 px (checked against
# hrvo::vision::CameraModel::overhead by localization_test LocalizationConfig.FourCornersMatchesSimulatorCamera).
dds:
  profiles_file: ../dds/hrvo_qos.xml
  profile: hrvo_default
  domain_id: 0
instance: localization
health_period: 1.0
source:
  kind: dds                 # dds | camera | file
  camera_id: 0
camera:
  width: 1024
  height: 768
  intrinsics: {fx: 619.3548387096774, fy: 619.3548387096774, cx: 511.5, cy: 383.5}
  distortion: {k1: 0.0, k2: 0.0, p1: 0.0, p2: 0.0, k3: 0.0}
  position: [0.0, 0.0, 3.5]
  yaw: 0.0
detector:
  min_white_black_diff: 15
  quad_decimate: 2.0
  refine_edges: true
  max_hamming: 1
  min_decision_margin: 5.0   # [grey] absolute floor
  min_relative_margin: 0.3   # margin / the tag's own border contrast (README "Lighting")
scan:                       # detect near the tracks and in one band per frame once tracking
  windows: true
  bands: 8
  window_margin: 0.08
tags:                       # the simulator draws tag id = robot id on top of each robot
  - {tag_id: 1, robot_id: 1, radius: 0.17, cooperative: true, height: 0.08, size: 0.15}
  - {tag_id: 2, robot_id: 2, radius: 0.17, cooperative: true, height: 0.08, size: 0.15}
  - {tag_id: 3, robot_id: 3, radius: 0.17, cooperative: true, height: 0.08, size: 0.15}
  - {tag_id: 4, robot_id: 4, radius: 0.17, cooperative: true, height: 0.08, size: 0.15}
filter:
  position_sigma: 0.0004
  accel_noise_density: 0.002
  lost_after: 0.5
  heading_sigma: 0.003
  heading_rate_sigma: 1.0
