#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The lab in a /dev/shm as small as a container's (Docker and podman give 64 MiB): with 64 MiB
# four_corners runs and every robot arrives; with 4 MiB the lab refuses before anything starts
# (one line: how much it needs, how much is free, how to give more; exit 2), and a service alone
# in 512 KiB refuses with the same kind of line (exit 1) instead of dying of SIGBUS. Runs in a
# private mount namespace with a tmpfs on /dev/shm (root, or unshare's user namespaces): exit 77
# (skipped) otherwise.
# usage: hrvo_lab_small_shm_test.sh arrives|refuses HRVO_LAB SCENARIO OUT_DIR [AGENT AGENT_YAML]
set -u
mode=$1 lab=$2 scenario=$3 out=$4 agent=${5:-} agent_yaml=${6:-}
if ! unshare -m true 2>/dev/null; then
  echo "SKIP: no mount namespace here (unshare -m)"
  exit 77
fi
rm -rf "$out"
mkdir -p "$out"
# shellcheck disable=SC2016  # expanded by the inner shell
unshare -m bash -c '
  set -u
  mode=$1 lab=$2 scenario=$3 out=$4 agent=$5 agent_yaml=$6
  failures=0
  fail() { echo "FAIL: $*"; failures=1; }
  line="/dev/shm has [0-9.]+ MiB free, .* would take [0-9.]+ MiB of shared memory for DDS: give it more \(podman/docker run --shm-size=[0-9]+m\), remove what fills it, or run over UDP only \(HRVO_DDS_PROFILE=hrvo_udp_only\)\$"
  case $mode in
    arrives)
      mount -t tmpfs -o size=64m tmpfs /dev/shm || exit 77
      "$lab" run "$scenario" --out "$out/lab" --domain 190 --quiet > "$out/lab.log" 2>&1
      status=$?
      cat "$out/lab.log"
      [ "$status" -eq 0 ] || fail "hrvo-lab exit $status, want 0 (logs in $out/lab/logs)"
      grep -q "killed by SIGBUS" "$out/lab.log" && fail "a service died of SIGBUS"
      metrics="$out/lab/metrics.json"
      if [ ! -s "$metrics" ]; then
        fail "no $metrics"
      else
        grep -q "\"all_reached\": *true" "$metrics" || fail "not every robot arrived ($metrics)"
        grep -q "\"collisions\": *0[,}]" "$metrics" || fail "collisions ($metrics)"
      fi
      ;;
    refuses)
      mount -t tmpfs -o size=4m tmpfs /dev/shm || exit 77
      stderr=$("$lab" run "$scenario" --out "$out/lab" --domain 191 --quiet 2>&1 >/dev/null)
      status=$?
      echo "hrvo-lab in 4 MiB: exit $status: $stderr"
      [ "$status" -eq 2 ] || fail "hrvo-lab exit $status, want 2"
      [[ "$stderr" =~ ^hrvo-lab:\ $line ]] || fail "hrvo-lab said \"$stderr\""
      [[ "$stderr" == *"the lab'"'"'s 8 DDS participants would take"* ]] || fail "hrvo-lab said \"$stderr\""
      [ -e "$out/lab/logs" ] && fail "the lab started services"
      umount /dev/shm
      mount -t tmpfs -o size=512k tmpfs /dev/shm || exit 77
      stderr=$(HRVO_DDS_DOMAIN=191 "$agent" --config "$agent_yaml" --robot-id 1 2>&1 >/dev/null)
      status=$?
      echo "hrvo-agent in 512 KiB: exit $status: $stderr"
      [ "$status" -eq 1 ] || fail "hrvo-agent exit $status, want 1 (135 is SIGBUS)"
      [[ "$stderr" =~ ^hrvo-agent:\ $line ]] || fail "hrvo-agent said \"$stderr\""
      [[ "$stderr" == *"this participant would take"* ]] || fail "hrvo-agent said \"$stderr\""
      ;;
    *) echo "unknown mode $mode"; exit 2 ;;
  esac
  leftovers=$(ls /dev/shm)
  [ -z "$leftovers" ] || fail "left in /dev/shm: $leftovers"
  exit $failures
' small_shm "$mode" "$lab" "$scenario" "$out" "$agent" "$agent_yaml"
