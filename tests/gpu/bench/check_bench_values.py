#!/usr/bin/python3
"""check_bench_values.py [--require-beyond] RESULTS.csv: the values of `fovea bench`'s rows that
follow from how the methods are built, so a wrong one is a bug, not noise.
Timings are never checked: they vary.

Per configuration (scene, camera, resolution, gaze) and AO estimator (the
`estimator` column: hemisphere or gtao; a CSV from before GTAO has none and
is all hemisphere; GTAO's labels are the hemisphere's prefixed `gtao-`):
- the full-frame rows are n = 2, 4, …, 64, each once, with mean N = n;
- GD-SSAO at Nmax 32 (s = 1, 1.5, 2) equals the same estimator's full-32
  before the blur inside its white spot, so its raw white-spot error is
  exactly 0; and that white spot is not empty (`whitespot_pixels` > 0:
  the error of no pixels is 0 too), nor the whole screen at a corner gaze
  with s = 1;
- full-32 SSAO (the hemisphere's, the reference) against itself has RMSE 0
  (and JND 0, where the columns exist);
- GD-SSAO at s = 1 has a mean N below Nmax at a corner gaze (most of the
  screen is far from the gaze), and every GD-SSAO row at most Nmax anywhere
  (at the test's 320 x 180, s = 1.5 and 2 widen the fovea over the whole
  screen even from a corner, docs/bench.md);
- every JND figure is finite and ≥ 0;
- the methods beyond the paper (either estimator), each family absent (a
  bench from before it) or all there: uniform half resolution and the
  temporal uniform rows take n samples per estimator pixel (mean N = n);
  multirate and the temporal GD-SSAO rows follow GD-SSAO's rules (mean N at
  most Nmax, below it at a corner with s = 1, a white spot that is neither
  empty nor the whole screen there).
The GD-SSAO rows at s = 1 and Nmax < 32 (`gaze-s1-n8` …) may be absent (a
bench from before them) or all there. With --require-beyond (a run of the
bench of today) every family beyond the paper must be there. Exits 1 naming
each failure.
"""
import csv
import math
import re
import sys

FULL_COUNTS = [2, 4, 8, 16, 24, 32, 48, 64]
NMAX32_LABELS = ["gaze-s1", "gaze-s1.5", "gaze-s2"]
NMAX_COUNTS = [8, 12, 16, 24]  # gaze-s1-nN, s = 1
JND_FULL32 = ["full32_jnd_p99", "full32_jnd_max", "full32_jnd_pooled"]
# The methods beyond the paper: (method column, its labels).
UNIFORM_BEYOND = {"half": [f"half-{n}" for n in (4, 8, 16, 32, 64)],
                  "full-temporal": [f"full-temporal-{n}" for n in (4, 8, 16)],
                  "half-temporal": [f"half-temporal-{n}" for n in (4, 8, 16)]}
FOVEATED_BEYOND = {"multirate": ["multirate-s1", "multirate-s1.5", "multirate-s2",
                                 "multirate-s1-n8", "multirate-s1-n16"],
                   "gaze-temporal": ["gaze-temporal-s1"],
                   "multirate-temporal": ["multirate-temporal-s1"]}


def number(text):
    """A CSV field as a float; one that is not a number reads as NaN, which
    every check below rejects (a blank field must not pass)."""
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def estimator_of(r):
    return r.get("estimator") or "hemisphere"


def method_label(r):
    """The label without the estimator's prefix: full-32, gaze-s1, …"""
    prefix = "" if estimator_of(r) == "hemisphere" else estimator_of(r) + "-"
    return r["label"][len(prefix):] if r["label"].startswith(prefix) else r["label"]


