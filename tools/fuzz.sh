#!/usr/bin/env bash
# Builds the libFuzzer targets (the fuzz preset: clang-19, ASan + UBSan) and
# runs one or all of them, one after another with one worker each
# (docs/fuzz.md).
#
#   tools/fuzz.sh [TARGET|all] [SECONDS]      e.g. tools/fuzz.sh gltf 600
#
# Each target runs until FUZZ_RUNS executions (default 1,000,000) or SECONDS
# (default 600), whichever comes first; FUZZ_JOBS (default 2) is the build's
# parallelism. An input that crashes, leaks, runs
# longer than 1 s or allocates more than 2 GB is written to
# build/fuzz/findings/TARGET/; keep it in tests/data/fuzz/TARGET/ once fixed,
# where the ctest fuzz_replay_TARGET replays it in every build. The working
# corpus grows in build/fuzz/corpus/TARGET/ (not in git); each run appends a
# row to build/fuzz/report.md. Exits non-zero when any target found something.
#
# clang-19 and libclang-rt-19-dev are Debian 12 packages that only this script
# needs (CI replays the kept inputs with g++): installed here when run as
# root, else it says how.
set -euo pipefail
cd "$(dirname "$0")/.."

targets=(gltf scene mesh mesh_ply mesh_obj mesh_stl opengaze pupil trace shader)
which="${1:-all}"
seconds="${2:-600}"
runs="${FUZZ_RUNS:-1000000}"
build=build/fuzz

if [[ "$which" == -h || "$which" == --help ]]; then
  sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'
  exit 0
fi
if [[ "$which" != all && ! " ${targets[*]} " =~ " $which " ]]; then
  echo "tools/fuzz.sh: unknown target '$which'; expected all or one of: ${targets[*]}" >&2
  exit 2
fi
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || ((seconds == 0)); then
  echo "tools/fuzz.sh: SECONDS must be a positive whole number, found '$seconds'" >&2
  exit 2
fi

fuzzer_runtime=/usr/lib/llvm-19/lib/clang/19/lib/linux/libclang_rt.fuzzer-x86_64.a
if ! command -v clang++-19 >/dev/null || [[ ! -f "$fuzzer_runtime" ]]; then
  if [[ $(id -u) -eq 0 ]]; then
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      clang-19 libclang-rt-19-dev
  else
    echo "tools/fuzz.sh: needs clang-19 and libclang-rt-19-dev (libFuzzer); install them with" >&2
    echo "  sudo apt-get install clang-19 libclang-rt-19-dev" >&2
    exit 1
  fi
fi

cmake --preset fuzz >/dev/null
cmake --build "$build" -j "${FUZZ_JOBS:-2}"

# The seed corpus: the kept inputs plus the project's own files of each kind.
seed() {
  local target=$1 corpus=$2
  cp tests/data/fuzz/"$target"/* "$corpus"/ 2>/dev/null || true
  rm -f "$corpus"/README.md
  case "$target" in
    gltf) cp tests/unit/scene/data/*.gltf tests/unit/scene/data/*.glb \
             tests/unit/scene/data/broken/* tests/data/scenes/*.gltf "$corpus"/ ;;
    scene) cp assets/scenes/*.json tests/data/scenes/*.json "$corpus"/ ;;
    shader)
      # Each of the project's shaders as main.frag, with every include file
      # of its tree as a section (the input format of tests/fuzz/shader_fuzz.cpp).
      local root file name
      for root in shaders tests/unit/shaders/data; do
        for file in "$root"/*.vert "$root"/*.frag "$root"/*.comp; do
          [[ -f "$file" ]] || continue
          name=$(echo "${file#"$root"/}" | tr / _)
          {
            cat "$file"
            for include in "$root"/include/*.glsl; do
              printf -- '--- include/%s\n' "$(basename "$include")"
              cat "$include"
            done
          } >"$corpus/seed-${root//\//_}-$name"
        done
      done ;;
  esac
}

status=0
report=$build/report.md
[[ -f "$report" ]] || {
  echo "| target | seconds | executions | exec/s | edges (cov) | features (ft) | corpus | peak RSS MB | findings |"
  echo "|---|---|---|---|---|---|---|---|---|"
} >"$report"

for target in "${targets[@]}"; do
  [[ "$which" == all || "$which" == "$target" ]] || continue
  corpus=$build/corpus/$target findings=$build/findings/$target log=$build/logs/$target.log
  mkdir -p "$corpus" "$findings" "$(dirname "$log")"
  seed "$target" "$corpus"
  dict=()
  [[ -f tests/fuzz/dict/$target.dict ]] && dict=(-dict="tests/fuzz/dict/$target.dict")
  echo "== fuzz_$target: up to $runs executions or $seconds s (log: $log)"
  before=$(find "$findings" -type f | wc -l)
  start=$(date +%s)
  set +e
  "$build/tests/fuzz/fuzz_$target" "${dict[@]}" -runs="$runs" -max_total_time="$seconds" \
    -timeout=1 -rss_limit_mb=2048 -malloc_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$findings/" "$corpus" >"$log" 2>&1
  rc=$?
  set -e
  elapsed=$(($(date +%s) - start))
  stat() { sed -n "s/^stat::$1: *//p" "$log" | tail -1; }
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  corp=$(sed -n 's/.* corp: \([0-9]*\/[0-9]*[a-zA-Z]*\).*/\1/p' <<<"$last")
  found=$(($(find "$findings" -type f | wc -l) - before))
  echo "| $target | $elapsed | $(stat number_of_executed_units) | $(stat average_exec_per_sec) |" \
       "$cov | $ft | $corp | $(stat peak_rss_mb) | $found |" >>"$report"
  tail -1 "$report"
  if ((rc != 0 || found > 0)); then
    status=1
    echo "fuzz_$target found a problem (exit $rc); the input is in $findings/:" >&2
    grep -E 'ERROR|SUMMARY|fuzz check failed|Test unit written' "$log" | head -5 >&2 || true
    echo "reproduce: $build/tests/fuzz/fuzz_$target FILE" >&2
  fi
done
echo "report: $report"
exit $status
