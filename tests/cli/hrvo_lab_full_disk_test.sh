#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# hrvo-lab with --out on a filesystem too small for the run's results: it refuses before anything
# starts (one line, exit code 2) instead of losing the results at the end. Needs a private mount
# namespace for a small tmpfs (root, or unshare's user namespaces): exit 77 (skipped) otherwise.
set -u
lab=$1
scenario=$2
if ! unshare -m true 2>/dev/null; then
  echo "SKIP: no mount namespace here (unshare -m)"
  exit 77
fi
# shellcheck disable=SC2016  # expanded by the inner shell
unshare -m bash -c '
  set -u
  lab=$1 scenario=$2
  small=$(mktemp -d)
  mount -t tmpfs -o size=4m tmpfs "$small" || exit 77
  stderr=$("$lab" run "$scenario" --out "$small/out" --domain 231 --quiet 2>&1 >/dev/null)
  status=$?
  failures=0
  if [ "$status" -ne 2 ]; then echo "FAIL: exit $status, want 2"; failures=1; fi
  pattern="^hrvo-lab: $small/out: [0-9]+ MiB free, the run.s results need up to [0-9]+ MiB: free some space or choose another --out\$"
  if ! [[ "$stderr" =~ $pattern ]]; then echo "FAIL: stderr \"$stderr\""; failures=1; fi
  if [ -e "$small/out" ]; then echo "FAIL: --out was made"; failures=1; fi
  echo "stderr: $stderr"
  umount "$small" && rmdir "$small"
  exit $failures
' full_disk "$lab" "$scenario"
