#!/usr/bin/env bash
# Installs what is missing, builds the default (Release, -Werror) preset and
# runs every test through ctest. Exits non-zero on any failure, and when
# ctest skipped a test: a skipped test means setup left something out (the
# dragon, for one), so it counts as a failure here.
# Extra arguments go to ctest, e.g. `tools/test.sh -L unit`.
set -euo pipefail
cd "$(dirname "$0")/.."

tools/setup.sh
cmake --preset default >/dev/null
cmake --build --preset default -j "$(nproc)"
log=build/default/ctest-output.log
ctest --preset default -j "$(nproc)" --timeout 600 "$@" 2>&1 | tee "$log"
# ctest lists tests that did not run as "  NN - name (Skipped)" (or Disabled).
not_run="$(grep -E '^[[:space:]]*[0-9]+ - .* \((Skipped|Disabled)\)$' "$log" || true)"
if [ -n "$not_run" ]; then
  echo "test.sh: error: ctest did not run these tests (a skipped test is a failure of setup):" >&2
  echo "$not_run" >&2
  exit 1
fi
