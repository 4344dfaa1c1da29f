#!/usr/bin/env bash
# The README's estimator pictures from a `fovea bench` run: for camera 0 of
# each scene, ray-traced AO | full-frame SSAO-32 | full-frame GTAO-32 side by
# side (the blurred AO, 1 = white), one PNG per scene.
#
#   tools/estimator_pictures.sh BENCH_OUT [OUT_DIR=docs/images] [RES=1280x720]
set -euo pipefail
bench=${1:?usage: tools/estimator_pictures.sh BENCH_OUT [OUT_DIR] [RES]}
out=${2:-docs/images}
res=${3:-1280x720}
command -v oiiotool >/dev/null || { echo "estimator_pictures: oiiotool (openimageio-tools) is not installed" >&2; exit 1; }
mkdir -p "$out"
made=0
for scene in cathedral "dragon box"; do
  tag="${scene}_cam0_${res}"
  images=("$bench/images/${tag}_raytraced.png" "$bench/images/${tag}_full-32.png"
          "$bench/images/${tag}_gtao-full-32.png")
  missing=0
  for f in "${images[@]}"; do [[ -f $f ]] || { echo "estimator_pictures: $f is missing" >&2; missing=1; }; done
  ((missing)) && continue
  target="$out/estimators_${tag// /_}.png"
  # Written next to the target and renamed: a picture is whole or absent.
  oiiotool "${images[@]}" --mosaic:pad=8 3x1 -o "$target.tmp.png"
  mv "$target.tmp.png" "$target"
  echo "wrote $target (ray-traced | SSAO-32 | GTAO-32)"
  made=$((made + 1))
done
((made > 0)) || { echo "estimator_pictures: no scene had all three images in $bench" >&2; exit 1; }
