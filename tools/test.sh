#!/usr/bin/env bash
# Installs what is missing, builds the default (Release, -Werror) preset and
# runs every test through ctest. Exits non-zero on any failure, and when
# ctest skipped a test: a skipped test means setup left something out (the
# dragon, for one), so it counts as a failure here.
# Extra arguments go to ctest, e.g. `tools/test.sh -L unit`.
#
# `tools/test.sh --asan [ctest arguments]` instead builds the asan preset
# (Debug, AddressSanitizer + UndefinedBehaviorSanitizer, build/asan) and runs
# its unit and gpu tests (ctest -L 'unit|gpu'); any sanitizer report fails
# the test it happens in (leaks included, UBSan does not recover).
set -euo pipefail
cd "$(dirname "$0")/.."

preset=default
labels=()
if [ "${1:-}" = "--asan" ]; then
  shift
  preset=asan
  # Left out of this mode (each runs in the default one, which CI runs), as
  # measured by the first whole run (README, "Sanitizers"):
  #  - the dragon's tests: the asan preset does not bake the dragon
  #    (FOVEA_BAKE_DRAGON=OFF; in Debug + ASan the bake would take minutes);
  #  - two bench tests that run past their timeouts (300 s, 120 s) in
  #    Debug + ASan;
  #  - the install test: a Debug build's debug info names the source tree,
  #    which that test forbids of an install.
  left_out='dragon_box|readme_look_pictures_are_current|bench_values_hold|bench_replays_a_gaze_trace|install_embed_gdssao'
  labels=(-L 'unit|gpu' -E "$left_out")
  echo "test.sh --asan: not run in this mode (see tools/test.sh): ${left_out//|/, }"
fi

tools/setup.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)"
log="build/$preset/ctest-output.log"
ctest --preset "$preset" -j "$(nproc)" --timeout 600 "${labels[@]}" "$@" 2>&1 | tee "$log"
# ctest lists tests that did not run as "  NN - name (Skipped)" (or Disabled).
# The asan preset leaves the dragon out by design (FOVEA_BAKE_DRAGON=OFF).
not_run="$(grep -E '^[[:space:]]*[0-9]+ - .* \((Skipped|Disabled)\)$' "$log" || true)"
if [ -n "$not_run" ] && [ "$preset" = default ]; then
  echo "test.sh: error: ctest did not run these tests (a skipped test is a failure of setup):" >&2
  echo "$not_run" >&2
  exit 1
fi
