#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# A service given a bad settings file (bad value, unknown key, wrong type, missing file, malformed
# YAML, a file without end): exit code 2 and exactly one line on stderr naming the file, the key
# and the value. The good file the cases are made from loads (the service starts and runs until
# stopped), so every failure below is the edit's.
# usage: service_bad_config_test.sh SERVICE BINARY OUT_DIR CONFIG_DIR
#   SERVICE: agent, bridge, localization, simulator, lab or sim (the batch simulator)
set -u
service=$1
bin=$2
dir=$3
config=$(cd "$4" && pwd)
rm -rf "$dir" && mkdir -p "$dir"
failures=0

# The service's shipped file with its relative paths (../dds/..., ../scenarios/...) made absolute.
case $service in
  agent) shipped=$config/agent/agent.yaml ;;
  bridge) shipped=$config/bridge/bridge.yaml ;;
  localization) shipped=$config/localization/four_corners.yaml ;;
  simulator) shipped=$config/simulator/four_corners.yaml ;;
  lab) shipped=$config/lab/lab.yaml ;;
  sim) shipped=$config/scenarios/four_corners.yaml ;;
  *) echo "unknown service '$service'"; exit 2 ;;
esac
good=$(sed "s#\.\./#$config/#g" "$shipped")

# [kB] Address space for a run when set: a reader without a size cap then fails at once instead of
# filling the machine. Not under AddressSanitizer, which reserves terabytes of address space.
memory_kb=""
asan=no
grep -qa __asan_init "$bin" && asan=yes

run() {  # run FILE [SECONDS]: the service on FILE for at most SECONDS (20), its stderr on fd 1
  local file=$1 limit=${2:-20}
  (
    if [ -n "$memory_kb" ] && [ "$asan" = no ]; then ulimit -v "$memory_kb"; fi
    case $service in
      agent) timeout "$limit" "$bin" --robot-id 1 --config "$file" 2>&1 >/dev/null ;;
      bridge | localization) timeout "$limit" "$bin" --config "$file" 2>&1 >/dev/null ;;
      simulator) timeout "$limit" "$bin" --config "$file" --run-dir "$dir/run" 2>&1 >/dev/null ;;
      lab) timeout "$limit" "$bin" run "$config/scenarios/four_corners.yaml" --out "$dir/out" \
             --config "$file" 2>&1 >/dev/null ;;
      sim) timeout 60 "$bin" --scenario "$file" --quiet 2>&1 >/dev/null ;;
    esac
  )
}

check() {  # check NAME FILE EXPECTED [prefix]: exit 2, one line, equal to (or starting with) EXPECTED
  local name=$1 file=$2 expected=$3 mode=${4:-exact}
  local stderr status
  stderr=$(run "$file")
  status=$?
  if [ "$status" -ne 2 ]; then echo "FAIL $name: exit $status, want 2"; failures=$((failures + 1)); fi
  if [ "$(printf '%s\n' "$stderr" | wc -l)" -ne 1 ]; then
    echo "FAIL $name: not one line: '$stderr'"; failures=$((failures + 1))
  elif [ "$mode" = prefix ]; then
    case $stderr in
      "$expected"*) ;;
      *) echo "FAIL $name: stderr '$stderr', want it to begin '$expected'"; failures=$((failures + 1)) ;;
    esac
  elif [ "$stderr" != "$expected" ]; then
    echo "FAIL $name: stderr '$stderr', want '$expected'"; failures=$((failures + 1))
  fi
}

expect() {  # expect NAME EXPECTED_WITHOUT_FILE YAML_TEXT [prefix]: the text in DIR/NAME.yaml
  local name=$1 expected=$2 yaml=$3 mode=${4:-exact}
  local file="$dir/$name.yaml"
  printf '%s\n' "$yaml" > "$file"
  check "$name" "$file" "$lead$file: $expected" "$mode"
}

