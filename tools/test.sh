#!/usr/bin/env bash
# Installs what is missing, builds the default (Release, -Werror) preset and
# runs every test through ctest. Exits non-zero on any failure.
# Extra arguments go to ctest, e.g. `tools/test.sh -L unit`.
set -euo pipefail
cd "$(dirname "$0")/.."

tools/setup.sh
cmake --preset default >/dev/null
cmake --build --preset default -j "$(nproc)"
ctest --preset default -j "$(nproc)" --timeout 600 "$@"
