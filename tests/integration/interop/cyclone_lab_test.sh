#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# A Cyclone DDS participant (cyclone_estop_probe) joins a simulated lab run (Fast DDS) on the same
# domain, reads RobotState and WheelCommand, engages and releases the emergency stop, with the QoS
# idl/README.md documents for foreign endpoints. The lab must then finish as usual: every robot
# arrived, no collision, every process stopped cleanly (exit 0).
# Usage: cyclone_lab_test.sh HRVO_LAB PROBE SCENARIO.yaml OUT_DIR DOMAIN [PROBE_ARGS...]
set -euo pipefail
lab_bin=$1 probe=$2 scenario=$3 out=$4 domain=$5
shift 5

fail() { echo "FAIL: $*" >&2; exit 1; }
expect=stop
for arg in "$@"; do [ "$arg" = refused ] && expect=refused; done
# Robots with a goal have an agent; the scenario's ids in order.
ids=$(grep -o 'id: *[0-9]*' "$scenario" | grep -o '[0-9]*' | paste -sd, -)
[ -n "$ids" ] || fail "no robot ids in $scenario"

rm -rf "$out"
mkdir -p "$out"
"$lab_bin" run "$scenario" --out "$out/lab" --domain "$domain" --quiet >"$out/lab.out" 2>&1 &
lab=$!
# On any early exit: stop the lab the way Ctrl-C does (it stops every service and cleans up).
stop_lab() {
  if kill -0 "$lab" 2>/dev/null; then
    kill -INT "$lab" 2>/dev/null || true
    wait "$lab" 2>/dev/null || true
  fi
}
trap stop_lab EXIT

probe_status=0
"$probe" --domain "$domain" --robots "$ids" "$@" || probe_status=$?
if [ "$probe_status" -ne 0 ]; then
  stop_lab
  echo "--- hrvo-lab output" >&2
  tail -n 40 "$out/lab.out" >&2 || true
  fail "cyclone_estop_probe exited $probe_status"
fi

lab_status=0
wait "$lab" || lab_status=$?
trap - EXIT
cat "$out/lab.out"
[ "$lab_status" -eq 0 ] || fail "hrvo-lab exited $lab_status"
grep -q '"all_reached": true' "$out/lab/metrics.json" || fail "not all robots arrived"
grep -q '"collisions": 0,' "$out/lab/metrics.json" || fail "collisions"

# Ground truth (the simulator's trace, one row per robot every scenario period): the longest time
# every robot stood still (speed < 1 mm/s) at once during the mission, not counting the start
# and the end (all arrived). The stop must show there; a refused stop must not.
standstill=$(awk -F, '
  function step(t, v) {
    if (v < 1e-3) { if (from < 0) from = t; to = t; return }
    if (from > 0.1 && to - from > longest) { longest = to - from; at = from }
    from = -1
  }
  BEGIN { from = -1; longest = 0; at = -1; t = "" }
  NR == 1 { next }
  {
    if ($1 != t) { if (t != "") step(t, vmax); t = $1; vmax = 0 }
    v = sqrt($6 * $6 + $7 * $7); if (v > vmax) vmax = v
  }
  END { printf "%.2f %.2f\n", longest, at }' "$out/lab/trace.csv")
read -r longest at <<<"$standstill"
echo "ground truth: every robot stood still for $longest s at once, from mission time $at s"
if [ "$expect" = stop ]; then
  awk -v s="$longest" 'BEGIN { exit !(s >= 1.5) }' ||
    fail "the trace shows no standstill of every robot of 1.5 s or more during the mission"
else
  awk -v s="$longest" 'BEGIN { exit !(s < 1.0) }' ||
    fail "the robots stood still for $longest s although the stop was refused"
fi
echo "PASS: $(basename "$scenario") with a Cyclone DDS participant on domain $domain"
