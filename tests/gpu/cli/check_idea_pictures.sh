#!/usr/bin/env bash
# The README's pictures of the idea are the ones tools/idea_pictures.sh makes
# from this build: make them again into a temporary folder and compare with
# docs/images/ (idiff, the look pictures' tolerance: at most 0.5 % of the
# pixels may differ by more than 2/255). The window's HUD shows the frame
# rate, which changes from run to run: the HUD must sit where the committed
# picture's did, and the window is compared outside it (right of it, and
# below it across the whole width).
#   check_idea_pictures.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -euo pipefail
source=$1 build=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
"$source/tools/idea_pictures.sh" "$work" "$build" >/dev/null
same() {  # committed, made, what
  if ! idiff -q -fail 0.008 -failpercent 0.5 "$1" "$2" >/dev/null 2>&1; then
    echo "$3 is not what tools/idea_pictures.sh makes now:" >&2
    idiff -fail 0.008 -failpercent 0.5 "$1" "$2" >&2 || true
    echo "regenerate: tools/idea_pictures.sh" >&2
    exit 1
  fi
}
images=$source/docs/images
for f in idea_cathedral.png walk_window.png walk_window_hud.txt; do
  [[ -f $images/$f ]] || { echo "missing docs/images/$f: run tools/idea_pictures.sh" >&2; exit 1; }
done
same "$images/idea_cathedral.png" "$work/idea_cathedral.png" docs/images/idea_cathedral.png
hud=$(cat "$work/walk_window_hud.txt")
[[ $hud == "$(cat "$images/walk_window_hud.txt")" ]] ||
  { echo "the HUD moved: $hud, docs/images/walk_window_hud.txt says $(cat "$images/walk_window_hud.txt")" >&2; exit 1; }
[[ $hud =~ at\ ([0-9]+),([0-9]+)\ size\ ([0-9]+)x([0-9]+) ]] || { echo "no HUD rectangle in '$hud'" >&2; exit 1; }
right=$((BASH_REMATCH[1] + BASH_REMATCH[3] + 2)) below=$((BASH_REMATCH[2] + BASH_REMATCH[4] + 2))
for part in "$((960 - right))x540+$right+0" "960x$((540 - below))+0+$below"; do
  oiiotool "$images/walk_window.png" --cut "$part" -o "$work/committed_part.png"
  oiiotool "$work/walk_window.png" --cut "$part" -o "$work/made_part.png"
  same "$work/committed_part.png" "$work/made_part.png" "docs/images/walk_window.png ($part, outside the HUD)"
done
echo "the idea pictures are current"
