#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# deploy/security/hrvo-security: what it makes (identities, key modes, signatures that verify),
# that it is idempotent, and that bad input ends with one line and exit code 2.
# usage: security_tool_test.sh <hrvo-security> <scratch dir>
set -euo pipefail
tool=$1
dir=$2/lab
err=$2/err
rm -rf "$2" && mkdir -p "$2"
fail() { echo "FAIL: $*" >&2; exit 1; }

"$tool" init "$dir" --robots 1,2 --monitor --operator --days 10 >/dev/null
for name in localization bridge simulator lab agent-1 agent-2 monitor operator; do
  for file in cert.pem key.pem permissions.xml permissions.p7s; do
    [ -f "$dir/identities/$name/$file" ] || fail "missing $name/$file"
  done
  [ "$(stat -c %a "$dir/identities/$name/key.pem")" = 600 ] || fail "$name/key.pem is not 0600"
done
[ "$(stat -c %a "$dir/ca/ca.key")" = 600 ] || fail "ca.key is not 0600"
"$tool" check "$dir" >/dev/null || fail "check of a fresh directory"
grep -q '<subject_name>CN=agent-2,O=HRVO Lab,C=XX</subject_name>' "$dir/identities/agent-2/permissions.xml" ||
  fail "agent-2's subject is not in RFC 2253 order"
grep -q '<partition>robot_2</partition>' "$dir/identities/agent-2/permissions.xml" ||
  fail "agent-2 is not granted partition robot_2"
if grep -q '<publish>' "$dir/identities/monitor/permissions.xml"; then fail "the monitor may publish"; fi
# The operator (hrvo-ctl) publishes exactly Goal and EmergencyStop.
published=$(sed -n '/<publish>/,/<\/publish>/p' "$dir/identities/operator/permissions.xml" | grep -o 'rt/hrvo/[a-z_]*' | sort | tr '\n' ' ')
[ "$published" = "rt/hrvo/emergency_stop rt/hrvo/goal " ] || fail "the operator may publish '$published'"

# Idempotent: a second init keeps everything, add-agent adds only the new identity.
before=$(sha256sum "$dir/ca/ca.pem" "$dir/identities/agent-1/cert.pem" "$dir/governance.p7s")
"$tool" init "$dir" --robots 1,2 --monitor >/dev/null
"$tool" add-agent "$dir" 3 >/dev/null
again=$("$tool" add-agent "$dir" 3)
[ "$again" = "hrvo-security: identity agent-3: kept" ] || fail "add-agent twice said '$again'"
[ "$before" = "$(sha256sum "$dir/ca/ca.pem" "$dir/identities/agent-1/cert.pem" "$dir/governance.p7s")" ] ||
  fail "a second init changed existing files"
checked=$("$tool" check "$dir") || fail "check after add-agent"
grep -q "identity agent-3: ok" <<<"$checked" || fail "agent-3 does not verify"

# Bad input: one line on stderr, exit code 2.
expect_error() {
  local expected=$1
  shift
  local status=0
  "$tool" "$@" 2>"$err" >/dev/null || status=$?
  [ "$status" = 2 ] || fail "'$*' exited $status, not 2"
  [ "$(cat "$err")" = "$expected" ] || fail "'$*' said '$(cat "$err")', not '$expected'"
}
expect_error "hrvo-security: robot id must be a non-negative integer (got 'x')" init "$dir" --robots 1,x
expect_error "hrvo-security: init: --robots is required (e.g. --robots 1,2,3,4)" init "$dir"
expect_error "hrvo-security: --days must be an integer in [1, 36500] (got '0')" init "$dir" --robots 1 --days 0
expect_error "hrvo-security: $dir/none: no certificate authority (run: hrvo-security init $dir/none --robots ...)" add-agent "$dir/none" 4
expect_error "hrvo-security: unknown command 'frobnicate' (init, add-agent, add-monitor, add-operator, check)" frobnicate "$dir"
rm -rf "$dir/identities/operator"
added=$("$tool" add-operator "$dir" --days 5 | tail -1)
[ "$added" = "hrvo-security: identity operator: created (5 days)" ] || fail "add-operator said '$added'"
echo "security tool: ok"
