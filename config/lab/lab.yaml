# hrvo-lab: how the simulated lab runs a scenario through every service (keys:
# services/lab/README.md). Run: hrvo-lab run config/scenarios/four_corners.yaml --out out/lab
dds:                          # every process of the run
  profiles_file: ../dds/hrvo_qos.xml
  profile: hrvo_default
  domain_id: 0                # HRVO_DDS_DOMAIN or --domain override
templates:                    # each service's own settings; the launcher fills in the scenario
  simulator: ../simulator/four_corners.yaml        # camera, links (scenario, run_dir, rate set)
  localization: ../localization/four_corners.yaml  # detector, filter (camera, tags from the simulator)
  bridge: ../bridge/bridge.yaml                    # link timeouts (robots, command period set)
  agent: ../agent/agent.yaml                       # avoidance (robot, timing from the scenario)
startup_timeout: 60.0         # [s] processes up, discovered, locked on
shutdown_timeout: 5.0         # [s] SIGTERM, then SIGKILL
progress_period: 1.0          # [s] between progress lines
figure_disc_period: 1.25      # [s] between the discs of trace.png (the paper's Fig. 6)
security:                     # DDS Security: each process gets its own identity (deploy/security)
  enabled: false              # true: authenticated, access-controlled and encrypted
  # dir: ../../out/security   # an existing lab directory; absent: <out>/security, made per run
  tool: ../../deploy/security/hrvo-security
