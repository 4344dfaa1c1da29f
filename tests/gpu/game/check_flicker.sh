#!/bin/sh
# check_flicker.sh OUT FRAMES FOVEA-WALK [ARGS...]: runs the still-camera
# flicker tour for FRAMES frames into OUT and checks flicker.csv. Full-32
# does not depend on the gaze, so on a still camera every one of its rows
# must be exactly 0 (JND and changed pixels); GD-SSAO's figures must be
# finite and ≥ 0; every variant has one row per frame t ≥ 1; and GD-SSAO at
# s = 1 (a display that leaves it a periphery) must flicker in some frame
# (p99 above 0: the test can see flicker) but stay below 1 JND in every
# frame. The exit code is the verdict (fovea-walk's own included, through
# set -e).
set -eu
out="$1"
frames="$2"
shift 2
rm -rf "$out"
"$@" --frames "$frames" --out "$out"
csv="$out/flicker.csv"
test -s "$csv" || { echo "missing $csv"; exit 1; }
grep -q '^check: full-32 identical in every frame' "$out/flicker.txt" ||
  { echo "$out/flicker.txt does not report full-32 as still"; exit 1; }
awk -F, -v frames="$frames" '
  NR == 1 {
    if ($0 != "frame,time_s,variant,p99,max,above1,pooled,changed_px,gaze_x,gaze_y,gaze_valid,s_multiplier,full_quality") {
      print "unexpected header: " $0; bad = 1
    }
    next
  }
  {
    rows[$3]++
    for (i = 4; i <= 8; ++i) {
      # A finite number ≥ 0: digits, a point, an exponent; no sign, nan or inf.
      if ($i !~ /^[0-9]+(\.[0-9]+)?(e[-+][0-9]+)?$/) {
        print "line " NR ": column " i " of " $3 " is \"" $i "\", not a finite value >= 0"; bad = 1
      }
    }
    if ($3 == "gaze-s1") {
      if ($4 + 0 > s1max) s1max = $4 + 0
      if ($4 + 0 >= 1) { print "line " NR ": gaze-s1 flickers visibly, p99 " $4 " >= 1 JND"; bad = 1 }
    }
    if ($3 == "full-32" && ($4 != "0" || $5 != "0" || $6 != "0" || $7 != "0" || $8 != "0")) {
      print "line " NR ": full-32 flickers on a still camera: " $0; bad = 1
    }
  }
  END {
    n = split("full-32 gaze-s1 gaze-s1.5 gaze-s2 multirate-s1 multirate-temporal-s1", variants, " ")
    for (v = 1; v <= n; ++v)
      if (rows[variants[v]] != frames - 1) {
        print variants[v] ": " rows[variants[v]] + 0 " rows, expected " frames - 1; bad = 1
      }
    if (s1max <= 0) {
      print "gaze-s1 never flickers: its white spot covers the frame (no periphery to see)"; bad = 1
    }
    exit bad
  }' "$csv"
echo "flicker: full-32 exactly 0 in $((frames - 1)) frames, GD-SSAO finite and >= 0, gaze-s1 above 0 and below 1 JND"
