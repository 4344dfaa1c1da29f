#!/bin/sh
# check_bench_values.sh OUT FOVEA ARGS...: runs `FOVEA ARGS... --out OUT` and
# checks its results.csv with check_bench_values.py (exit 1 on any failure).
set -eu
out="$1"
shift
rm -rf "$out"
"$@" --out "$out" > "$out.log" 2>&1 || { rc=$?; cat "$out.log"; echo "bench exited $rc"; exit 1; }
/usr/bin/python3 "$(dirname "$0")/check_bench_values.py" --require-beyond "$out/results.csv"
