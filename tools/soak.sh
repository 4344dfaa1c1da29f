#!/usr/bin/env bash
# The soak run (docs/game.md, "The soak run"; issue 33 item 3): 10,000 frames
# of the headless walkthrough at 160 x 90 through every AO cell and camera
# path, the gaze from `fovea fake-tracker` on loopback, killed every 500
# frames and started again 30 frames later. Passes when the resident memory
# grows by at most 2 MB from frame 1,000 to the last frame and the live GL
# textures, buffers, framebuffers and programs are the same at both.
#
#   tools/soak.sh [FRAMES] [BUILD_DIR]      e.g. tools/soak.sh 10000 build/default
#
# Uses an existing build (cmake --build --preset default). The report is
# printed and written whole to BUILD_DIR/soak/soak.txt; the exit status is
# fovea-walk's (0 PASS, 1 FAIL or an error). Not a ctest: ctest runs the
# 500-frame version (fovea_walk_soak_short). On the shared 2-core machine the
# 10,000 frames took about the time docs/game.md gives.
set -euo pipefail
cd "$(dirname "$0")/.."

if [[ "${1:-}" == -h || "${1:-}" == --help ]]; then
  sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'
  exit 0
fi
frames="${1:-10000}"
build="${2:-build/default}"
walk="$build/game/fovea-walk"
[[ -x "$walk" ]] || { echo "soak.sh: $walk not built (cmake --build --preset default)" >&2; exit 2; }

# The flicker ctest's small display, scaled to 160 x 90: the white spot
# covers part of the frame, so the gaze-dependent cells have a periphery.
exec "$walk" --soak --frames "$frames" --soak-baseline 1000 --tracker-every 500 \
  --display 2.5,1.40625,65 --scene assets/scenes/cathedral.json --build-dir "$build" \
  --tracker-exe "$build/tools/fovea" --out "$build/soak"
