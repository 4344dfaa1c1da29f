#!/usr/bin/env python3
"""Fits the JOD mapping of engine/reference/jod.hpp on FovVideoVDP's scores.

    tools/fit_jod.py --fovea build/default/tools/fovea --oracle ../shared/oracle/fvvdp \
        --stats build/default/jod_stats.csv

1. Per pair, `fovea compare --band-stats` (hidden; --also takes more tests
   against the same reference) prints the per-band spatial pools Q_b of the
   masked band differences at five spatial exponents β; they do not depend
   on the fitted parameters, so they are computed once and kept in --stats
   (delete it to recompute).
2. The model Q_JOD = 10 − (Σ_b w(f_b)·Q_b)^γ (α folded into the weights;
   w ≥ 0 piecewise linear in log₂ cpd between nodes at 0.25·2^k cpd,
   k = 0 … 7, as JodSettings::weight in engine/reference/jod.cpp) is fitted
   by least squares in JOD, for each β of the grid, on the oracle's 138
   fovea pairs and 60 stimuli. The model is linear in the node weights: per
   row, feature k is Σ_b φ_k(f_b)·Q_b with φ_k the interpolation's hat.
3. Grouped cross-validation over views (scene × estimator × gaze): for each
   of the 12 views, fit on the other 11 views and all stimuli, predict the
   held-out view. Rows that are a reference against itself (JOD 10 by
   construction on both sides) are left out of every agreement figure.

Plain Python (no numpy on the build machine): coordinate descent with a
golden-section line search per weight, γ on a grid and then refined.
"""
import argparse
import csv
import math
import os
import statistics
import subprocess
import sys

BETAS = [0.5, 0.75, 1.0, 1.52134, 2.0, 3.0, 4.0]
BANDS = 7
NODES = 8  # w at 0.25 · 2^k cpd


def pairs(oracle):
    rows = []
    with open(os.path.join(oracle, "ao", "pairs.csv")) as f:
        for r in csv.DictReader(f):
            rows.append(dict(test=os.path.join(oracle, "ao", r["test"]),
                             reference=os.path.join(oracle, "ao", r["reference"]),
                             gaze=f'{r["gaze_x"]},{r["gaze_y"]}', jod=float(r["fvvdp_jod"]),
                             view=f'{r["scene"]}/{r["estimator"]}/{r["gaze_x"]},{r["gaze_y"]}',
                             method=r["method"], self=r["test"] == r["reference"]))
    with open(os.path.join(oracle, "stimuli", "stimuli.csv")) as f:
        for r in csv.DictReader(f):
            rows.append(dict(test=os.path.join(oracle, "stimuli", r["file"]),
                             reference=os.path.join(oracle, "stimuli", "grey.png"),
                             gaze="320,180", jod=float(r["jod"]), view="stimuli",
                             method=r["file"], self=False, kind=r["kind"],
                             contrast=float(r["contrast"])))
    return rows


def band_stats(fovea, rows, path, extra=()):
    """Fills r["stats"] from the cache at `path`, computing what is missing:
    one `fovea compare --band-stats` per reference and gaze, the tests
    handed over with --also (the reference and viewer are made once)."""
    cached = {}
    if os.path.exists(path):
        with open(path, newline="") as f:
            for r in csv.reader(f):
                cached[(r[0], r[1], r[2])] = [float(v) for v in r[3:]]
    missing = {}
    for r in rows:
        key = (r["test"], r["reference"], r["gaze"])
        if key not in cached:
            missing.setdefault((r["reference"], r["gaze"]), []).append(r["test"])
    with open(path, "a", newline="") as out:
        writer = csv.writer(out)
        for (reference, gaze), tests in missing.items():
            print(f"  {len(tests)} against {os.path.basename(reference)} at {gaze}",
                  file=sys.stderr)
            command = [fovea, "compare", tests[0], reference, "--gaze", gaze, "--band-stats",
                       *extra]
            if len(tests) > 1:
                command += ["--also", *tests[1:]]
            lines = subprocess.run(command, check=True, capture_output=True,
                                   text=True).stdout.splitlines()
            assert len(lines) == len(tests), lines
            for test, line in zip(tests, lines):
                fields = line.split(",")
                assert fields[0] == test and len(fields) == 1 + BANDS + len(BETAS) * BANDS, line
                values = [float(v) for v in fields[1:]]
                cached[(test, reference, gaze)] = values
                writer.writerow([test, reference, gaze] + [repr(v) for v in values])
                out.flush()
    for r in rows:
        r["stats"] = cached[(r["test"], r["reference"], r["gaze"])]


def q_of(r, beta_index):
    s = r["stats"][BANDS:]
    return s[beta_index * BANDS:(beta_index + 1) * BANDS]


def cpd_of(r):
    return r["stats"][:BANDS]


