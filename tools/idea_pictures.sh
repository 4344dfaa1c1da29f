#!/usr/bin/env bash
# The README's pictures of the idea:
#  - idea_cathedral.png: camera 0 of the cathedral at 1280 x 720 on the
#    paper's display with the gaze up and right of the centre, as `fovea
#    render --ao gaze` draws it, three views side by side at half size: the
#    final frame | the gaze-dependent AO | the per-pixel sample budget N(E)
#    (blue Nmin .. red Nmax), each with the gaze marked;
#  - walk_window.png: the fovea-walk window (960 x 540, under Xvfb) with its
#    compact HUD and the gaze cursor, the synthetic gaze, 40 frames in.
# The ctest readme_idea_pictures_are_current makes them again and compares.
#
#   tools/idea_pictures.sh [OUT_DIR=docs/images] [BUILD=build/default]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-docs/images}
build=${2:-build/default}
fovea=$build/tools/fovea walk=$build/game/fovea-walk
command -v oiiotool >/dev/null || { echo "idea_pictures: oiiotool (openimageio-tools) is not installed" >&2; exit 1; }
command -v xvfb-run >/dev/null || { echo "idea_pictures: xvfb-run (xvfb) is not installed" >&2; exit 1; }
for exe in "$fovea" "$walk"; do
  [[ -x $exe ]] || { echo "idea_pictures: $exe is not built (cmake --build --preset default)" >&2; exit 1; }
done
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

for view in final ao samples; do
  "$fovea" render --scene assets/scenes/cathedral.json --res 1280x720 --ao gaze --view "$view" \
    --show-gaze --gaze 880,260 --warmup 1 --frames 1 --out "$work/$view.png" >/dev/null
done
# Written next to the target and renamed: a picture is whole or absent.
oiiotool "$work/final.png" "$work/ao.png" "$work/samples.png" --mosaic:pad=8 3x1 --resize 50% \
  -o "$out/idea_cathedral.tmp.png"
mv "$out/idea_cathedral.tmp.png" "$out/idea_cathedral.png"
echo "wrote $out/idea_cathedral.png (final | gaze-dependent AO | samples per pixel, gaze marked)"

printf '2 press G\n40 windowshot %s\n41 quit\n' "$work/walk_window.png" >"$work/walk.script"
xvfb-run --auto-servernum --server-args="-screen 0 1280x720x24" "$walk" --width 960 --height 540 \
  --gaze synthetic --no-vsync --scene assets/scenes/cathedral.json --build-dir "$build" \
  --script "$work/walk.script" >"$work/walk.log" 2>&1 || { cat "$work/walk.log" >&2; exit 1; }
# The HUD's rectangle as the game reports it, for the check (its numbers change from run to run).
grep -o 'fovea-walk at [0-9]*,[0-9]* size [0-9]*x[0-9]*' "$work/walk.log" | head -1 >"$out/walk_window_hud.txt.tmp"
cp "$work/walk_window.png" "$out/walk_window.tmp.png"
mv "$out/walk_window.tmp.png" "$out/walk_window.png"
mv "$out/walk_window_hud.txt.tmp" "$out/walk_window_hud.txt"
echo "wrote $out/walk_window.png (the window with its HUD: $(cat "$out/walk_window_hud.txt"))"
