#!/usr/bin/env bash
# expect.sh RC REGEX COMMAND...: passes when COMMAND exits with status RC and
# its output (stdout and stderr) matches the extended regex REGEX. ctest's
# PASS_REGULAR_EXPRESSION alone ignores the exit status, so a checker that
# printed its message and then failed (or a bench that crashed after it)
# would pass; every bench test runs through this instead.
set -u
want=$1
pattern=$2
shift 2
output=$("$@" 2>&1)
rc=$?
echo "$output"
if [ "$rc" -ne "$want" ]; then echo "expect.sh: exit $rc, expected $want"; exit 1; fi
if ! grep -Eq -- "$pattern" <<<"$output"; then echo "expect.sh: output does not match: $pattern"; exit 1; fi
exit 0