def hats(cpd):
    """φ_k(f) of JodSettings::weight: linear in log2(f / 0.25), clamped."""
    t = min(max(math.log2(cpd / 0.25), 0.0), NODES - 1.0)
    i = min(int(t), NODES - 2)
    phi = [0.0] * NODES
    phi[i] += 1.0 - (t - i)
    phi[i + 1] += t - i
    return phi


def add_features(rows):
    for r in rows:
        r["X"] = []
        for bi in range(len(BETAS)):
            x = [0.0] * NODES
            for f, q in zip(cpd_of(r), q_of(r, bi)):
                for k, h in enumerate(hats(f)):
                    x[k] += h * q
            r["X"].append(x)


def predict(q, w, gamma):
    total = sum(wi * qi for wi, qi in zip(w, q))
    return 10.0 if total <= 0.0 else 10.0 - total ** gamma


def sse(rows, bi, w, gamma):
    return sum((predict(r["X"][bi], w, gamma) - r["jod"]) ** 2 for r in rows)


def golden(f, lo, hi, iterations=40):
    g = (math.sqrt(5.0) - 1.0) / 2.0
    a, b = lo, hi
    c, d = b - g * (b - a), a + g * (b - a)
    fc, fd = f(c), f(d)
    for _ in range(iterations):
        if fc < fd:
            b, d, fd = d, c, fc
            c = b - g * (b - a)
            fc = f(c)
        else:
            a, c, fc = c, d, fd
            d = a + g * (b - a)
            fd = f(d)
    return (a + b) / 2.0


def fit_weights(rows, bi, gamma, w=None, sweeps=12):
    # Start: one common weight, the one that fits best.
    if w is None:
        def common(log_s):
            return sse(rows, bi, [math.exp(log_s)] * NODES, gamma)
        w = [math.exp(golden(common, -25.0, 10.0))] * NODES
    used = [any(r["X"][bi][k] > 0.0 for r in rows) for k in range(NODES)]
    for _ in range(sweeps):
        for b in [k for k in range(NODES) if used[k]]:
            top = max(w[b] * 4.0, max(w) * 4.0, 1e-12)

            def f(x, b=b):
                trial = list(w)
                trial[b] = x
                return sse(rows, bi, trial, gamma)
            w[b] = golden(f, 0.0, top, 30)
    # A node no row reaches keeps its nearest reached neighbour's weight
    # (constant extrapolation), not an arbitrary one.
    for k in range(NODES):
        if not used[k]:
            near = min((j for j in range(NODES) if used[j]), key=lambda j: abs(j - k))
            w[k] = w[near]
    return w


def fit(rows, bi):
    best = None
    for gamma in [0.3, 0.45, 0.6, 0.75, 0.9, 1.1]:
        w = fit_weights(rows, bi, gamma, sweeps=4)
        e = sse(rows, bi, w, gamma)
        if best is None or e < best[0]:
            best = (e, gamma, w)
    _, gamma, w = best
    gamma = golden(lambda g: sse(rows, bi, fit_weights(rows, bi, g, list(w), 3), g),
                   max(0.1, gamma - 0.15), gamma + 0.15, 12)
    w = fit_weights(rows, bi, gamma, list(w))
    return gamma, w


