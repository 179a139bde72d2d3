#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# An executable on bad arguments (an unknown option, a bad number, a missing value, a missing
# required option, a bad --log-level): exit code 2, nothing on stdout and exactly one line on stderr,
# "<program>: <what is wrong> (<program> --help)"; --help: the usage on stdout, exit code 0.
# Every case fails while parsing, so nothing starts.
# usage: bad_arguments_test.sh PROGRAM BINARY
#   PROGRAM: agent, bridge, localization, calibrate, simulator, sim, lab or ctl
set -u
program=$1
bin=$2
name=$(basename "$bin")
failures=0

expect() {  # expect CASE EXPECTED_WHAT [arguments]: exit 2, stderr "NAME: WHAT (NAME --help)"
  local case_name=$1 what=$2
  shift 2
  local stdout stderr status
  stderr=$(timeout 20 "$bin" "$@" 2>&1 >/dev/null)
  status=$?
  stdout=$(timeout 20 "$bin" "$@" 2>/dev/null)
  local expected="$name: $what ($name --help)"
  if [ "$status" -ne 2 ]; then echo "FAIL $case_name: exit $status, want 2"; failures=$((failures + 1)); fi
  if [ "$stderr" != "$expected" ]; then
    echo "FAIL $case_name: stderr '$stderr', want '$expected'"; failures=$((failures + 1))
  fi
  if [ -n "$stdout" ]; then echo "FAIL $case_name: stdout '$stdout'"; failures=$((failures + 1)); fi
}

help_stdout=$(timeout 20 "$bin" --help 2>/dev/null)
help_status=$?
help_stderr=$(timeout 20 "$bin" --help 2>&1 >/dev/null)
if [ "$help_status" -ne 0 ]; then echo "FAIL --help: exit $help_status, want 0"; failures=$((failures + 1)); fi
case $help_stdout in
  *"Usage: $name "*) ;;
  *) echo "FAIL --help: no 'Usage: $name' on stdout: '$help_stdout'"; failures=$((failures + 1)) ;;
esac
[ -z "$help_stderr" ] || { echo "FAIL --help: stderr '$help_stderr'"; failures=$((failures + 1)); }

