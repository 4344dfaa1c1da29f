#!/bin/sh
# Records a synthetic observer's gaze to a trace (`fovea gaze --record`),
# replays it in `fovea bench --gaze trace:F` and checks the rows: one per
# method under the gaze "trace-<stem>", measured at a gaze that the replay
# rescaled from the recording's 1280x720 to the bench's size (near the
# trace's last sample, in the same proportions). Times are never checked.
set -eu
fovea="$1"
out="$2"
rm -rf "$out"
mkdir -p "$out"
"$fovea" gaze --device synthetic:3 --seconds 1 --width 1280 --height 720 --record "$out/walk.csv" > /dev/null
"$fovea" bench --scene "$3" --cameras 0 --res 128x72 --gaze trace:"$out/walk.csv" --frames 2 \
  --warmup 1 --rays 8 --no-plots --out "$out/bench"
/usr/bin/python3 - "$out" << 'PY'
import csv, sys
out = sys.argv[1]
rows = list(csv.DictReader(open(f"{out}/bench/results.csv")))
assert len(rows) == 66, f"{len(rows)} rows, expected 66 (one per method and estimator)"
assert all(r["gaze"] == "trace-walk" for r in rows), {r["gaze"] for r in rows}
last = [l.split(",") for l in open(f"{out}/walk.csv") if l[0].isdigit()][-1]
x, y = float(last[1]) * 128 / 1280, float(last[2]) * 72 / 720
gx, gy = float(rows[0]["gaze_x"]), float(rows[0]["gaze_y"])
# The filter pools the fixation, so the gaze sits near, not on, the last sample.
assert abs(gx - x) < 13 and abs(gy - y) < 8, f"gaze ({gx}, {gy}), last sample ({x}, {y})"
print("trace replayed at", gx, gy)
PY