def agreement(rows, bi, gamma, w):
    """Per view: mean |ΔJOD|, the oracle's SD, and the within-view method
    differences (all method pairs with an oracle difference ≤ 0.10: mean |Δ|;
    pairs the oracle separates by ≥ 0.03: sign agreement)."""
    rows = [r for r in rows if not r["self"]]
    pred = [predict(r["X"][bi], w, gamma) for r in rows]
    err = [abs(p - r["jod"]) for p, r in zip(pred, rows)]
    small, signs = [], []
    for i in range(len(rows)):
        for j in range(i + 1, len(rows)):
            do = rows[i]["jod"] - rows[j]["jod"]
            dp = pred[i] - pred[j]
            if abs(do) <= 0.10:
                small.append(abs(dp - do))
            if abs(do) >= 0.03:
                signs.append((dp > 0) == (do > 0))
    sd = statistics.pstdev([r["jod"] for r in rows]) if len(rows) > 1 else 0.0
    return dict(n=len(rows), mae=sum(err) / len(err), sd=sd, max=max(err),
                diff=sum(small) / len(small) if small else float("nan"), ndiff=len(small),
                sign=sum(signs) / len(signs) if signs else float("nan"), nsign=len(signs))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fovea", required=True)
    ap.add_argument("--oracle", required=True)
    ap.add_argument("--stats", required=True, help="cache of the per-band pools (CSV)")
    ap.add_argument("--beta", type=float, help="only this spatial exponent of the grid")
    a = ap.parse_args()
    rows = pairs(a.oracle)
    band_stats(a.fovea, rows, a.stats)
    add_features(rows)
    views = sorted({r["view"] for r in rows if r["view"] != "stimuli"})
    stimuli = [r for r in rows if r["view"] == "stimuli"]
    betas = [i for i, b in enumerate(BETAS) if a.beta is None or abs(b - a.beta) < 1e-4]

    print("# fit on all 198 rows, per spatial exponent beta")
    fits = {}
    for bi in betas:
        gamma, w = fit(rows, bi)
        fits[bi] = (gamma, w)
        ag = agreement([r for r in rows if r["view"] != "stimuli"], bi, gamma, w)
        st = agreement(stimuli, bi, gamma, w)
        print(f"beta {BETAS[bi]:.5g}: gamma {gamma:.4f} w " + " ".join(f"{x:.4g}" for x in w) +
              f" | pairs mean|d| {ag['mae']:.4f} | stimuli mean|d| {st['mae']:.4f}"
              f" max {st['max']:.4f}")
    bi = min(fits, key=lambda i: sse(rows, i, fits[i][1], fits[i][0]))
    gamma, w = fits[bi]
    print(f"\n# chosen beta {BETAS[bi]:.5g} (least squares on all rows)")
    print(f"gamma = {gamma:.6g}")
    print("w = {" + ", ".join(f"{x:.6g}" for x in w) + "}")

    print("\n# grouped cross-validation: each view held out, fitted on the 11 others + stimuli")
    print("targets (issue 27): held-out mean |dJOD| <= 0.05 and <= 0.3 SD; method differences"
          " within 0.10 JOD agree to a mean |d| <= 0.015; sign agreement >= 0.85 where the"
          " oracle separates methods by >= 0.03")
    print("| held-out view | n | fit mean abs dJOD | held-out mean abs dJOD | SD | held-out / SD |"
          " method diffs <= 0.10: mean abs d (n) | sign agreement >= 0.03 (n) |")
    print("|---|---|---|---|---|---|---|---|")
    totals = []
    for v in views:
        in_sample = agreement([r for r in rows if r["view"] == v], bi, gamma, w)
        train = [r for r in rows if r["view"] != v]
        g, wv = fit(train, bi)
        ag = agreement([r for r in rows if r["view"] == v], bi, g, wv)
        totals.append(ag)
        ratio = ag["mae"] / ag["sd"] if ag["sd"] > 0 else float("nan")
        print(f"| {v} | {ag['n']} | {in_sample['mae']:.4f} | {ag['mae']:.4f} | {ag['sd']:.4f} |"
              f" {ratio:.2f} | {ag['diff']:.4f} ({ag['ndiff']}) | {ag['sign']:.2f} ({ag['nsign']}) |")

    def mean_of(key):
        values = [t[key] for t in totals if not math.isnan(t[key])]
        return statistics.mean(values)
    print(f"| mean of views | | | {mean_of('mae'):.4f} | {mean_of('sd'):.4f} | | "
          f"{mean_of('diff'):.4f} | {mean_of('sign'):.2f} |")
    pooled_diffs = sum(t["diff"] * t["ndiff"] for t in totals if t["ndiff"]) / sum(
        t["ndiff"] for t in totals)
    pooled_signs = sum(t["sign"] * t["nsign"] for t in totals if t["nsign"]) / sum(
        t["nsign"] for t in totals)
    print(f"over all method pairs of all views: mean |d| {pooled_diffs:.4f}, sign agreement"
          f" {pooled_signs:.3f}")

    g, wv = fit([r for r in rows if r["view"] != "stimuli"], bi)
    held = agreement(stimuli, bi, g, wv)
    outside = sum(abs(predict(r["X"][bi], wv, g) - r["jod"]) > 0.05 for r in stimuli)
    print(f"\nstimuli held out (fitted on the 138 pairs alone): mean |d| {held['mae']:.4f},"
          f" max {held['max']:.4f}, {len(stimuli) - outside} of {len(stimuli)} within 0.05")

    print("\n# stimuli (fitted on all rows; in-sample)")
    off = 0
    for r in stimuli:
        p = predict(r["X"][bi], w, gamma)
        bad = abs(p - r["jod"]) > 0.05
        off += bad
        if bad or r["contrast"] == 0.005:
            print(f"  {os.path.basename(r['test'])}: oracle {r['jod']:.4f} fovea {p:.4f}"
                  + ("  OUTSIDE 0.05" if bad else ""))
    gabor05 = [r for r in stimuli if r["kind"] == "gabor" and r["contrast"] == 0.005]
    exact = sum(predict(r["X"][bi], w, gamma) == 10.0 for r in gabor05)
    print(f"stimuli within 0.05 JOD: {len(stimuli) - off} of {len(stimuli)};"
          f" 0.5 % Gabor patches exactly 10: {exact} of {len(gabor05)}")


if __name__ == "__main__":
    main()
