#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# hrvo-lab on bad input: exit code 2, exactly one line on stderr naming the flag or the file, the
# key and the value, and nothing started or written (--out DIR is not even made).
# usage: hrvo_lab_bad_input_test.sh HRVO_LAB OUT_DIR CONFIG_DIR
set -u
lab=$1
dir=$2
config=$(cd "$3" && pwd)
rm -rf "$dir" && mkdir -p "$dir"
failures=0
# No service binaries where the launcher is told to look: a case let through could start nothing.
bin_dir=$dir/no-services
mkdir -p "$bin_dir"
four=$config/scenarios/four_corners.yaml
# [kB] Address space of each run: a reader without a size cap fails at once on /dev/zero instead of
# filling the machine. Not under AddressSanitizer, which reserves terabytes of address space.
memory_kb=2097152
grep -qa __asan_init "$lab" && memory_kb=""

expect() {  # expect NAME EXPECTED_STDERR SCENARIO [hrvo-lab options]
  local name=$1 expected=$2 scenario=$3
  shift 3
  local out=$dir/$name.out
  local stderr status
  stderr=$(
    if [ -n "$memory_kb" ]; then ulimit -v "$memory_kb"; fi
    timeout 60 "$lab" run "$scenario" --out "$out" --bin-dir "$bin_dir" --quiet "$@" 2>&1 >/dev/null
  )
  status=$?
  if [ "$status" -ne 2 ]; then echo "FAIL $name: exit $status, want 2"; failures=$((failures + 1)); fi
  if [ "$stderr" != "$expected" ]; then
    echo "FAIL $name: stderr '$stderr', want '$expected'"; failures=$((failures + 1))
  fi
  if [ -e "$out" ]; then echo "FAIL $name: made $out"; failures=$((failures + 1)); fi
}

scenario() {  # scenario NAME ROBOTS: DIR/NAME.yaml, a lab scenario with these robots
  printf 'name: %s\ntime_step: 0.0666667\nmax_time: 60\nkinematics: differential_drive\nrobots:\n%s\n' \
    "$1" "$2" > "$dir/$1.yaml"
}

# Flags.
expect bad_fault "hrvo-lab: --fault: expected link_drop:ROBOT:START:DURATION, camera_stall:START:DURATION, latency:ROBOT:START:DURATION:LATENCY, wheel_drop:ROBOT:START:DURATION or tag_hidden:ROBOT:START:DURATION (got 'bogus') (hrvo-lab --help)" \
  "$four" --fault bogus
expect fault_robot "hrvo-lab: --fault: $four has no robot 9 with a serial link (got 'link_drop:9:1:2')" \
  "$four" --fault link_drop:9:1:2
expect hidden_tag_robot "hrvo-lab: --fault: $four has no robot or moving obstacle 9 (got 'tag_hidden:9:1:2')" \
  "$four" --fault tag_hidden:9:1:2
expect kill_agent_nan "hrvo-lab: --kill-agent: expected ROBOT:SECONDS (got '1:nan') (hrvo-lab --help)" "$four" --kill-agent 1:nan
expect kill_agent_robot "hrvo-lab: --kill-agent: robot 9 has no agent in $four" "$four" --kill-agent 9:5
expect domain "hrvo-lab: --domain: expected an integer in [0, 232] (got '233') (hrvo-lab --help)" "$four" --domain 233

# Scenarios the lab cannot run.
scenario tag_id '  - {id: 1, start: [-1.5, -1.5, 0.785], goal: [1.5, 1.5]}
  - {id: 600, start: [1.5, -1.5, 2.356], goal: [-1.5, 1.5]}'
expect tag_id "hrvo-lab: $dir/tag_id.yaml: robots[1].id: robot 600 has no tag36h11 tag for the lab's camera: tags are 0 to 586, a robot's tag is its id unless $config/simulator/four_corners.yaml: robots.tag_ids gives it one (got '600')" \
  "$dir/tag_id.yaml"
scenario tiny_robot '  - {id: 1, start: [-1.5, -1.5, 0.785], goal: [1.5, 1.5]}
  - {id: 2, start: [1.5, -1.5, 2.356], goal: [-1.5, 1.5], radius: 0.001}'