def check(rows, columns, require_beyond=False):
    failures = []
    notes = []
    beyond = set()
    configs = {}
    groups = {}
    for r in rows:
        key = (r["scene"], r["camera"], f"{r['width']}x{r['height']}", r["gaze"])
        configs.setdefault(key, []).append(r)
        groups.setdefault(key + (estimator_of(r),), []).append(r)
    estimators = sorted({estimator_of(r) for r in rows}, key=lambda e: (e != "hemisphere", e))

    def fail(r, text):
        failures.append(f"{r['scene']} cam {r['camera']} {r['width']}x{r['height']} "
                        f"{r['gaze']} {r['label']}: {text}")

    gazes = {key[3] for key in configs}
    if "center" not in gazes or not any(g.startswith("corner-") for g in gazes):
        failures.append(f"gazes {sorted(gazes)}: the checks need a centre and a corner gaze "
                        "(--gaze center,corners)")

    for key, group in groups.items():
        where = f"{key[0]} cam {key[1]} {key[2]} {key[3]}" + \
            ("" if key[4] == "hemisphere" else f" {key[4]}")
        full = [r for r in group if r["method"] == "full"]
        counts = sorted(int(r["samples"]) for r in full)
        if counts != FULL_COUNTS:
            failures.append(f"{where}: full-frame n = {counts}, expected {FULL_COUNTS}")
        for r in full:
            if number(r["mean_samples"]) != int(r["samples"]):
                fail(r, f"mean_samples = {r['mean_samples']}, expected n = {r['samples']}")
            if r["label"] == "full-32" and estimator_of(r) == "hemisphere" and \
                    number(r["full32_rmse"]) != 0:
                fail(r, f"full32_rmse = {r['full32_rmse']}, expected exactly 0")

        for method, expected in {**UNIFORM_BEYOND, **FOVEATED_BEYOND}.items():
            found = sorted(method_label(r) for r in group if r["method"] == method)
            if found and found != sorted(expected):
                failures.append(f"{where}: {method} rows {found}, expected none or {expected}")
            if found:
                beyond.add(method)
        for r in group:
            if r["method"] in UNIFORM_BEYOND and number(r["mean_samples"]) != int(r["samples"]):
                fail(r, f"mean_samples = {r['mean_samples']}, expected n = {r['samples']}")

        gaze = [r for r in group if r["method"] in ["gaze", *FOVEATED_BEYOND]]
        labels = sorted(method_label(r) for r in gaze if r["method"] == "gaze")
        extra = sorted(set(labels) - set(NMAX32_LABELS))
        nmax = [f"gaze-s1-n{n}" for n in NMAX_COUNTS]
        if sorted(set(labels) & set(NMAX32_LABELS)) != NMAX32_LABELS or \
                len(labels) != len(set(labels)) or extra not in ([], sorted(nmax)):
            failures.append(f"{where}: GD-SSAO rows {labels}, expected {NMAX32_LABELS}, "
                            f"with or without {nmax}")
        for r in gaze:
            samples, mean = int(r["samples"]), number(r["mean_samples"])
            nmax_label = re.fullmatch(r"gaze-s1-n(\d+)", method_label(r))
            if nmax_label and (int(nmax_label.group(1)) != samples or number(r["scale"]) != 1):
                fail(r, f"samples {samples}, scale {r['scale']}: expected Nmax "
                        f"{nmax_label.group(1)}, s = 1")
            pixels = number(r.get("whitespot_pixels"))
            screen = int(r["width"]) * int(r["height"])
            if not 0 < pixels <= screen:
                fail(r, f"whitespot_pixels = {r.get('whitespot_pixels')}, expected 1 to {screen} "
                        "(an empty white spot makes its error vacuously 0)")
            elif r["gaze"].startswith("corner-") and number(r["scale"]) == 1 and pixels == screen:
                fail(r, f"whitespot_pixels = {screen}, the whole screen at a corner gaze with "
                        "s = 1: nothing is foveated")
            if method_label(r) in NMAX32_LABELS:
                if samples != 32:
                    fail(r, f"samples (Nmax) = {samples}, expected 32")
                if number(r["whitespot_raw_rmse_vs_full32"]) != 0:
                    fail(r, f"whitespot_raw_rmse_vs_full32 = {r['whitespot_raw_rmse_vs_full32']}, "
                            "expected exactly 0")
            if r["gaze"].startswith("corner-") and number(r["scale"]) == 1 and not mean < samples:
                fail(r, f"mean_samples = {mean} at a corner gaze, expected < Nmax = {samples}")
            elif not mean <= samples:
                fail(r, f"mean_samples = {mean}, expected <= Nmax = {samples}")

    for column in JND_FULL32:
        if column not in columns:
            notes.append(f"skipped: no column {column} in the CSV (a bench from before the JND "
                         "metric), so full-32's JND = 0 is not checked")
            continue
        for r in rows:
            if r["label"] == "full-32" and estimator_of(r) == "hemisphere" and \
                    number(r[column]) != 0:
                fail(r, f"{column} = {r[column]}, expected exactly 0")
    jnd = [c for c in columns if "_jnd" in c]
    for column in jnd:
        for r in rows:
            value = number(r[column])
            if not (math.isfinite(value) and value >= 0):
                fail(r, f"{column} = {r[column]}, expected finite and >= 0")
    if jnd:
        notes.append(f"checked {len(jnd)} JND column(s): finite and >= 0")
    if beyond:
        notes.append(f"checked the rows beyond the paper: {', '.join(sorted(beyond))}")
    missing = sorted((set(UNIFORM_BEYOND) | set(FOVEATED_BEYOND)) - beyond)
    if require_beyond and missing:
        failures.append(f"no rows of {', '.join(missing)} (--require-beyond)")
    if any(estimator_of(r) != "hemisphere" for r in rows) and \
            not any(estimator_of(r) == "hemisphere" for r in rows):
        failures.append(f"estimators {estimators}: no hemisphere rows, the reference full-32's")
    return failures, notes, len(configs), estimators


def main():
    args = sys.argv[1:]
    require_beyond = args[:1] == ["--require-beyond"]
    args = args[1:] if require_beyond else args
    if len(args) != 1:
        print("usage: check_bench_values.py [--require-beyond] RESULTS.csv", file=sys.stderr)
        return 2
    with open(args[0], encoding="utf-8") as f:
        reader = csv.DictReader(f)
        rows = list(reader)
        columns = reader.fieldnames or []
    failures, notes, configs, estimators = check(rows, columns, require_beyond)
    for note in notes:
        print(note)
    for failure in failures:
        print("FAIL:", failure)
    if failures:
        print(f"bench values: {len(failures)} failure(s) in {len(rows)} rows")
        return 1
    print(f"bench values hold: {len(rows)} rows, {configs} configurations, "
          f"estimators {', '.join(estimators)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
