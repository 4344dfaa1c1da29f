#!/bin/sh
# Runs `fovea bench` (arguments after the output folder) and checks that it
# wrote every file it promises. Times are never checked: they vary.
set -eu
out="$1"
shift
rm -rf "$out"
"$@" --out "$out"
for f in results.csv results.json report.md; do
  test -s "$out/$f" || { echo "missing $out/$f"; exit 1; }
done
# 15 methods (full n = 2..64, GD-SSAO s = 1, 1.5, 2 and s = 1 at Nmax = 8, 12, 16, 24)
# for each of the two estimators (the default), and for each 10 more beyond the paper
# (half n = 4..64, multirate s = 1, 1.5, 2 and s = 1 at Nmax = 8, 16) and 8 temporal
# ones (full and half at n = 4, 8, 16, gaze and multirate s = 1) + the header.
rows=$(wc -l < "$out/results.csv")
test "$rows" -eq 67 || { echo "results.csv has $rows lines, expected 67"; exit 1; }
for e in hemisphere:33 gtao:33; do
  n=$(grep -c "^[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,${e%:*}," "$out/results.csv")
  test "$n" -eq "${e#*:}" || { echo "results.csv has $n ${e%:*} rows, expected ${e#*:}"; exit 1; }
done
head -1 "$out/results.csv" | grep -q ',estimator,.*,heightfield_rmse,heightfield_bias,' ||
  { echo "results.csv has no estimator column or no screen-space ground truth"; exit 1; }
for m in gaze-s1 gtao-gaze-s1 gtao-full-32; do
  grep -q "| $m |" "$out/report.md" || { echo "report.md has no $m row"; exit 1; }
done
grep -q '^## Estimators at full budget and gaze' "$out/report.md" ||
  { echo "report.md has no estimators table"; exit 1; }
# The report says how to reproduce it: the whole command line.
grep -q 'command: `fovea bench .*--res 64x36 .*--out ' "$out/report.md" ||
  { echo "report.md does not give the command line"; exit 1; }
for f in raytraced heightfield ssao512 center_roi full-32 center_gaze-s1 gtao-full-32 \
    center_gtao-gaze-s1; do
  ls "$out"/images/*_"$f".png > /dev/null || { echo "missing image *_$f.png"; exit 1; }
done
# Plots only where Debian's matplotlib is installed (tools/setup.sh installs it).
if /usr/bin/python3 -c 'import matplotlib' 2> /dev/null; then
  ls "$out"/plots/error_vs_time_*.png "$out"/plots/crops_*.png > /dev/null
  grep -q '^| gtao-gaze-s1 |' "$out/summary.md" || { echo "summary.md has no estimators table"; exit 1; }
fi
echo "bench output complete"
