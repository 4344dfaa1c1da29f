#!/usr/bin/env bash
# The README's look pictures: camera 0 of each scene as `fovea render` draws
# it with the scene's look (tone map, exposure, ambient, sky), three views
# side by side: final with AO (full-frame, the scene's estimator) | final
# without AO | the AO alone. One PNG per scene; the ctest
# readme_look_pictures_are_current renders them again and compares.
#
#   tools/look_pictures.sh [OUT_DIR=docs/images] [FOVEA=build/default/tools/fovea] [RES=640x360]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-docs/images}
fovea=${2:-build/default/tools/fovea}
res=${3:-640x360}
command -v oiiotool >/dev/null || { echo "look_pictures: oiiotool (openimageio-tools) is not installed" >&2; exit 1; }
[[ -x $fovea ]] || { echo "look_pictures: $fovea is not built (cmake --build --preset default)" >&2; exit 1; }
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for scene in cathedral dragon_box; do
  render() {  # AO mode, view, file
    "$fovea" render --scene "assets/scenes/$scene.json" --res "$res" --ao "$1" --view "$2" \
      --warmup 1 --frames 1 --out "$work/$3" >/dev/null
  }
  render full final with_ao.png
  render off final without_ao.png
  render full ao ao.png
  target="$out/look_$scene.png"
  # Written next to the target and renamed: a picture is whole or absent.
  oiiotool "$work/with_ao.png" "$work/without_ao.png" "$work/ao.png" --mosaic:pad=8 3x1 \
    -o "$target.tmp.png"
  mv "$target.tmp.png" "$target"
  echo "wrote $target (final with AO | final without AO | AO)"
done
