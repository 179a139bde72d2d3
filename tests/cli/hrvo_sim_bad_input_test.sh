#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# hrvo-sim on bad input: exit code 2, one line on stderr naming file, key and value, no output files.
set -u
sim=$1
dir=$2
rm -rf "$dir" && mkdir -p "$dir"
failures=0

expect() {  # expect NAME EXPECTED_STDERR YAML_TEXT [extra args]
  local name=$1 expected=$2 yaml=$3
  shift 3
  local file="$dir/$name.yaml"
  printf '%s\n' "$yaml" > "$file"
  local stderr
  stderr=$("$sim" --scenario "$file" --trace "$dir/$name.csv" --metrics "$dir/$name.json" "$@" 2>&1 >/dev/null)
  local status=$?
  if [ "$status" -ne 2 ]; then echo "FAIL $name: exit $status, want 2"; failures=$((failures + 1)); fi
  if [ "$stderr" != "$expected" ]; then
    echo "FAIL $name: stderr '$stderr', want '$expected'"; failures=$((failures + 1))
  fi
  if [ -e "$dir/$name.csv" ] || [ -e "$dir/$name.json" ]; then
    echo "FAIL $name: wrote output"; failures=$((failures + 1))
  fi
}

good='name: t
time_step: 0.1
max_time: 10
kinematics: holonomic
robots:
  - {id: 1, start: [0, 0, 0], goal: [1, 0]}'

expect negative_radius "$dir/negative_radius.yaml: robots[0].radius: must be > 0 (got '-0.1')" \
  "${good/goal: \[1, 0\]\}/goal: [1, 0], radius: -0.1\}}"
expect unknown_key "$dir/unknown_key.yaml: colour: unknown key (got 'red')" "$good
colour: red"
expect bad_mode "hrvo-sim: --mode: expected hrvo, rvo or vo (got 'orca') (hrvo-sim --help)" "$good" --mode orca
expect bad_seed "hrvo-sim: --seed: expected a non-negative integer (got '-3') (hrvo-sim --help)" "$good" --seed -3
expect bad_time_step "hrvo-sim: --time-step: expected a number in [0.001, 1] (got '0') (hrvo-sim --help)" "$good" --time-step 0
missing_stderr=$("$sim" --scenario "$dir/does_not_exist.yaml" 2>&1 >/dev/null)
status=$?
if [ "$status" -ne 2 ] || [ "$missing_stderr" != "$dir/does_not_exist.yaml: cannot open file" ]; then
  echo "FAIL missing file: exit $status, stderr '$missing_stderr'"; failures=$((failures + 1))
fi
# And a good file runs and writes both outputs.
printf '%s\n' "$good" > "$dir/good.yaml"
if ! "$sim" --scenario "$dir/good.yaml" --trace "$dir/good.csv" --metrics "$dir/good.json" --quiet; then
  echo "FAIL good scenario did not succeed"; failures=$((failures + 1))
fi
[ "$(head -n 1 "$dir/good.csv" 2>/dev/null)" = "t,id,x,y,theta,vx,vy" ] || { echo "FAIL trace header"; failures=$((failures + 1)); }
grep -q '"all_reached": true' "$dir/good.json" 2>/dev/null || { echo "FAIL metrics"; failures=$((failures + 1)); }
[ "$failures" -eq 0 ] && echo "all passed"
exit "$failures"
