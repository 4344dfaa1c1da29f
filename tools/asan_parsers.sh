#!/usr/bin/env bash
# The parsers of outside input under AddressSanitizer + UndefinedBehaviorSanitizer,
# as CI runs them after tools/test.sh (.ci/run; README, "Sanitizers"):
# configures and builds the asan-parsers preset (build/asan-parsers: -O1 -g with
# asserts, -fsanitize=address,undefined, UBSan not recovering; FOVEA_PARSERS_ONLY,
# so only the engine modules the parsers live in, tools/assets' mesh readers
# and their tests are built), then runs every test that build has:
#   - fuzz_replay_TARGET, the kept fuzz inputs of each target of tests/fuzz/;
#   - the parsers' unit tests, one ctest entry per TEST, from the executables
#     listed in `expected_executables` below.
# It fails on a failing test; on any sanitizer report, even in a test that
# passed (a process whose exit status a test ignores): AddressSanitizer and
# LeakSanitizer write theirs to build/asan-parsers/sanitizer-reports/, and
# UBSan's (which ignores log_path beside ASan and aborts the process, being
# built not to recover) are found in ctest's log of every test's output;
# on a skipped or disabled test; and when a fuzz target or an executable
# listed here contributed no test: a skipped check that still reports
# success would be a defect.
# The Debian packages are tools/setup.sh's (nothing more is needed: GCC's
# libasan and libubsan come with g++). ASAN_PARSERS_JOBS sets the build's and
# ctest's parallelism (default: nproc). Extra arguments go to ctest.
set -euo pipefail
cd "$(dirname "$0")/.."

preset=asan-parsers
build=build/$preset
jobs="${ASAN_PARSERS_JOBS:-$(nproc)}"
# The unit tests of the parsers' modules (tests/CMakeLists.txt, FOVEA_PARSERS_ONLY).
expected_executables=(core_tests scene_tests gaze_tests gaze_network_tests gaze_fault_tests
                      shader_source_tests mesh_reader_tests)
# One replay per fuzz target: every tests/fuzz/TARGET_fuzz.cpp.
for source in tests/fuzz/*_fuzz.cpp; do
  target="$(basename "$source" _fuzz.cpp)"
  expected_executables+=("fuzz_replay_$target")
done

start=$SECONDS
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$jobs"
build_s=$((SECONDS - start))

# Every expected executable must have at least one test, and every test must
# come from an expected executable (nothing else slips into the count).
ctest --test-dir "$build" --show-only=json-v1 >"$build/tests.json"
python3 - "$build/tests.json" "${expected_executables[@]}" <<'PY' || {
import json, os, sys
expected = sys.argv[2:]
with open(sys.argv[1]) as listing:
    tests = json.load(listing)["tests"]
count = {name: 0 for name in expected}
stray = []
for test in tests:
    exe = os.path.basename(test["command"][0]) if test.get("command") else "(no command)"
    if exe in count:
        count[exe] += 1
    else:
        stray.append(f'{test["name"]} ({exe})')
empty = [name for name, n in count.items() if n == 0]
for name in empty:
    print(f"asan_parsers.sh: error: no test of {name} in the build", file=sys.stderr)
for name in stray:
    print(f"asan_parsers.sh: error: a test from an executable not listed here: {name}", file=sys.stderr)
print(f"asan_parsers.sh: {len(tests)} tests from {len(expected)} executables: " +
      ", ".join(f"{name} {n}" for name, n in count.items()))
sys.exit(1 if empty or stray or not tests else 0)
PY
  echo "asan_parsers.sh: error: the tests of $build are not those expected (see above)" >&2
  exit 1
}

reports="$PWD/$build/sanitizer-reports"
rm -rf "$reports"
mkdir -p "$reports"
log="$build/ctest-output.log"
start=$SECONDS
set +e
ASAN_OPTIONS="detect_leaks=1:log_path=$reports/asan" UBSAN_OPTIONS="print_stacktrace=1" \
  ctest --test-dir "$build" -j "$jobs" --timeout 600 --no-tests=error --output-on-failure "$@" \
  2>&1 | tee "$log"
status=${PIPESTATUS[0]}
set -e
test_s=$((SECONDS - start))

failed=0
if [ "$status" -ne 0 ]; then
  echo "asan_parsers.sh: error: ctest failed (exit status $status)" >&2
  failed=1
fi
not_run="$(grep -E '^[[:space:]]*[0-9]+ - .* \((Skipped|Disabled)\)$' "$log" || true)"
if [ -n "$not_run" ]; then
  echo "asan_parsers.sh: error: ctest did not run these tests (none may skip here):" >&2
  echo "$not_run" >&2
  failed=1
fi
if ! grep -qE '^[0-9]+% tests passed, [0-9]+ tests failed out of [1-9][0-9]*$' "$log"; then
  echo "asan_parsers.sh: error: no ctest summary with at least one test in $log" >&2
  failed=1
fi
# Every test's output, passed or failed, in full.
output="$build/Testing/Temporary/LastTest.log"
pattern='runtime error: |ERROR: [A-Za-z]+Sanitizer|SUMMARY: [A-Za-z]+Sanitizer'
if [ ! -s "$output" ]; then
  echo "asan_parsers.sh: error: no test output log at $output" >&2
  failed=1
elif grep -qE "$pattern" "$output"; then
  echo "asan_parsers.sh: error: sanitizer reports in the tests' output ($output):" >&2
  grep -nE "$pattern|^[0-9]+/[0-9]+ Test: " "$output" | grep -B1 -E "$pattern" >&2
  failed=1
fi
shopt -s nullglob
found=("$reports"/*)
if [ ${#found[@]} -gt 0 ]; then
  echo "asan_parsers.sh: error: ${#found[@]} sanitizer report(s) in $reports:" >&2
  for report in "${found[@]}"; do
    echo "--- $report" >&2
    cat "$report" >&2
  done
  failed=1
fi
echo "asan_parsers.sh: build ${build_s} s, tests ${test_s} s ($jobs jobs)"
exit "$failed"
