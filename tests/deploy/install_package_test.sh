#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# `cmake --install` gives a working lab and a CMake package another project can link.
# Usage: install_package_test.sh CMAKE BUILD_DIR WORK_DIR CONSUMER_SOURCE_DIR CXX_COMPILER GENERATOR
#
# 1. Installs every component of BUILD_DIR into WORK_DIR/prefix.
# 2. Checks that bin/ has every executable a lab runs, and etc/hrvo the configs, templates and
#    scenarios the installed lab file names, with the installed security tool.
# 3. Runs the installed executables from the prefix alone: hrvo-lab --help names the installed lab
#    file as its default, and a run refused before any DDS for a fault on a robot the scenario lacks
#    (an error that comes only after the lab file and all its templates loaded); hrvo-sim runs the
#    installed headon scenario (no DDS).
# 4. Configures, builds and runs tests/deploy/consumer with -DCMAKE_PREFIX_PATH=WORK_DIR/prefix:
#    find_package(hrvo) from the prefix, and the HRVO planner on two robots head-on.
# Exit status: 0 pass, 1 fail.
set -euo pipefail

if [ "$#" -ne 6 ]; then
  echo "usage: $0 CMAKE BUILD_DIR WORK_DIR CONSUMER_SOURCE_DIR CXX_COMPILER GENERATOR" >&2
  exit 1
fi
cmake=$1 build_dir=$2 work=$3 consumer=$4 cxx=$5 generator=$6

fail() {
  echo "FAIL: $*"
  exit 1
}

rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
unset DESTDIR

"$cmake" --install "$build_dir" --prefix "$prefix" > "$work/install.log" 2>&1 ||
  fail "cmake --install $build_dir --prefix $prefix: see $work/install.log"

for program in hrvo-lab hrvo-sim hrvo-simulator hrvo-localization hrvo-localization-calibrate \
               hrvo-bridge hrvo-agent hrvo-ctl hrvo-security; do
  [ -x "$prefix/bin/$program" ] || fail "$prefix/bin/$program: not installed"
done
conf_dir=$prefix/etc/hrvo
for file in lab/lab.yaml lab/lab_hd.yaml simulator/four_corners.yaml simulator/lab_hd.yaml \
            localization/four_corners.yaml localization/localization.yaml bridge/bridge.yaml \
            agent/agent.yaml ctl/ctl.yaml dds/hrvo_qos.xml scenarios/four_corners.yaml \
            scenarios/headon.yaml; do
  [ -f "$conf_dir/$file" ] || fail "$conf_dir/$file: not installed"
done
grep -qx "  tool: $prefix/bin/hrvo-security" "$conf_dir/lab/lab.yaml" ||
  fail "$conf_dir/lab/lab.yaml: security.tool is not the installed $prefix/bin/hrvo-security"
for file in include/hrvo/hrvo/planner.h lib/cmake/hrvo/hrvoConfig.cmake \
            lib/cmake/hrvo/hrvoConfigVersion.cmake lib/cmake/hrvo/hrvoTargets.cmake; do
  [ -f "$prefix/$file" ] || fail "$prefix/$file: not installed"
done

help=$("$prefix/bin/hrvo-lab" --help) || fail "$prefix/bin/hrvo-lab --help: exit $?"
grep -qF "(default $conf_dir/lab/lab.yaml)" <<< "$help" ||
  fail "hrvo-lab --help does not name $conf_dir/lab/lab.yaml as the default lab file: $help"

four=$conf_dir/scenarios/four_corners.yaml
status=0
stderr=$(timeout 60 "$prefix/bin/hrvo-lab" run "$four" --out "$work/lab_out" --quiet \
           --fault link_drop:9:1:2 2>&1 > /dev/null) || status=$?
want="hrvo-lab: --fault: $four has no robot 9 with a serial link (got 'link_drop:9:1:2')"
[ "$status" -eq 2 ] && [ "$stderr" = "$want" ] ||
  fail "installed hrvo-lab with its default lab file: exit $status, stderr '$stderr'; want 2, '$want'"

"$prefix/bin/hrvo-sim" --scenario "$conf_dir/scenarios/headon.yaml" --quiet \
  --metrics "$work/headon.json" > "$work/hrvo-sim.log" 2>&1 ||
  fail "installed hrvo-sim on headon.yaml: exit $? (see $work/hrvo-sim.log)"
[ -s "$work/headon.json" ] || fail "installed hrvo-sim wrote no $work/headon.json"

"$cmake" -S "$consumer" -B "$work/consumer" -G "$generator" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix" > "$work/consumer.log" 2>&1 ||
  fail "configuring the consumer: see $work/consumer.log"
grep -qx "hrvo_DIR:PATH=$prefix/lib/cmake/hrvo" "$work/consumer/CMakeCache.txt" ||
  fail "the consumer found another hrvo package: $(grep hrvo_DIR "$work/consumer/CMakeCache.txt")"
"$cmake" --build "$work/consumer" >> "$work/consumer.log" 2>&1 ||
  fail "building the consumer against $prefix: see $work/consumer.log"
"$work/consumer/hrvo_consumer" || fail "the consumer's head-on check"
echo "PASS: installed into $prefix; the consumer built against it"
