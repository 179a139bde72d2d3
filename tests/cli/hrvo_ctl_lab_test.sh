#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# hrvo-ctl against a running simulated lab (four_corners): `status` lists the four robots and
# the services, `echo` prints JSON lines, `estop engage` stops every robot (their estimated speeds
# fall to zero and their positions hold), `estop release` lets them go on and arrive, `goal`
# is acknowledged; on a domain where nothing runs, `status` ends with one line and exit 1; bad
# arguments exit 2. Every wait is on DDS samples (hrvo-ctl echo), bounded.
# usage: hrvo_ctl_lab_test.sh HRVO_LAB HRVO_CTL SCENARIO OUT_DIR DOMAIN
set -u
lab=$1 ctl=$2 scenario=$3 out=$4 domain=$5
rm -rf "$out"
mkdir -p "$out"
failures=0
fail() { echo "FAIL: $*"; failures=1; }

"$lab" run "$scenario" --out "$out/lab" --domain "$domain" --quiet > "$out/lab.log" 2>&1 &
lab_pid=$!
trap 'kill -INT $lab_pid 2>/dev/null; wait $lab_pid 2>/dev/null' EXIT
# The lab writes config/ctl.yaml before it starts anything.
for _ in $(seq 100); do [ -s "$out/lab/config/ctl.yaml" ] && break; sleep 0.1; done
run_ctl() { "$ctl" --config "$out/lab/config/ctl.yaml" "$@"; }

# Largest |v| [m/s] and the positions of a batch of RobotState lines (one per robot and frame).
speeds() { sed -E 's/.*"vx":([^,]*),"vy":([^,]*),.*/\1 \2/' | awk '{ v = sqrt($1*$1 + $2*$2); if (v > m) m = v } END { printf "%.4f\n", m }'; }
positions() { sed -E 's/.*"robot_id":([0-9]+),.*"x":([^,]*),"y":([^,]*),.*/\1 \2 \3/'; }

# Wait until the robots drive (the mission has begun).
moving=false
for _ in $(seq 200); do
  top=$(run_ctl --timeout 30 echo robot_state --count 4 | speeds)
  if awk -v v="$top" 'BEGIN { exit !(v > 0.1) }'; then moving=true; break; fi
done
$moving || fail "the robots never drove (last top speed $top m/s)"

table=$(run_ctl status --listen 1.5)
status=$?
echo "$table"
[ "$status" -eq 0 ] || fail "status exit $status"
for robot in 1 2 3 4; do
  echo "$table" | grep -Eq "^$robot +[0-9.]+ s .* up +safe" || fail "status: robot $robot not up and safe"
done
for service in agent_1 agent_2 agent_3 agent_4 bridge localization; do
  echo "$table" | grep -q "^$service " || fail "status: no $service"
done

lines=$(run_ctl echo wheel_command --count 3)
[ "$(echo "$lines" | grep -c '^{"robot_id":[0-9]*,"stamp":{"sec":')" -eq 3 ] ||
  fail "echo wheel_command: \"$lines\""

engage=$(run_ctl estop engage --reason "ctl test")
status=$?
echo "$engage"
[ "$status" -eq 0 ] || fail "estop engage exit $status"
[[ "$engage" =~ acknowledged\ by\ [5-9]\ reader ]] || fail "estop engage: \"$engage\" (bridge and 4 agents)"
stopped=false
for _ in $(seq 60); do  # frames: the filter's speed estimate settles within ~1 s of the stop
  top=$(run_ctl echo robot_state --count 4 | speeds)
  if awk -v v="$top" 'BEGIN { exit !(v < 0.01) }'; then stopped=true; break; fi
done
$stopped || fail "robots still moving after the emergency stop (top speed $top m/s)"
# Held: over 30 frames (2 s) no robot moves more than 5 mm.
held=$(run_ctl echo robot_state --count 120 | positions | awk '
  { if (!($1 in x0)) { x0[$1] = $2; y0[$1] = $3 }
    d = sqrt(($2 - x0[$1])^2 + ($3 - y0[$1])^2); if (d > m) m = d }
  END { printf "%.4f\n", m }')
echo "largest move while engaged: $held m"
awk -v d="$held" 'BEGIN { exit !(d < 0.005) }' || fail "a robot moved $held m while the emergency stop was engaged"

release=$(run_ctl estop release)
[[ "$release" =~ acknowledged ]] || fail "estop release: \"$release\""
goal=$(run_ctl goal 1 1.5 1.5 --speed 0.25)  # robot 1's own goal: the run still ends as planned
[[ "$goal" =~ goal\ \(1.500,\ 1.500\)\ at\ 0.250\ m/s\ for\ robot\ 1:\ acknowledged ]] || fail "goal: \"$goal\""

wait $lab_pid
lab_status=$?
trap - EXIT
cat "$out/lab.log"
[ "$lab_status" -eq 0 ] || fail "hrvo-lab exit $lab_status after the release (logs in $out/lab/logs)"
grep -q '"all_reached": true' "$out/lab/metrics.json" 2>/dev/null || fail "not every robot arrived"

# Nothing on this domain now: one line, exit 1, within the timeout.
nobody=$(run_ctl --domain $((domain + 1)) --timeout 1 status 2>&1 >/dev/null)
status=$?
[ "$status" -eq 1 ] || fail "status on an empty domain: exit $status, want 1"
[[ "$nobody" =~ ^hrvo-ctl:\ no\ RobotState,\ RobotTelemetry\ or\ Health\ on\ domain\ [0-9]+\ \(open\)\ within\ 1.0\ s ]] ||
  fail "status on an empty domain said \"$nobody\""
bad=$(run_ctl goal 1 nan 2 2>&1)
status=$?
[ "$status" -eq 2 ] || fail "goal with NaN: exit $status, want 2"
[[ "$bad" == "hrvo-ctl: X: expected a finite number (got 'nan') (hrvo-ctl --help)" ]] || fail "goal with NaN said \"$bad\""
exit $failures
