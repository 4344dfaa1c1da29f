#!/bin/sh
# A scene benchmarked after another must give what it gives alone: mesh and
# texture handles index one scene's assets, so the bench must not carry its
# GPU registries from one scene to the next (it once drew the cathedral's
# meshes for the dragon box). Compares the second scene's error columns
# (deterministic: fixed ray seed, same G-buffer) between the two runs.
set -eu
fovea="$1"; out="$2"; first="$3"; second="$4"
rm -rf "$out"
common="--cameras 0 --res 64x36 --gaze center --frames 1 --warmup 0 --rays 8 --no-plots"
"$fovea" bench --scene "$second" $common --out "$out/alone" > /dev/null
"$fovea" bench --scene "$first,$second" $common --out "$out/after" > /dev/null
/usr/bin/python3 - "$out" << 'PY'
import csv, sys
out = sys.argv[1]
def rows(run):
    return list(csv.DictReader(open(f"{out}/{run}/results.csv")))
alone = rows("alone")
scene = alone[0]["scene"]
after = [r for r in rows("after") if r["scene"] == scene]
# 15 methods and 18 beyond the paper, x 2 estimators
assert len(after) == len(alone) == 66, (len(after), len(alone))
columns = [c for c in alone[0] if c.endswith("_rmse") or c.endswith("_ssim")]
for a, b in zip(alone, after):
    for c in columns:
        assert abs(float(a[c]) - float(b[c])) <= 1e-9, f"{a['label']} {c}: {a[c]} alone, {b[c]} after"
print("second scene unchanged:", len(columns), "error columns of", len(alone), "rows")
PY