# What the service puts before the file name, and the cases: a bad value, a wrong type (as the
# service's schema reads them) and a syntax error, each an edit of the good text.
lead=""
case $service in
  agent)
    bad_value=("robot.max_wheel_speed: must be > 0 (got '-0.5')" "s/max_wheel_speed: 0.5 /max_wheel_speed: -0.5 /")
    wrong_type=("avoidance.max_neighbors: must be an integer in [0, 1000] (got 'ten')" "s/max_neighbors: 10/max_neighbors: ten/")
    ;;
  bridge)
    lead="hrvo-bridge: "
    bad_value=("robots[1].max_wheel_speed: must be <= 0.5 m/s (the Open Interface's limit) (got '0.9')" "s/max_wheel_speed: 0.4/max_wheel_speed: 0.9/")
    wrong_type=("stale_after: expected a number (got '\"0.2\"')" "s/^stale_after: 0.2 /stale_after: \"0.2\" /")
    ;;
  localization)
    bad_value=("camera.width: must be an integer in [16, 8192] (got '-1024')" "s/width: 1024/width: -1024/")
    wrong_type=("detector.refine_edges: expected true or false (got 'yes')" "s/refine_edges: true/refine_edges: yes/")
    ;;
  simulator)
    lead="hrvo-simulator: "
    bad_value=("camera.frame_rate: must be in (0, 100] (got '0')" "s/frame_rate: 15.0/frame_rate: 0/")
    wrong_type=("camera.width: must be an integer in [64, 4096] (got '1024.5')" "s/width: 1024/width: 1024.5/")
    ;;
  lab)
    lead="hrvo-lab: "
    bad_value=("startup_timeout: must be > 0 (got '-60')" "s/startup_timeout: 60.0/startup_timeout: -60/")
    wrong_type=("templates.agent: expected a string (got '[agent.yaml]')" "s#agent: $config/agent/agent.yaml#agent: [agent.yaml]#")
    ;;
  sim)
    bad_value=("time_step: must be > 0 (got '-0.0666667')" "s/time_step: 0.0666667/time_step: -0.0666667/")
    wrong_type=("robots[0].start: expected a sequence of 3 numbers [x, y, heading] (got '[-1.500000, -1.500000]')" "s/start: \[-1.500000, -1.500000, 0.785398\]/start: [-1.500000, -1.500000]/")
    ;;
esac

# The good file loads: a DDS service starts and runs until the timeout stops it (124), the batch
# simulator runs the scenario (0). The lab, which would start every service, is not run here.
printf '%s\n' "$good" > "$dir/good.yaml"
if [ "$service" != lab ]; then
  want=124
  [ "$service" = sim ] && want=0
  good_stderr=$(HRVO_DDS_DOMAIN=$((100 + RANDOM % 100)) run "$dir/good.yaml" 3)
  good_status=$?
  if [ "$good_status" -ne "$want" ]; then
    echo "FAIL good file: exit $good_status, want $want (stderr '$good_stderr')"; failures=$((failures + 1))
  fi
fi

bad_value_text=$(printf '%s\n' "$good" | sed "${bad_value[1]}")
wrong_type_text=$(printf '%s\n' "$good" | sed "${wrong_type[1]}")
[ "$bad_value_text" != "$good" ] || { echo "FAIL bad_value: the edit changed nothing"; failures=$((failures + 1)); }
[ "$wrong_type_text" != "$good" ] || { echo "FAIL wrong_type: the edit changed nothing"; failures=$((failures + 1)); }
expect bad_value "${bad_value[0]}" "$bad_value_text"
expect wrong_type "${wrong_type[0]}" "$wrong_type_text"
expect unknown_key "colour: unknown key (got 'red')" "$good
colour: red"
# An unclosed flow sequence on the last line: yaml-cpp reports the end of the text.
expect malformed "line $(( $(printf '%s\n' "$good" | wc -l) + 2 )), column 1: YAML syntax error: end of sequence flow not found" "$good
extra: [1, 2"
check missing_file "$dir/does_not_exist.yaml" "$lead$dir/does_not_exist.yaml: cannot open file"
# A file without end: read up to the cap on settings and scenario files (common/config's
# kMaxConfigFileBytes), not until memory runs out.
memory_kb=2097152
check endless_file /dev/zero "$lead/dev/zero: larger than 4194304 bytes, the most a settings or scenario file may hold"
memory_kb=""

[ "$failures" -eq 0 ] && echo "all passed"
exit "$failures"
