#!/usr/bin/env bash
# Installs what is missing, builds, and runs fovea's main job, the
# walkthrough game: with a display, fovea-walk opens its window in the
# cathedral; without one (or with FOVEA_DEMO_HEADLESS=1) it renders the
# "tour" camera path headless through EGL into out/tour: every 10th frame as
# PNG (full and gaze-dependent AO), frames.csv, summary.txt with the
# AO-pass and frame-time ratios gaze / full, and contact_sheet.png, the image
# to open first (those frames side by side: full AO | gaze-dependent AO with
# the gaze marked | the ROI mask). The demo frame (one frame of the render
# graph) is written first, as before.
#   FOVEA_DEMO_FRAMES, FOVEA_DEMO_SIZE (WxH) size the headless tour.
set -euo pipefail
cd "$(dirname "$0")/.."

tools/setup.sh
cmake --preset default >/dev/null
cmake --build --preset default -j "$(nproc)"
mkdir -p out
build/default/tools/fovea demo-frame --out out/demo.png --size 1280x720 --graph out/demo-graph.dot
echo "demo frame: $(pwd)/out/demo.png (render graph: out/demo-graph.dot)"

walk=build/default/game/fovea-walk
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ "${FOVEA_DEMO_HEADLESS:-0}" != 1 ]; then
  echo "opening the fovea-walk window (H: help, Esc: quit)"
  exec "$walk" --gaze mouse
fi

size="${FOVEA_DEMO_SIZE:-1280x720}"
rm -rf out/tour
"$walk" --headless --camera tour --gaze synthetic --frames "${FOVEA_DEMO_FRAMES:-60}" \
  --width "${size%x*}" --height "${size#*x}" --every 10 --out out/tour
echo "headless tour: frames in $(pwd)/out/tour/frame_*.png, per-frame CSV $(pwd)/out/tour/frames.csv,"
echo "summary $(pwd)/out/tour/summary.txt"
echo
echo "open first: $(pwd)/out/tour/contact_sheet.png"
echo "  (rows: every 10th tour frame and the last; columns: full AO | gaze-dependent AO, gaze marked | ROI mask, gaze marked)"
