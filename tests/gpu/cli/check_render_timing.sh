#!/usr/bin/env bash
# check_render_timing.sh FOVEA SCENE BUILD_DIR OUT_DIR: `fovea render` with
# several --warmup/--frames pairs. For each, every printed time (each "pass"
# line and the "total" line) must name the frames it is from, and those must
# be exactly the W+1..W+N frames after the W warm-up ones: the expected text
# is built here from the options given, not taken from the code.
set -u
fovea=$1 scene=$2 build=$3 out=$4
mkdir -p "$out"
en=$(printf '\xe2\x80\x93')  # the en dash of "frames 3–5"
failed=0
for pair in "2 3" "1 1" "0 2"; do
  set -- $pair
  warmup=$1 frames=$2
  first=$((warmup + 1)) last=$((warmup + frames))
  if [ "$frames" -eq 1 ]; then
    want="frame $first (after $warmup warm-up)"
  else
    want="median of frames $first$en$last (after $warmup warm-up)"
  fi
  output=$("$fovea" render --scene "$scene" --build-dir "$build" --res 64x36 \
             --out "$out/timing_w${warmup}_n${frames}.png" --warmup "$warmup" --frames "$frames" 2>&1)
  rc=$?
  if [ "$rc" -ne 0 ]; then echo "$output"; echo "FAIL: --warmup $warmup --frames $frames: exit $rc"; failed=1; continue; fi
  timed=$(grep -E ' ms( |$)' <<<"$output")
  count=$(grep -cE '^(pass .*|total .*) ms' <<<"$timed")
  # gbuffer, ao input, gtao, ao blur, light culling, lighting, auto exposure, composite and the total.
  if [ "$count" -ne 9 ]; then echo "$output"; echo "FAIL: $count timed lines, expected 9"; failed=1; fi
  while IFS= read -r line; do
    case "$line" in
      *" ms  $want") ;;
      *) echo "FAIL: --warmup $warmup --frames $frames: \"$line\" does not end with \"$want\""; failed=1 ;;
    esac
  done <<<"$timed"
  grep -q "^timing mode: .*; $warmup warm-up frame(s) rendered and not timed" <<<"$output" ||
    { echo "FAIL: no line saying the $warmup warm-up frame(s) were not timed"; failed=1; }
  echo "--warmup $warmup --frames $frames: every time says \"$want\""
done
[ "$failed" -eq 0 ] && echo "render times name their frames"
exit "$failed"
