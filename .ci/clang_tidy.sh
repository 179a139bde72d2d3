#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# clang-tidy (the root .clang-tidy) over the project's own C++ sources: every .cpp under common/,
# services/ and tests/ in the build's compile_commands.json, and the headers under those folders
# that they include; not the IDL code generated into the build tree, not system headers. Any
# finding fails (WarningsAsErrors: '*').
# Usage: .ci/clang_tidy.sh [build dir [file regex...]]. The build dir defaults to build-tidy and is
# configured here when it has no compile_commands.json; only the generated IDL headers are built.
# File regexes (matched against absolute paths, e.g. 'services/bridge/') narrow the run to some of
# the project's sources, for a quick check of what one changed; CI gives none.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd -P)
build=${1:-build-tidy}
shift $(( $# > 0 ? 1 : 0 ))
start=$(date +%s)

if [ ! -f "$build/compile_commands.json" ]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
    -DHRVO_BUILD_BENCHMARKS=OFF
fi
# The sources include the fastddsgen headers: generate them (and compile nothing else).
cmake --build "$build" --target hrvo_msgs -j"$(nproc)"

# The project's sources in the database, narrowed by the regexes given (each file once: a source
# compiled into two targets is listed twice).
own="${root}/(common|services|tests)/.*\\.(cpp|cc|cxx)"
mapfile -t files < <(sed -n -E "s#^ *\"file\": \"(${own})\",?\$#\\1#p" "$build/compile_commands.json" |
  sort -u)
if [ "$#" -gt 0 ]; then
  mapfile -t files < <(printf '%s\n' "${files[@]}" | grep -E "$(IFS='|'; echo "$*")" || true)
fi
count=${#files[@]}
if [ "$count" -eq 0 ]; then
  echo "clang-tidy: no project sources in $build/compile_commands.json${1:+ match $*}" >&2
  exit 1
fi
# run-clang-tidy takes regexes: each file's path, escaped and anchored.
sources=()
for file in "${files[@]}"; do
  sources+=("^$(printf '%s' "$file" | sed 's/[].*+?(){}|^$\\[]/\\&/g')\$")
done

log=$(mktemp)
trap 'rm -f "$log" "$log.findings"' EXIT
status=0
run-clang-tidy -quiet -p "$build" -j"$(nproc)" -header-filter="^${root}/(common|services|tests)/" \
  "${sources[@]}" >"$log" 2>&1 || status=$?
# Findings only (the tool also echoes each file's command line and "N warnings generated").
# A header's finding is reported once per source that includes it: print and count it once
# (without the colours run-clang-tidy always asks for).
sed 's/\x1b\[[0-9;]*m//g' "$log" | grep -E ': (warning|error): ' | sort -u >"$log.findings" || true
cat "$log.findings"
findings=$(wc -l <"$log.findings")
if [ "$status" -ne 0 ] && [ "$findings" -eq 0 ]; then
  sed 's/\x1b\[[0-9;]*m//g' "$log" >&2
fi
echo "clang-tidy: $count files checked in $(( $(date +%s) - start )) s, $findings findings"
[ "$status" -eq 0 ] && [ "$findings" -eq 0 ]
