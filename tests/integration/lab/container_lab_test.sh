#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The lab with every service in its own podman container (deploy/container/hrvo-container):
# images built from this build tree, one container per process on the lab's podman network,
# the simulated camera driving the run. Skips (77) where podman cannot run a container (not
# root, podman or runc missing).
# Usage: container_lab_test.sh HRVO_LAB BUILD_DIR SCENARIO.yaml OUT_DIR LAB_NAME DOMAIN
set -euo pipefail
lab_bin=$1 build_dir=$2 scenario=$3 out=$4 name=$5 domain=$6
tool="$(cd "$(dirname "$0")/../../.." && pwd)/deploy/container/hrvo-container"
fail() { echo "FAIL: $*" >&2; exit 1; }

"$tool" check || exit 77
rm -rf "$out"
mkdir -p "$out"
cleanup() { "$tool" down --lab "$name" >/dev/null 2>&1 || true; }
trap cleanup EXIT
cleanup  # what an earlier, interrupted run may have left

started=$(date +%s)
"$tool" build --build-dir "$build_dir"
echo "images built in $(( $(date +%s) - started )) s"
# Before any DDS process starts on this host (see hrvo-container up).
"$tool" up --lab "$name"

status=0
since=$(date --iso-8601=seconds)
"$lab_bin" run "$scenario" --out "$out" --domain "$domain" --quiet \
  --prefix "all=$tool run --lab $name --name {name} --mount {out} --" || status=$?
cat "$out/metrics.json" 2>/dev/null || true
echo
[ "$status" -eq 0 ] || fail "hrvo-lab exited $status (logs in $out/logs)"
grep -q '"all_reached": true' "$out/metrics.json" || fail "not all robots arrived"
grep -q '"collisions": 0,' "$out/metrics.json" || fail "collisions"
grep -q '"oscillations_per_robot": ' "$out/metrics.json" || fail "no oscillations_per_robot"
samples=$(grep -o '"latency_samples": [0-9]*' "$out/metrics.json" | grep -o '[0-9]*$')
[ "${samples:-0}" -gt 100 ] || fail "only ${samples:-0} commands reached the bridge"
[ -s "$out/trace.png" ] || fail "no figure"

# Every process of the run really ran in its own container of this lab.
robots=$(ls "$out"/config/agent_*.yaml | wc -l)
containers=$("$tool" podman events --stream=false --since "$since" --filter event=start \
  --filter "label=hrvo-lab=$name" --format '{{.Name}}' | grep -v -- '-infra$' | sort -u)
echo "containers started: $(echo $containers)"
for process in simulator localization bridge $(seq -f 'agent_%g' 1 "$robots"); do
  grep -qx "hrvo-$name-$process" <<<"$containers" || fail "no container ran $process"
done

# The deployment description (lab.kube.yaml) plays with these images: host paths swapped for
# this machine's (settings from the repository's config/, character devices that exist here),
# every container is created with its image and arguments, and the agents start and run.
kube="$out/kube"
mkdir -p "$kube/etc/hrvo/localization"
cp -r "$(dirname "$tool")/../../config/"{dds,agent,bridge} "$kube/etc/hrvo/"
cp "$(dirname "$tool")/../../config/localization/four_corners.yaml" \
  "$kube/etc/hrvo/localization/localization.yaml"
sed -e "s|path: /etc/hrvo,|path: $kube/etc/hrvo,|" -e 's|path: /dev/video0,|path: /dev/null,|' \
  -e 's|path: /dev/rfcomm\([0-9]\),|path: /dev/zero,|' -e 's|name: hrvo-lab$|name: hrvo-kube-test|' \
  "$(dirname "$tool")/lab.kube.yaml" >"$kube/lab.kube.yaml"
kube_down() { "$tool" podman kube down "$kube/lab.kube.yaml" >/dev/null 2>&1 || true; }
trap 'kube_down; cleanup' EXIT
"$tool" podman kube play --start=false "$kube/lab.kube.yaml" >/dev/null
created=$("$tool" podman ps --all --filter pod=hrvo-kube-test --format '{{.Names}} {{.Image}} {{.Command}}' \
  --no-trunc | grep -v -- '-infra ')
echo "$created"
for expected in "localization localhost/hrvo-localization:latest --config /etc/hrvo/localization/localization.yaml" \
                "bridge localhost/hrvo-bridge:latest --config /etc/hrvo/bridge/bridge.yaml" \
                "agent-1 localhost/hrvo-agent:latest --robot-id 1 --config /etc/hrvo/agent/agent.yaml"; do
  grep -q "^hrvo-kube-test-$expected\$" <<<"$created" || fail "lab.kube.yaml: no container '$expected'"
done
"$tool" podman start hrvo-kube-test-agent-1 >/dev/null
# Follows its log until the start line, which a loaded machine prints well after the start, for
# up to 60 s; the log ends early if the container stops.
awaited='robot 1 on DDS domain'
if ! grep -q -m1 -- "$awaited" < <(timeout 60 "$tool" podman logs --follow hrvo-kube-test-agent-1 2>&1); then
  fail "the agent of lab.kube.yaml did not log '$awaited' within 60 s of its start (container" \
    "$("$tool" podman inspect --format '{{.State.Status}}' hrvo-kube-test-agent-1 2>&1)):" \
    "$("$tool" podman logs hrvo-kube-test-agent-1 2>&1)"
fi
state=$("$tool" podman inspect --format '{{.State.Status}}' hrvo-kube-test-agent-1)
[ "$state" = running ] || fail "the agent of lab.kube.yaml is $state, not running"
kube_down

# Nothing left behind: no container of the run, and after down no network either.
left=$("$tool" podman ps --all --filter "label=hrvo-lab=$name" --format '{{.Names}}' |
  grep -v -- '-infra$' || true)
[ -z "$left" ] || fail "containers left after the run: $left"
"$tool" down --lab "$name"
if "$tool" status --lab "$name" >/dev/null; then fail "lab $name still up after down"; fi
echo "PASS: $(basename "$scenario") with every service in a container"
