#!/bin/sh
# Ctrl-C in the middle of a long run: the bench stops cleanly (exit 130),
# keeps the rows of the views it finished and marks the results incomplete.
# The first view (64x36) ends in seconds; SIGINT is sent once its rows are on
# disk, while the second (1280x720) is still being worked on.
set -u
fovea="$1"; out="$2"; scene="$3"
rm -rf "$out"
"$fovea" bench --scene "$scene" --cameras 0 --res 64x36,1280x720 --gaze center --frames 2 \
  --warmup 0 --rays 16 --no-plots --out "$out" > "$out.log" 2>&1 &
pid=$!
tries=0
until [ -f "$out/results.csv" ]; do
  tries=$((tries + 1))
  [ "$tries" -gt 600 ] && { echo "no results after 60 s"; kill "$pid"; exit 1; }
  sleep 0.1
done
kill -INT "$pid"
wait "$pid"
rc=$?
[ "$rc" -eq 130 ] || { echo "exit $rc after SIGINT, expected 130"; cat "$out.log"; exit 1; }
rows=$(wc -l < "$out/results.csv")
[ "$rows" -eq 67 ] || { echo "results.csv has $rows lines, expected the first view's 66 (15 methods and 18 beyond the paper, x 2 estimators) + header"; exit 1; }
grep -q '"complete": false' "$out/results.json" || { echo "results.json not marked incomplete"; exit 1; }
grep -q 'interrupted' "$out/report.md" || { echo "report.md does not say it was interrupted"; exit 1; }
echo "interrupted cleanly, first view kept"
