# hrvo-bridge: robot id -> serial link. Units SI (seconds, metres, m/s). The parameter table is
# in services/bridge/README.md. Run: hrvo-bridge --config config/bridge/bridge.yaml
dds:
  profiles_file: ../dds/hrvo_qos.xml   # relative to this file
  profile: hrvo_default
  domain_id: 0
instance: bridge            # Health.instance
command_period: 0.0666667   # [s] the agents' WheelCommand period (15 Hz)
stale_after: 0.2            # [s] no command for this long: stop (default 3 command periods)
link_timeout: 0.2           # [s] no valid sensor frame for this long: link lost, reopen
handshake_timeout: 1.0      # [s] from open to Safe mode confirmed
reconnect_backoff_min: 0.1  # [s] first reopen delay, doubled per failure...
reconnect_backoff_max: 2.0  # [s] ...up to this
max_command_age: 1.0        # [s] commands stamped further from the bridge's clock are dropped; 0: off
obey_timeout: 0.3           # [s] the robot's requested wheels must be a command sent within this: else not obeying
stop_retry: 0.1             # [s] stops to a robot not obeying or in Passive, this often
robots:
  - id: 1
    device: /dev/rfcomm0    # Bluetooth: rfcomm bind 0 <addr> 1
    model: create1          # 57600 baud
    wheel_base: 0.258       # [m]
    max_wheel_speed: 0.5    # [m/s], <= 0.5
  - id: 2
    device: /dev/ttyUSB0    # USB serial cable
    model: create2          # 115200 baud
    wheel_base: 0.235
    max_wheel_speed: 0.4
