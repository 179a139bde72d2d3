# hrvo-lab with a 2048x1536 simulated camera, for scenes larger than ~5 m (circle_16). Keys:
# services/lab/README.md. Run: hrvo-lab run config/scenarios/circle_16.yaml --config config/lab/lab_hd.yaml --out out/c16
dds:                          # every process of the run
  profiles_file: ../dds/hrvo_qos.xml
  profile: hrvo_default
  domain_id: 0                # HRVO_DDS_DOMAIN or --domain override
templates:                    # each service's own settings; the launcher fills in the scenario
  simulator: ../simulator/lab_hd.yaml              # a 2048x1536 camera (scenario, run_dir, rate set)
  localization: ../localization/four_corners.yaml  # detector, filter (camera, tags from the simulator)
  bridge: ../bridge/bridge.yaml                    # link timeouts (robots, command period set)
  agent: ../agent/agent.yaml                       # avoidance (robot, timing from the scenario)
startup_timeout: 60.0         # [s] processes up, discovered, locked on
shutdown_timeout: 5.0         # [s] SIGTERM, then SIGKILL
progress_period: 1.0          # [s] between progress lines
figure_disc_period: 1.25      # [s] between the discs of trace.png (the paper's Fig. 6)
