#!/usr/bin/env bash
# check_bench_timing.sh OUT WARMUP FRAMES FOVEA bench ...: runs
# `fovea bench --timing-only --warmup WARMUP --frames FRAMES` and checks what
# it promises: timing.csv and timing.md and nothing of a full run (no
# results.csv, no images); one row per method (15 per estimator run, and
# each estimator's 18 beyond the paper: half-N and multirate-*, whose
# estimator and blur run on rate grids, and the temporal ones) with a
# median for every pass the frame runs (the estimator's: ssao or gtao) and the
# three ratios, each estimator's full-32's being exactly 1; every
# row timed on frames WARMUP+1..WARMUP+FRAMES, never a warm-up frame; and the
# printed table headed by those frames. The expected frames come from the
# options given here. Times themselves are not checked: they vary.
set -u
out=$1 warmup=$2 frames=$3
shift 3
rm -rf "$out"
output=$("$@" --timing-only --warmup "$warmup" --frames "$frames" --out "$out" 2>&1)
rc=$?
echo "$output"
[ "$rc" -eq 0 ] || { echo "FAIL: exit $rc"; exit 1; }
for f in timing.csv timing.md; do test -s "$out/$f" || { echo "FAIL: missing $out/$f"; exit 1; }; done
for f in results.csv results.json report.md images; do
  test -e "$out/$f" && { echo "FAIL: --timing-only wrote $out/$f"; exit 1; }
done
first=$((warmup + 1)) last=$((warmup + frames))
en=$(printf '\xe2\x80\x93')
if [ "$frames" -eq 1 ]; then want="frame $first (after $warmup warm-up)"
else want="median of frames $first$en$last (after $warmup warm-up)"; fi
grep -q "^cathedral, camera 0, .*: ms per pass, $want; timing mode: " <<<"$output" ||
  { echo "FAIL: the printed table is not headed by \"$want\""; exit 1; }
grep -q "^## .*: $want\$" "$out/timing.md" || { echo "FAIL: timing.md does not name \"$want\""; exit 1; }
/usr/bin/python3 - "$out/timing.csv" "$warmup" "$frames" <<'PY' || exit 1
import csv, sys
path, warmup, frames = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
rows = list(csv.DictReader(open(path)))
fail = []
estimators = sorted({r["estimator"] for r in rows})
expected = 33 * len(estimators)
if len(rows) != expected:
    fail.append(f"{len(rows)} rows, expected {expected}: 15 methods and 18 beyond the paper for "
                f"each of {estimators}")
for r in rows:
    # Temporal methods time their accumulation, the others none.
    if ("-temporal-" in r["method"]) != bool(r.get("ao_temporal_ms")):
        fail.append(f"{r['method']}: ao_temporal_ms = {r.get('ao_temporal_ms')!r}")
pass_of = {"hemisphere": "ssao_ms", "gtao": "gtao_ms"}
passes = ["gbuffer_ms", "ao_input_ms", "lighting_ms", "composite_ms"]
rate_pass_of = {"hemisphere": "ssao_rate_", "gtao": "gtao_rate_"}
for r in rows:
    m = r["method"]
    # GTAO's labels are the hemisphere's with a "gtao-" prefix.
    bare = m[len("gtao-"):] if m.startswith("gtao-") else m
    if bare.startswith(("half-", "multirate-")):
        # Rate grids: the tiles, each rate's estimator and blur, the upsampling.
        grid_pass = rate_pass_of.get(r["estimator"], "?")
        rates = [k for k in r if k.startswith(grid_pass) and r[k]]
        other_rates = [k for k in r if k.startswith(tuple(rate_pass_of.values())) and
                       not k.startswith(grid_pass) and r[k]]
        if other_rates:
            fail.append(f"{m}: {other_rates} timed, not the {r['estimator']} estimator's")
        for p in passes + ["ao_rate_tiles_ms", "ao_upsample_ms", "estimator_ms", "ao_chain_ms",
                           "frame_ms", "estimator_ratio", "ao_chain_ratio", "frame_ratio"]:
            if p not in r or r[p] == "" or not float(r[p]) > 0:
                fail.append(f"{m}: {p} = {r.get(p)!r}, expected a positive number")
        if not rates:
            fail.append(f"{m}: no {grid_pass}N_ms timed")
        elif abs(sum(float(r[k]) for k in rates) - float(r["estimator_ms"] or 0)) > 1e-5:
            fail.append(f"{m}: estimator_ms {r['estimator_ms']} is not the sum of {rates}")
        for p in ("ssao_ms", "gtao_ms", "ao_blur_ms"):
            if r.get(p):
                fail.append(f"{m}: {p} timed on rate grids")
        if bare.startswith("half-") and any(k != f"{grid_pass}2_ms" for k in rates):
            fail.append(f"{m}: {rates} timed, expected only {grid_pass}2_ms")
        continue
    passes_here = passes + ["ao_blur_ms"]
    if (r["estimator"] == "gtao") != m.startswith("gtao-"):
        fail.append(f"{m}: estimator {r['estimator']!r} does not match the label")
    mine = pass_of.get(r["estimator"], "?")
    for p in passes_here + [mine, "estimator_ms", "ao_chain_ms", "frame_ms", "estimator_ratio",
                       "ao_chain_ratio", "frame_ratio"]:
        if p not in r or r[p] == "" or not float(r[p]) > 0:
            fail.append(f"{m}: {p} = {r.get(p)!r}, expected a positive number")
    if (int(r["frames"]), int(r["first_timed_frame"]), int(r["last_timed_frame"]), int(r["warmup"])) != \
            (frames, warmup + 1, warmup + frames, warmup):
        fail.append(f"{m}: timed {r['frames']} frames {r['first_timed_frame']}..{r['last_timed_frame']}"
                    f" after {r['warmup']} warm-up, expected {frames} frames {warmup + 1}..{warmup + frames}")
    if mine in r and r[mine] != r["estimator_ms"]:
        fail.append(f"{m}: estimator_ms {r['estimator_ms']} is not its pass's {mine} {r[mine]}")
    other = [p for e, p in pass_of.items() if e != r["estimator"] and r.get(p)]
    if other:
        fail.append(f"{m}: {other} timed, not the {r['estimator']} estimator's pass")
for e in estimators:
    label = "full-32" if e == "hemisphere" else f"{e}-full-32"
    full = [r for r in rows if r["method"] == label]
    if len(full) != 1:
        fail.append(f"no {label} row")
        continue
    for k in ["estimator_ratio", "ao_chain_ratio", "frame_ratio"]:
        if float(full[0][k]) != 1.0:
            fail.append(f"{label}: {k} = {full[0][k]}, expected exactly 1")
    # One or two timed frames: a median is their mean, so the chain's median
    # is the sum of its passes'.
    chain = float(full[0]["ao_input_ms"]) + float(full[0]["estimator_ms"]) + \
        float(full[0]["ao_blur_ms"])
    if abs(chain - float(full[0]["ao_chain_ms"])) > 1e-5:
        fail.append(f"{label}: ao_chain_ms {full[0]['ao_chain_ms']} is not AO input + "
                    f"{pass_of[e]} + blur = {chain}")
for f in fail:
    print("FAIL:", f)
sys.exit(1 if fail else 0)
PY
echo "timing-only output complete"
