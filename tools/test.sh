#!/usr/bin/env bash
# Installs what is missing, builds the default (Release, -Werror) preset and
# runs every test through ctest. Exits non-zero on any failure.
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
  labels=(-L 'unit|gpu')
fi

tools/setup.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)"
ctest --preset "$preset" -j "$(nproc)" --timeout 600 "${labels[@]}" "$@"
