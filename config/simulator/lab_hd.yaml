# hrvo-simulator settings with a 2048x1536 camera, for lab scenes too large for 1024x768 (a
# 7 m wide scene puts ~30 px across each tag; schema: services/simulator/README.md). Used by
# config/lab/lab_hd.yaml; scenario and run_dir are set by hrvo-lab.
run_dir: /tmp/hrvo-sim                  # robot_<id>.tty links and ports.yaml for the bridge
physics_step: 0.005
real_time_factor: 1.0
dds:
  profiles_file: ../dds/hrvo_qos.xml
  profile: hrvo_default
  domain_id: 0
camera:                                 # no pose or intrinsics: overhead, 3.5 m, covering all
  id: 0
  frame_rate: 15.0
  width: 2048
  height: 1536
  mount_height: 3.5
  margin: 0.5
  noise_sigma: 2.0
  blur_sigma: 0.8
  supersampling: 4
  seed: 1
robots:
  robot_height: 0.08
  tag_size: 0.15                        # tag id = robot id unless listed in tag_ids
link:
  latency: 0.05                         # the paper's Bluetooth latency
  model: create1
  command_timeout: 0.25
