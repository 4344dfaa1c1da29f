#!/usr/bin/env bash
# The README's look pictures are the ones tools/look_pictures.sh makes from
# this build: render them again into a temporary folder and compare each
# with docs/images/ (idiff: at most 0.5 % of the pixels may differ by more
# than 2/255, room for llvmpipe's rounding on another CPU; a changed tone
# map, exposure or look moves most pixels by far more).
#   check_look_pictures.sh FOVEA SOURCE_DIR WORK_DIR
set -euo pipefail
fovea=$1 source=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
"$source/tools/look_pictures.sh" "$work" "$fovea" >/dev/null
for scene in cathedral dragon_box; do
  committed="$source/docs/images/look_$scene.png"
  [[ -f $committed ]] || { echo "missing $committed: run tools/look_pictures.sh" >&2; exit 1; }
  if ! idiff -q -fail 0.008 -failpercent 0.5 "$committed" "$work/look_$scene.png" >"$work/idiff_$scene.txt" 2>&1; then
    echo "docs/images/look_$scene.png is not what tools/look_pictures.sh makes now:" >&2
    idiff -fail 0.008 -failpercent 0.5 "$committed" "$work/look_$scene.png" >&2 || true
    echo "regenerate: tools/look_pictures.sh" >&2
    exit 1
  fi
done
echo "the look pictures are current"
