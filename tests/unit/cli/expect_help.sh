#!/usr/bin/env bash
# expect_help.sh PROGRAM [ARG...] -- WORD...: passes when `PROGRAM ARG... --help`
# exits 0 and its output holds every WORD (an option, a subcommand name).
set -u
command=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do command+=("$1"); shift; done
shift
output=$("${command[@]}" --help 2>&1)
rc=$?
echo "$output"
if [ "$rc" -ne 0 ]; then echo "--help exited $rc, expected 0"; exit 1; fi
for word in "$@"; do
  if ! grep -qF -- "$word" <<<"$output"; then echo "--help does not list $word"; exit 1; fi
done
exit 0
