#!/usr/bin/env bash
# expect_failure.sh REGEX COMMAND...: passes when COMMAND exits non-zero (and
# was not killed by a signal: no crash) and its output matches REGEX.
set -u
pattern=$1
shift
output=$("$@" 2>&1)
rc=$?
echo "$output"
if [ "$rc" -eq 0 ]; then echo "expected a failure, got exit 0"; exit 1; fi
if [ "$rc" -gt 128 ]; then echo "killed by signal $((rc - 128)): a crash"; exit 1; fi
if ! grep -Eq -- "$pattern" <<<"$output"; then echo "output does not match: $pattern"; exit 1; fi
exit 0