# Files the cases name are never read: parsing fails first.
config=/nonexistent/settings.yaml
case $program in
  agent)
    expect unknown_option "unknown option '--robot'" --robot 1 --config "$config"
    expect bad_number "--robot-id: expected an integer in [0, 1000000] (got 'one')" --robot-id one --config "$config"
    expect negative_id "--robot-id: expected an integer in [0, 1000000] (got '-1')" --robot-id -1 --config "$config"
    expect missing_required "--config is required" --robot-id 1
    expect missing_value "--config: missing value" --robot-id 1 --config
    expect bad_log_level "--log-level: expected trace, debug, info, warn, error or off (got 'verbose')" --robot-id 1 --config "$config" --log-level verbose
    ;;
  bridge)
    expect unknown_option "unknown option '--configs'" --configs "$config"
    expect missing_required "--config is required" --command-log out.csv
    expect missing_value "--config: missing value" -c
    expect extra_argument "unexpected argument 'more.yaml'" --config "$config" more.yaml
    expect bad_log_level "--log-level: expected trace, debug, info, warn, error or off (got 'verbose')" --config "$config" --log-level verbose
    ;;
  localization)
    expect unknown_option "unknown option '--camera'" --config "$config" --camera 0
    expect missing_required "--config is required"
    expect missing_value "--config: missing value" --config
    expect bad_log_level "--log-level: expected trace, debug, info, warn, error or off (got 'verbose')" --config "$config" --log-level verbose
    ;;
  calibrate)
    expect unknown_option "unknown option '--output'" --target "$config" --output x.yaml a.png
    expect missing_required "--target is required" a.png
    expect missing_images "IMAGE is required" --target "$config"
    expect missing_value "--out: missing value" --target "$config" a.png --out
    expect bad_log_level "--log-level: expected trace, debug, info, warn, error or off (got 'verbose')" --target "$config" --log-level verbose a.png
    ;;
  simulator)
    expect unknown_option "unknown option '--latncy'" --config "$config" --latncy 0.1
    expect negative_latency "--latency: expected a number in [0, 5] (got '-1')" --config "$config" --latency -1
    expect zero_frame_rate "--frame-rate: expected a number in (0, 100] (got '0')" --config "$config" --frame-rate 0
    expect bad_number "--real-time-factor: expected a number in (0, 100] (got 'fast')" --config "$config" --real-time-factor fast
    expect nan_latency "--latency: expected a number in [0, 5] (got 'nan')" --config "$config" --latency nan
    expect bad_fault "--fault: expected link_drop:ROBOT:START:DURATION, camera_stall:START:DURATION, latency:ROBOT:START:DURATION:LATENCY, wheel_drop:ROBOT:START:DURATION or tag_hidden:ROBOT:START:DURATION (got 'link_drop:1')" --config "$config" --fault link_drop:1
    expect endless_alone "--endless requires --start-on-goals" --config "$config" --endless
    expect missing_required "--config is required" --quiet
    expect missing_value "--trace: missing value" --config "$config" --trace
    expect bad_log_level "--log-level: expected trace, debug, info, warn, error or off (got 'verbose')" --config "$config" --log-level verbose
    ;;
  sim)
    expect unknown_option "unknown option '--modes'" --scenario "$config" --modes rvo
    expect negative_margin "--safety-margin: expected a number >= 0 (got '-0.1')" --scenario "$config" --safety-margin -0.1
    expect bad_number "--fallback-horizon: expected a number >= 0 (got '10s')" --scenario "$config" --fallback-horizon 10s
    expect bad_seed "--seed: expected a non-negative integer (got '1.5')" --scenario "$config" --seed 1.5
    expect bad_kinematics "--kinematics: expected holonomic or differential_drive (got 'ackermann')" --scenario "$config" --kinematics ackermann
    expect missing_required "--scenario is required" --quiet
    expect missing_value "--mode: missing value" --scenario "$config" --mode
    expect bad_log_level "--log-level: expected trace, debug, info, warn, error or off (got 'verbose')" --scenario "$config" --log-level verbose
    ;;
  lab)
    expect missing_command "missing command (run or soak)"
    expect unknown_command "unknown command 'walk' (run or soak)" walk "$config" --out /nonexistent/out
    expect unknown_option "unknown option '--outdir'" run "$config" --outdir /nonexistent/out
    expect soak_only_option "unknown option '--duration'" run "$config" --out /nonexistent/out --duration 60
    expect zero_duration "--duration: expected a number in (0, 1000000] (got '0')" soak "$config" --out /nonexistent/out --duration 0
    expect bad_number "--sample-period: expected a number in (0, 1000000] (got 'often')" soak "$config" --out /nonexistent/out --sample-period often
    expect bad_prefix "--prefix: unknown service 'camera' (simulator, localization, bridge, agent or all)" run "$config" --out /nonexistent/out --prefix camera=nice
    expect missing_required "--out is required" run "$config"
    expect missing_scenario "SCENARIO is required" run --out /nonexistent/out
    expect missing_value "--domain: missing value" run "$config" --out /nonexistent/out --domain
    expect bad_log_level "--log-level: expected trace, debug, info, warn, error or off (got 'verbose')" run "$config" --out /nonexistent/out --log-level verbose
    ;;
  ctl)
    expect missing_command "missing command (estop, goal, status or echo)"
    expect unknown_command "unknown command 'stop' (estop, goal, status or echo)" stop --config "$config"
    expect unknown_option "unknown option '--timout'" status --config "$config" --timout 1
    expect bad_action "ACTION: expected engage or release (got 'on')" estop on --config "$config"
    expect nan_goal "X: expected a finite number (got 'nan')" goal 1 nan 2 --config "$config"
    expect bad_robot "ROBOT: expected an integer in [0, 2147483647] (got 'one')" goal one 1 2 --config "$config"
    expect missing_coordinate "Y is required" goal 1 2 --config "$config"
    expect fast_goal "--speed: expected a number in [0.01, 0.5] (got '2')" goal 1 1 2 --speed 2 --config "$config"
    expect bad_domain "--domain: expected an integer in [0, 232] (got '300')" --domain 300 status --config "$config"
    expect short_timeout "--timeout: expected a number in [0.1, 600] (got '0')" --timeout 0 status --config "$config"
    expect long_listen "--listen: expected a number in [0, 60] (got '61')" status --listen 61 --config "$config"
    expect unknown_topic "TOPIC: expected robot_state, wheel_command, goal, emergency_stop, robot_telemetry, health or camera_frame (got 'pose')" echo pose --config "$config"
    expect zero_count "--count: expected an integer in [1, 1099511627776] (got '0')" echo health --count 0 --config "$config"
    expect missing_value "--config: missing value" status --config
    ;;
  *) echo "unknown program '$program'"; exit 2 ;;
esac

[ "$failures" -eq 0 ] && echo "all passed"
exit "$failures"
