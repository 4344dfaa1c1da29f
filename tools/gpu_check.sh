#!/usr/bin/env bash
# gpu_check.sh: GPU timings of both AO estimators (hemisphere SSAO and
# GTAO), full-frame and gaze-dependent, per pass, on a
# machine with an NVIDIA GPU and nothing of ours installed. Run it inside the
# folder tools/gpu_bundle.sh made (copied there as ./gpu_check.sh):
#
#   ./gpu_check.sh
#
# It runs `fovea bench --timing-only` on the cathedral and the dragon at
# 1280x720 and 1920x1080 (camera 0, gaze at the centre) through the EGL
# device platform, with GPU timer queries (GL_TIME_ELAPSED per pass), and
# prints the GL renderer, the ms per pass of every method of each estimator
# (full-32 … gaze-s1-n24 with the `ssao` pass, gtao-full-32 … with `gtao`)
# and the ratios (the same estimator's full-32) / method for the estimator's
# pass, the AO chain (AO input + estimator + blur) and the frame; then the two
# estimators at full budget side by side. Files: out/timing.csv,
# out/timing.md, out/bench.log.
#
# Overrides: GPU_CHECK_RES (e.g. 320x180 for a quick test), GPU_CHECK_FRAMES
# (timed frames, 20), GPU_CHECK_WARMUP (5), GPU_CHECK_CAMERAS (0, or all),
# GPU_CHECK_OUT (./out), GPU_CHECK_ESTIMATORS (hemisphere,gtao; one of them
# halves the run); FOVEA_EGL_PLATFORM (device; surfaceless for Mesa)
# and FOVEA_EGL_DEVICE=N (one EGL device by its index).
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
[ -x "$here/bin/fovea" ] ||
  { echo "gpu_check.sh: no $here/bin/fovea: run the copy inside a bundle made by tools/gpu_bundle.sh"; exit 1; }
export LD_LIBRARY_PATH="$here/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
export FOVEA_SHADER_DIR="$here/shaders"
export FOVEA_EGL_PLATFORM="${FOVEA_EGL_PLATFORM:-device}"
res="${GPU_CHECK_RES:-1280x720,1920x1080}"
frames="${GPU_CHECK_FRAMES:-20}"
warmup="${GPU_CHECK_WARMUP:-5}"
cameras="${GPU_CHECK_CAMERAS:-0}"
estimators="${GPU_CHECK_ESTIMATORS:-hemisphere,gtao}"
out="${GPU_CHECK_OUT:-$here/out}"
mkdir -p "$out"

# The bundle carries no glibc: the machine's must be as new as the binaries need.
if [ -s "$here/glibc_required" ] && have="$(getconf GNU_LIBC_VERSION 2>/dev/null)"; then
  need="$(cat "$here/glibc_required")"
  have="${have#glibc }"
  if [ "$(printf '%s\n%s\n' "$need" "$have" | sort -V | head -1)" != "$need" ]; then
    echo "gpu_check.sh: this machine has glibc $have, the bundle needs $need (rebuild it on an older distribution)"
    exit 1
  fi
fi
missing="$(ldd "$here/bin/fovea" | grep 'not found' || true)"
if [ -n "$missing" ]; then echo "gpu_check.sh: libraries not found:"; echo "$missing"; exit 1; fi

echo "gpu_check.sh: $res, camera $cameras, estimators $estimators," \
     "$warmup warm-up + $frames timed frames per method;" \
     "FOVEA_EGL_PLATFORM=$FOVEA_EGL_PLATFORM${FOVEA_EGL_DEVICE:+, FOVEA_EGL_DEVICE=$FOVEA_EGL_DEVICE}"
start=$SECONDS
"$here/bin/fovea" bench --timing-only \
    --scene "$here/assets/scenes/cathedral.json,$here/assets/scenes/dragon_box.json" \
    --cameras "$cameras" --res "$res" --gaze center --estimators "$estimators" \
    --frames "$frames" --warmup "$warmup" \
    --out "$out" --build-dir "$here/build" > "$out/bench.log" 2> "$out/bench.stderr"
rc=$?
if [ "$rc" -ne 0 ] || grep -q '^skipping ' "$out/bench.log"; then
  cat "$out/bench.log"; tail -20 "$out/bench.stderr"
  echo "gpu_check.sh: fovea bench failed (exit $rc) or skipped a scene"
  exit 1
fi
context="$(sed -n 's/^context: //p' "$out/bench.log")"
echo "GL: $context"
case "$context" in
  *"software rasteriser"*) echo "gpu_check.sh: NOTE: a software rasteriser, not a GPU: times are fenced CPU times" ;;
esac
# The tables: one per scene and size, ms per pass (medians of the named
# frames) and the ratios to full-32.
grep -vE '^(context:|wrote )' "$out/bench.log"
# The estimators at full budget and gaze side by side, per view (awk: the
# GPU machine need not have python).
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
  $col["method"] ~ /^(gtao-)?(full-32|gaze-s1)$/ {
    if (!header++) {
      print "estimators at full budget and gaze (ms, medians):"
      printf "  %-34s %-14s %9s %9s %9s\n", "view", "method", "estimator", "AO chain", "frame"
    }
    printf "  %-34s %-14s %9.3f %9.3f %9.3f\n", $col["scene"] " cam " $col["camera"] " " \
      $col["width"] "x" $col["height"], $col["method"], $col["estimator_ms"], \
      $col["ao_chain_ms"], $col["frame_ms"]
  }' "$out/timing.csv"
echo "gpu_check.sh: done in $((SECONDS - start)) s; $out/timing.csv, $out/timing.md"