expect tiny_robot "hrvo-lab: $dir/tiny_robot.yaml: robots[1].radius: robot 2 is too small to carry the lab's tag: the printed square of a 0.15 m tag ($config/simulator/four_corners.yaml: robots.tag_size) needs a radius >= 0.132583 m (got '0.001')" \
  "$dir/tiny_robot.yaml"
scenario only_obstacle '  - {id: 9, start: [0, 0, 0], velocity: [0.3, 0], cooperative: false}'
expect only_obstacle "hrvo-lab: $dir/only_obstacle.yaml: robots: the lab needs a robot with a goal to navigate (got only moving obstacles)" \
  "$dir/only_obstacle.yaml"
scenario far_away '  - {id: 1, start: [10000, 0, 0], goal: [1.5, 1.5]}
  - {id: 2, start: [1.5, -1.5, 2.356], goal: [-1.5, 1.5]}
  - {id: 3, start: [-1.5, -1.5, 0.785], goal: [1.5, -1.5]}'
expect far_away "hrvo-lab: $dir/far_away.yaml: robots[0].start: the lab's camera (1024x768 px, $config/simulator/four_corners.yaml: camera), fitted to every start and goal, covers x in [-2.17, 10000.67] m, y in [-3751.07, 3751.07] m of floor, and a 0.15 m tag here is 0.0157 px across; the localization needs 20 px, which this camera gives on at most 7.86 x 5.89 m of floor (got '[10000, 0, 0]')" \
  "$dir/far_away.yaml"
# A camera fixed over four_corners (the localization's four_corners.yaml) and a goal beyond it.
sed "s#\.\./#$config/#g; s#^camera:.*#&\n  position: [0.0, 0.0, 3.5]\n  intrinsics: {fx: 619.3548387096774, fy: 619.3548387096774, cx: 511.5, cy: 383.5}#" \
  "$config/simulator/four_corners.yaml" > "$dir/fixed_camera.yaml"
sed "s#\.\./#$config/#g; s#simulator: [^ ]*#simulator: $dir/fixed_camera.yaml#" "$config/lab/lab.yaml" > "$dir/fixed_camera_lab.yaml"
scenario beyond_view '  - {id: 1, start: [-1.5, -1.5, 0.785], goal: [1.5, 1.5]}
  - {id: 2, start: [1.5, -1.5, 2.356], goal: [4, 0]}'
expect beyond_view "hrvo-lab: $dir/beyond_view.yaml: robots[1].goal: outside the view of the lab's camera (1024x768 px, $dir/fixed_camera.yaml: camera), which covers x in [-2.89, 2.89] m, y in [-2.17, 2.17] m of floor (got '[4, 0]')" \
  "$dir/beyond_view.yaml" --config "$dir/fixed_camera_lab.yaml"
robots=""
for i in $(seq 1 33); do
  robots="$robots  - {id: $i, start: [$((i - 17)), -2, 1.571], goal: [$((i - 17)), 2]}
"
done
scenario too_many "$robots"
expect too_many "hrvo-lab: $dir/too_many.yaml: robots: the lab runs at most 32 robots and moving obstacles (got '33')" \
  "$dir/too_many.yaml"
# A scene that cannot succeed is the scenario loader's to refuse.
scenario same_goal '  - {id: 1, start: [-1.5, -1.5, 0.785], goal: [1.5, 1.5]}
  - {id: 2, start: [1.5, -1.5, 2.356], goal: [1.5, 1.5]}'
expect same_goal "hrvo-lab: $dir/same_goal.yaml: robots[1].goal: robot 2 and robot 1 cannot both arrive: goals 0 m apart, radii sum to 0.34 m, goal radii to 0.1 m (got '[1.5, 1.5]')" \
  "$dir/same_goal.yaml"
# A scenario without end: read up to the cap, not until memory runs out.
expect endless_scenario "hrvo-lab: /dev/zero: larger than 4194304 bytes, the most a settings or scenario file may hold" \
  /dev/zero

[ "$failures" -eq 0 ] && echo "all passed"
exit "$failures"
