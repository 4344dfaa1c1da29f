#!/usr/bin/python3
"""Plots for `fovea bench` (docs/bench.md): reads DIR/results.json and the AO
images in DIR/images, writes DIR/plots/:

  error_vs_time_<config>.png  error against AO-pass time, one curve per method
                              and estimator (full-frame n = 2..64, gaze-dependent
                              s = 1, 1.5, 2, and s = 1 at Nmax = 8..32; for the
                              hemisphere SSAO and GTAO), one panel per error
                              measure (RMSE, bias, SSIM, JND)
  crops_<config>.png          AO at the fovea and in the periphery, per method
                              and reference, beside the region of interest

and DIR/summary.md: first each view's estimators at full budget and gaze
(full-32 and gaze-s1 of each estimator against ray-traced AO and the
screen-space ground truth), then, per estimator, the verdicts on the JND
against 512-sample SSAO (equal time: does gaze-dependent s = 1 beat the same
estimator's full-frame AO at its AO time; equal quality: the cheapest counts
with p99 JND <= 1 and their AO-time ratio), then the README's table: full-32
and gaze-dependent s = 1 per configuration and estimator, and the full-frame
error at the gaze-dependent AO time.

Rows carry an `estimator` (hemisphere or gtao; rows without one, from a
bench before GTAO, are hemisphere). Every comparison between methods is
made within one estimator: the functions below that take a configuration's
rows take the rows of one estimator (of_estimator).

Run with Debian's matplotlib: /usr/bin/python3 tools/plot_bench.py DIR
"""
import json
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")  # headless: no display here
    import matplotlib.image as mpimg
    import matplotlib.pyplot as plt
except ImportError:  # the summary's functions need none: its unit test imports them alone
    matplotlib = None

# (table in a row, reference, measure, panel title); "jnd" rows come from a
# bench with the perceptual columns, older results.json files lack them.
MEASURES = [
    ("errors", "full32", "rmse", "RMSE vs full-32 SSAO"),
    ("errors", "ssao512", "rmse", "RMSE vs 512-sample SSAO"),
    ("errors", "raytraced", "rmse", "RMSE vs ray-traced AO"),
    ("errors", "raytraced", "bias", "mean bias vs ray-traced AO (method - reference)"),
    ("errors", "heightfield", "rmse", "RMSE vs screen-space ground truth (height field)"),
    ("errors", "raytraced", "visible_rmse", "visible RMSE vs ray-traced"),
    ("errors", "full32", "visible_rmse", "visible RMSE vs full-32"),
    ("errors", "raytraced", "ssim", "SSIM vs ray-traced (higher is better)"),
    ("jnd", "ssao512", "p99", "JND p99 vs 512-sample SSAO (lit frame)"),
    ("jnd", "ssao512", "above1", "share of pixels above 1 JND vs 512-sample SSAO"),
]


ESTIMATORS = ("hemisphere", "gtao")


def estimator_of(row):
    """A row's AO estimator; rows from before GTAO are the hemisphere's."""
    return row.get("estimator", "hemisphere")


def of_estimator(rows, estimator):
    return [r for r in rows if estimator_of(r) == estimator]


def estimators_in(rows):
    """The estimators of `rows`, hemisphere first."""
    present = {estimator_of(r) for r in rows}
    return [e for e in ESTIMATORS if e in present] + sorted(present - set(ESTIMATORS))


def label_of(method, estimator):
    """`full-32` / `gaze-s1` as bench_results.cpp's methodLabel writes them
    for `estimator`: the hemisphere's unprefixed, the others prefixed."""
    return method if estimator == "hemisphere" else f"{estimator}-{method}"


def measure(row, table, ref, name):
    """One measure of a row, None where the row lacks it (or it is null)."""
    return row.get(table, {}).get(ref, {}).get(name)


def curves(rows):
    """The methods' curves of one configuration, per estimator: full-frame
    over n, gaze-dependent (Nmax 32) over s, and gaze-dependent at s = 1
    over Nmax (the Nmax-32 row included, where the two curves meet)."""
    out = []
    for estimator in estimators_in(rows):
        mine = of_estimator(rows, estimator)
        full = [r for r in mine if r["method"] == "full"]
        scales = [r for r in mine if r["method"] == "gaze" and r["samples"] == 32]
        budgets = [r for r in mine if r["method"] == "gaze" and r["scale"] == 1]
        name, gd = ("SSAO", "GD-SSAO") if estimator == "hemisphere" else \
            (estimator.upper(), f"gaze {estimator.upper()}")
        # Solid lines for the paper's estimator, dotted for the others.
        styles = ("o-", "s-", "^--") if estimator == "hemisphere" else ("o:", "s:", "^:")
        out += [
            (f"full-frame {name} (n)", styles[0], full, lambda r: str(r["samples"])),
            (f"{gd} Nmax 32 (s)", styles[1], scales, lambda r: f"s={r['scale']:g}"),
            (f"{gd} s=1, Nmax 8..32", styles[2], budgets, lambda r: f"N={r['samples']}"),
        ]
        # Beyond the paper (either estimator): full-frame at half resolution
        # over n, and the multi-rate mode over s and, at s = 1, over Nmax.
        half = [r for r in mine if r["method"] == "half"]
        multi_scales = [r for r in mine if r["method"] == "multirate" and r["samples"] == 32]
        multi_budgets = [r for r in mine if r["method"] == "multirate" and r["scale"] == 1]
        if half:
            out.append(("half-resolution SSAO (n)", "D-.", half, lambda r: str(r["samples"])))
        if multi_scales:
            out.append(("multi-rate Nmax 32 (s)", "P-", multi_scales,
                        lambda r: f"s={r['scale']:g}"))
        if len(multi_budgets) > 1:
            out.append(("multi-rate s=1, Nmax 8..32", "X--", multi_budgets,
                        lambda r: f"N={r['samples']}"))
        # With temporal accumulation (cap 32): uniform over n, and the gaze
        # modes at s = 1 (one point each).
        for method, name, style in (("full-temporal", "full-frame + temporal (n)", "v:"),
                                    ("half-temporal", "half-resolution + temporal (n)", "<:")):
            curve = [r for r in mine if r["method"] == method]
            if curve:
                out.append((name, style, curve, lambda r: str(r["samples"])))
        for method, name, style in (("gaze-temporal", "GD-SSAO + temporal s=1", "*"),
                                    ("multirate-temporal", "multi-rate + temporal s=1", "h")):
            point = [r for r in mine if r["method"] == method]
            if point:
                out.append((name, style, point, lambda r: ""))
    return out


def commit(tmp, path):
    """Moves a finished temporary over `path` durably, as core::commitAtomicFile
    does: the data is synced before the rename, the folder after it."""
    with open(tmp, "rb+") as f:
        os.fsync(f.fileno())
    os.replace(tmp, path)
    folder = os.open(os.path.dirname(os.path.abspath(path)), os.O_RDONLY)
    try:
        os.fsync(folder)
    finally:
        os.close(folder)


def save(fig, path):
    """Written whole or not at all: a temporary beside the target, renamed."""
    tmp = path + ".tmp"
    fig.savefig(tmp, dpi=90, format="png")
    commit(tmp, path)
    plt.close(fig)


def config_key(row):
    return (row["scene"], row["camera"], row["width"], row["height"], row["gaze"])


def config_tag(key):
    scene, camera, width, height, gaze = key
    return f"{scene}_cam{camera}_{width}x{height}_{gaze}"


def plot_errors(key, rows, out_dir):
    fig, axes = plt.subplots(2, 5, figsize=(25, 8))
    for ax, (table, ref, name, title) in zip(axes.flat, MEASURES):
        for label, style, chosen, text in curves(rows):
            points = sorted(((r["ao_ms"], measure(r, table, ref, name), r) for r in chosen
                             if measure(r, table, ref, name) is not None), key=lambda p: p[0])
            if not points:
                continue
            ax.plot([p[0] for p in points], [p[1] for p in points], style, label=label)
            for x, y, r in points:
                ax.annotate(text(r), (x, y), textcoords="offset points", xytext=(4, 4),
                            fontsize=7)
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("AO pass + blur, median ms")
        ax.grid(True, alpha=0.3)
    axes.flat[0].legend(fontsize=8)
    timing = rows[0]["timing"]
    fig.suptitle(f"{config_tag(key)}: error against AO time ({timing})", fontsize=11)
    fig.tight_layout()
    path = os.path.join(out_dir, f"error_vs_time_{config_tag(key)}.png")
    save(fig, path)
    return path


def plot_crops(key, rows, image_dir, out_dir):
    scene, camera, width, height, gaze = key
    tag = config_tag(key)
    view_tag = f"{scene}_cam{camera}_{width}x{height}"
    gx, gy = rows[0]["gaze_px"]
    # The periphery crop: the corner farthest from the gaze.
    px = width * (0.1 if gx > width / 2 else 0.9)
    py = height * (0.1 if gy > height / 2 else 0.9)
    half = max(8, height // 10)
    sources = [
        ("full-32", f"{view_tag}_full-32.png"),  # full-frame AO: one per view
        ("GD-SSAO s=1", f"{tag}_gaze-s1.png"),
        ("full-8", f"{view_tag}_full-8.png"),
        ("GTAO full-32", f"{view_tag}_gtao-full-32.png"),  # where the bench ran GTAO
        ("GTAO gaze s=1", f"{tag}_gtao-gaze-s1.png"),
        ("SSAO 512", f"{view_tag}_ssao512.png"),
        ("ray-traced", f"{view_tag}_raytraced.png"),
    ]
    sources = [(n, os.path.join(image_dir, f)) for n, f in sources
               if os.path.exists(os.path.join(image_dir, f))]
    roi = os.path.join(image_dir, f"{tag}_roi.png")
    fig, axes = plt.subplots(2, len(sources) + 1, figsize=(3 * (len(sources) + 1), 6.4))

    def corner(cx, cy):
        return (int(min(max(cx - half, 0), width - 2 * half)),
                int(min(max(cy - half, 0), height - 2 * half)))

    places = ((gx, gy, "fovea"), (px, py, "periphery"))
    for col, (name, path) in enumerate(sources):
        img = mpimg.imread(path)
        for row, (cx, cy, where) in enumerate(places):
            ax = axes[row][col]
            x0, y0 = corner(cx, cy)
            ax.imshow(img[y0:y0 + 2 * half, x0:x0 + 2 * half], cmap="gray", vmin=0, vmax=1,
                      interpolation="nearest")
            if row == 0:
                ax.plot([gx - x0], [gy - y0], "r+")
            ax.set_title(f"{name}, {where}", fontsize=8)
            # A frame but no ticks: open (white) AO must still show its crop.
            ax.set_xticks([])
            ax.set_yticks([])
    if os.path.exists(roi):
        axes[0][-1].imshow(mpimg.imread(roi), cmap="gray", vmin=0, vmax=1)
        axes[0][-1].plot([gx], [gy], "r+")
        for cx, cy, _ in places:
            x0, y0 = corner(cx, cy)
            axes[0][-1].add_patch(plt.Rectangle((x0, y0), 2 * half, 2 * half, fill=False,
                                                edgecolor="tab:orange", linewidth=1))
        axes[0][-1].set_title("N(E)/Nmax (s=1), gaze +, crops", fontsize=8)
    axes[0][-1].axis("off")
    axes[1][-1].axis("off")
    fig.suptitle(f"{tag}: AO crops ({2 * half}x{2 * half} px)", fontsize=10)
    fig.tight_layout()
    path = os.path.join(out_dir, f"crops_{tag}.png")
    save(fig, path)
    return path


def full_rows(rows):
    return sorted((r for r in rows if r["method"] == "full"), key=lambda r: r["samples"])


def time_fit(rows):
    """Full-frame SSAO's AO time as a + b·n, least squares over the
    full-frame rows: single medians are noisy on a shared machine, and
    llvmpipe's cost is close to linear in shader work. None where it cannot
    be fitted (fewer than two rows, or time not growing with n)."""
    full = full_rows(rows)
    if len(full) < 2:
        return None
    ns = [r["samples"] for r in full]
    ts = [r["ao_ms"] for r in full]
    mean_n, mean_t = sum(ns) / len(ns), sum(ts) / len(ts)
    slope = sum((n - mean_n) * (t - mean_t) for n, t in zip(ns, ts)) / \
        sum((n - mean_n) ** 2 for n in ns)
    if slope <= 0:
        return None
    return mean_t - slope * mean_n, slope


def full_at(rows, n, value):
    """value(row) of full-frame SSAO at n samples, interpolated linearly
    between the measured counts around n; None outside them."""
    full = full_rows(rows)
    for a, b in zip(full, full[1:]):
        if a["samples"] <= n <= b["samples"]:
            t = (n - a["samples"]) / (b["samples"] - a["samples"])
            va, vb = value(a), value(b)
            return None if va is None or vb is None else va + t * (vb - va)
    return None


def equal_time_n(rows, time_ms):
    """The n at which the fitted full-frame AO time equals `time_ms`."""
    fit = time_fit(rows)
    return None if fit is None else (time_ms - fit[0]) / fit[1]


def equal_time_error(rows, time_ms, ref):
    """Full-frame SSAO's RMSE against `ref` at the same AO time as `time_ms`:
    the fit gives the equal-time n, and the error is interpolated between the
    measured counts around it (None outside them)."""
    n_equal = equal_time_n(rows, time_ms)
    if n_equal is None:
        return None, None
    return n_equal, full_at(rows, n_equal, lambda r: r["errors"][ref]["rmse"])


def error_at_samples(rows, n, ref):
    """Full-frame SSAO's RMSE against `ref` at n samples, interpolated between
    the measured counts: the equal-work comparison (no timing noise)."""
    return full_at(rows, n, lambda r: r["errors"][ref]["rmse"])


# The JND verdicts (docs/metrics.md, "What the viewer sees") are taken
# against 512-sample SSAO: against it a method's JND is its sampling error
# alone, which is what foveation trades. Peli's k: the default (row["jnd"])
# and the paper's two ends (row["jnd_k"]).
JND_REF = "ssao512"
JND_KS = [(None, "k = 0.0435"), ("0.03", "k = 0.030"), ("0.057", "k = 0.057")]
GD_NMAX = (8, 12, 16, 24, 32)  # GD-SSAO's counts at s = 1 (`gaze-s1-n8` … `gaze-s1`)


def has_jnd(rows):
    return bool(rows) and all("jnd" in r for r in rows)


def jnd_of(row, k=None):
    """{p99, above1, pooled, …} of `row` against JND_REF at Peli's k (None:
    the default); None where the row lacks it."""
    try:
        return row["jnd"][JND_REF] if k is None else row["jnd_k"][JND_REF][k]
    except KeyError:
        return None


def gd_s1(rows, nmax=32):
    """GD-SSAO's row at s = 1 and Nmax `nmax` of one configuration, or None."""
    return next((r for r in rows if r["method"] == "gaze" and r["scale"] == 1
                 and r["samples"] == nmax), None)


def equal_time_jnd(rows, k=None):
    """Equal time on the JND, one configuration: full-frame SSAO at the n
    whose fitted AO time is GD-SSAO s = 1's (Nmax 32), its JND figures
    interpolated in n, against GD-SSAO's own. `wins` is True where GD-SSAO
    has both fewer pixels above 1 JND and a lower pooled JND, None where the
    equal-time n lies outside the measured counts (no verdict)."""
    gd = gd_s1(rows)
    if gd is None or jnd_of(gd, k) is None:
        return None
    n = equal_time_n(rows, gd["ao_ms"])
    own = {m: jnd_of(gd, k)[m] for m in ("above1", "pooled", "p99")}
    full = {m: None if n is None else
            full_at(rows, n, lambda r, m=m: (jnd_of(r, k) or {}).get(m))
            for m in own}
    wins = None
    if full["above1"] is not None and full["pooled"] is not None:
        wins = own["above1"] < full["above1"] and own["pooled"] < full["pooled"]
    return {"n": n, "gd_ms": gd["ao_ms"], "full": full, "gd": own, "wins": wins}


def cheapest_uniform(rows):
    """Equal quality, full-frame SSAO of one configuration: the smallest
    measured n with p99 JND ≤ 1 and its measured AO time; and the n where
    p99, interpolated linearly in n, first reaches 1, with its AO time from
    the fit. Each (n, ms), or None where no measured count reaches it."""
    full = full_rows(rows)
    fit = time_fit(rows)
    previous = None
    for r in full:
        p99 = jnd_of(r)["p99"]
        if p99 <= 1:
            n = r["samples"]
            if previous is not None:  # the crossing between previous and r
                pa, na = jnd_of(previous)["p99"], previous["samples"]
                n = na + (pa - 1) / (pa - p99) * (r["samples"] - na)
            ms = None if fit is None else fit[0] + fit[1] * n
            return (r["samples"], r["ao_ms"]), (n, ms)
        previous = r
    return None, None


def cheapest_gd(rows):
    """Equal quality, GD-SSAO at s = 1: the smallest Nmax of GD_NMAX with
    p99 JND ≤ 1 and its measured AO time, or None."""
    for nmax in GD_NMAX:
        r = gd_s1(rows, nmax)
        if r is not None and jnd_of(r)["p99"] <= 1:
            return nmax, r["ao_ms"]
    return None


def gaze_group(gaze):
    return "corners" if gaze.startswith("corner-") else gaze


def paper_ratio(scene):
    return "1.56" if "dragon" in scene else "1.59"


def equal_quality(groups):
    """Equal quality per scene, resolution and gaze (the cameras and the four
    corners pooled): each count is the largest of its configurations', so
    the error is invisible in all of them, and its AO time the mean over
    them. Returns {(scene, w, h, gaze): {configs, measured, interpolated,
    gd, ratio_measured, ratio_interpolated}}; a count is None ("none") where
    some configuration never reaches p99 ≤ 1."""
    pooled = {}
    for (scene, _, width, height, gaze), rows in groups.items():
        pooled.setdefault((scene, width, height, gaze_group(gaze)), []).append(rows)
    out = {}
    for key, configs in pooled.items():
        found = [(cheapest_uniform(rows), cheapest_gd(rows)) for rows in configs]
        measured = interpolated = gd = None
        if all(u[0] is not None for u, _ in found):
            n = max(u[0][0] for u, _ in found)
            ms = [next(r["ao_ms"] for r in full_rows(rows) if r["samples"] == n)
                  for rows in configs]
            measured = (n, sum(ms) / len(ms))
            n = max(u[1][0] for u, _ in found)
            fits = [time_fit(rows) for rows in configs]
            if all(f is not None for f in fits):
                interpolated = (n, sum(f[0] + f[1] * n for f in fits) / len(fits))
        if all(g is not None for _, g in found):
            nmax = max(g[0] for _, g in found)
            at = [gd_s1(rows, nmax) for rows in configs]
            if all(r is not None for r in at):
                gd = (nmax, sum(r["ao_ms"] for r in at) / len(at))

        def ratio(uniform):
            if uniform is None or uniform[1] is None or gd is None:
                return None
            return uniform[1] / gd[1]
        out[key] = {"configs": len(configs), "measured": measured, "interpolated": interpolated,
                    "gd": gd, "ratio_measured": ratio(measured),
                    "ratio_interpolated": ratio(interpolated)}
    return out


JND_NOTE = ("no JND figures in results.json (a bench from before the JND metric): the "
            "equal-time and equal-quality verdicts on the JND are skipped")


def verdict_sections(groups):
    """summary.md's verdicts: equal time and equal quality on the JND, for
    each estimator against its own full-frame rows (the hemisphere's first,
    as before GTAO; the others' sections name their estimator)."""
    if not all(has_jnd(rows) for rows in groups.values()):
        return ["## Verdicts on the JND", "", f"Skipped: {JND_NOTE}.", ""]
    lines = []
    for estimator in estimators_in([r for rows in groups.values() for r in rows]):
        mine = {key: of_estimator(rows, estimator) for key, rows in groups.items()}
        lines += estimator_verdicts({key: rows for key, rows in mine.items() if rows}, estimator)
    return lines


def estimator_verdicts(groups, estimator):
    """The verdicts of one estimator: `groups` holds its rows only."""
    paper = estimator == "hemisphere"
    gd = "GD-SSAO" if paper else f"gaze {estimator.upper()}"
    suffix = "" if paper else f", {estimator} estimator"
    lines = [
        f"## Equal time, on the JND (against 512-sample SSAO{suffix})",
        "",
    ]
    if not paper:
        lines += [f"As for the hemisphere estimator, with full-frame {estimator.upper()} against "
                  f"{gd} s = 1 (Nmax 32): the equal-time n is on full-frame "
                  f"{estimator.upper()}'s own fitted AO time.", ""]
    else:
        lines += [
            "Per configuration: full-frame SSAO at the n whose AO time (fitted as linear in n "
            "over the full-frame rows) equals GD-SSAO s = 1's (Nmax 32), its JND figures "
            "interpolated linearly in n between the measured counts around it, against GD-SSAO's "
            "own. GD-SSAO *wins* where it has both fewer pixels above 1 JND and a lower pooled "
            "JND; no verdict (–) where the equal-time n lies outside the measured 2–64. Peli's k: "
            "the default 0.0435 and the paper's ends 0.030 and 0.057.",
            "",
        ]
    verdicts = {key: [equal_time_jnd(rows, k) for k, _ in JND_KS] for key, rows in groups.items()}
    counts = []
    for i, (_, name) in enumerate(JND_KS):
        decided = [v[i]["wins"] for v in verdicts.values() if v[i] and v[i]["wins"] is not None]
        counts.append(f"{sum(decided)} of {len(decided)}" + (" configurations" if i == 0 else "")
                      + f" at {name}")
    undecided = len(groups) - sum(1 for v in verdicts.values() if v[0] and v[0]["wins"] is not None)
    lines.append(f"**{gd} wins on both in {', '.join(counts)}**"
                 + (f" ({undecided} of {len(groups)} configurations without a verdict at "
                    "k = 0.0435)." if undecided else "."))
    lines += ["", f"| scene (cam) | res | gaze | {gd} AO ms | equal-time n | "
              "above 1 JND: full / GD | pooled JND: full / GD | p99 JND: full / GD | "
              "GD wins (k = 0.0435) | k = 0.030 | k = 0.057 |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]

    def word(v):
        return "–" if v is None or v["wins"] is None else ("yes" if v["wins"] else "no")
    for (scene, camera, width, height, gaze), v in verdicts.items():
        d = v[0]
        if d is None:
            continue
        pair = {m: f"{fmt(d['full'][m])} / {fmt(d['gd'][m])}" for m in ("above1", "pooled", "p99")}
        lines.append(f"| {scene} (cam {camera}) | {width}x{height} | {gaze} | {fmt(d['gd_ms'])} | "
                     f"{fmt(d['n'])} | {pair['above1']} | {pair['pooled']} | {pair['p99']} | "
                     f"{word(v[0])} | {word(v[1])} | {word(v[2])} |")
    lines += [
        "",
        "## Equal quality: the cheapest count with p99 JND ≤ 1 "
        f"(against 512-sample SSAO, k = 0.0435{suffix})",
        "",
    ]
    if not paper:
        lines += [f"As for the hemisphere estimator, with full-frame {estimator.upper()} and "
                  f"{gd} s = 1; the paper's ratios are SSAO's (–).", ""]
    else:
        lines += [
            "Per scene, resolution and gaze: each count is the largest over the scene's cameras "
            "(and the four corners for `corners`), so the error is invisible in all of them; AO "
            "times are means over them. Full-frame SSAO: *measured* is the smallest measured n "
            "with p99 ≤ 1 at its measured median AO time; *interpolated* the n where p99, "
            "interpolated linearly in n, reaches 1, at the AO time of the linear fit (the better "
            "estimate). The table shows both. GD-SSAO: s = 1, the smallest Nmax of 8, 12, 16, 24, "
            "32 with p99 ≤ 1, at its measured AO time. The ratio (uniform AO time / GD-SSAO's) is "
            "what foveation saves at invisible error; the paper's 1.59× (Sibenik) and 1.56× "
            "(dragon) are frame-rate ratios on a GPU at Nmax 32. none: no measured count reaches "
            "p99 ≤ 1.",
            "",
        ]
    lines += [
        "| scene | res | gaze | configs | uniform n: measured | uniform n: interpolated | "
        f"{gd} Nmax | AO ratio at measured n | AO ratio at interpolated n | paper |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]

    def count(c):
        return "none" if c is None else fmt(c[0])
    for (scene, width, height, gaze), q in equal_quality(groups).items():
        lines.append(f"| {scene} | {width}x{height} | {gaze} | {q['configs']} | "
                     f"{count(q['measured'])} | {count(q['interpolated'])} | {count(q['gd'])} | "
                     f"{fmt(q['ratio_measured'])} | {fmt(q['ratio_interpolated'])} | "
                     f"{paper_ratio(scene) + '×' if paper else '–'} |")
    return lines + [""]


def raw_white_spot(root):
    """The raw white-spot error by (scene, camera, w, h, gaze, label), from
    results.csv (older results.json files lack it)."""
    import csv
    table = {}
    path = os.path.join(root, "results.csv")
    if os.path.exists(path):
        with open(path, encoding="utf-8") as f:
            for r in csv.DictReader(f):
                key = (r["scene"], int(r["camera"]), int(r["width"]), int(r["height"]),
                       r["gaze"], r["label"])
                table[key] = float(r["whitespot_raw_rmse_vs_full32"])
    return table


def fmt(value, digits=3):
    return "–" if value is None else f"{value:.{digits}g}"


def summary_columns(key, rows, r, raw):
    """The README table's measures of one row (full-32 or GD-SSAO s=1) of
    one configuration, as numbers (None where not defined)."""
    e = r["errors"]
    gaze = r["method"] == "gaze"
    n_equal, same_time = equal_time_error(rows, r["ao_ms"], "ssao512") if gaze else (None, None)
    return {
        "mean_n": r["mean_samples"], "ao_ratio": r["ao_ratio"], "frame_ratio": r["frame_ratio"],
        "cpu_ratio": r.get("frame_cpu_ratio"), "raw_foveal": raw.get(key + (r["label"],)),
        "foveal": e["full32"]["whitespot_rmse"], "visible": e["full32"]["visible_rmse"],
        "raytraced": e["raytraced"]["rmse"], "ssao512": e["ssao512"]["rmse"],
        "same_work": error_at_samples(rows, r["mean_samples"], "ssao512") if gaze else None,
        "n_equal": n_equal, "same_time": same_time,
    }


SUMMARY_HEADER = (
    "| {what} | method | mean N | AO ratio | frame ratio | frame CPU ratio | "
    "foveal err vs full-32 (raw / blurred) | visible err vs full-32 | err vs ray-traced | "
    "err vs SSAO-512 | full-frame at n = mean N: err vs SSAO-512 | "
    "full-frame at equal AO time: n, err vs SSAO-512 |")


def summary_line(first, method, c):
    return (f"| {first} | {method} | {c['mean_n']:.2f} | {c['ao_ratio']:.2f} | "
            f"{c['frame_ratio']:.2f} | {fmt(c['cpu_ratio'])} | {fmt(c['raw_foveal'])} / "
            f"{fmt(c['foveal'])} | {fmt(c['visible'])} | {fmt(c['raytraced'])} | "
            f"{fmt(c['ssao512'])} | {fmt(c['same_work'])} | {fmt(c['n_equal'])}, "
            f"{fmt(c['same_time'])} |")


def mean_columns(columns):
    """Means over configurations; the foveal errors take the largest (a
    single non-zero one must show); None where any configuration lacks it."""
    out = {}
    for name in columns[0]:
        values = [c[name] for c in columns]
        if any(v is None for v in values):
            out[name] = None
        elif name in ("raw_foveal", "foveal"):
            out[name] = max(values)
        else:
            out[name] = sum(values) / len(values)
    return out


def summary_rows(groups):
    """(key, the estimator's rows of the configuration, row, method name) for
    full-32 and gaze-dependent s = 1 of each estimator of each configuration."""
    out = []
    for key, rows in groups.items():
        for estimator in estimators_in(rows):
            mine = of_estimator(rows, estimator)
            if estimator == "hemisphere":
                names = {"full-32": "full 32", "gaze-s1": "GD-SSAO s=1"}
            else:
                e = estimator.upper()
                names = {label_of("full-32", estimator): f"{e} full 32",
                         label_of("gaze-s1", estimator): f"{e} gaze s=1"}
            out += [(key, mine, r, names[r["label"]]) for r in mine if r["label"] in names]
    return out


def estimator_tables(groups):
    """Per view (scene, camera, resolution), at the centre gaze (or the
    view's first): each estimator's full-32 and gaze-s1 against ray-traced
    AO and the screen-space ground truth, their AO time and the JND."""
    lines = [
        "## Estimators at full budget and gaze",
        "",
        "Per view, at the centre gaze: RMSE and mean bias (method − reference, > 0: too open) "
        "of the blurred AO against ray-traced AO and against the screen-space ground truth "
        "(height field: the depth buffer marched with the ray-traced reference's rays); the AO "
        "time (AO input + estimator + blur) and its ratio to the same estimator's full-32; the "
        "JND against ray-traced AO (k = 0.0435).",
        "",
    ]
    views = {}
    for key, rows in groups.items():
        views.setdefault(key[:4], []).append((key[4], rows))
    for (scene, camera, width, height), gazes in views.items():
        gaze, rows = next(((g, r) for g, r in gazes if g == "center"), gazes[0])
        lines += [f"### {scene}, camera {camera}, {width}x{height}, gaze {gaze}", "",
                  "| method | mean N | AO ms | AO ratio | RMSE vs ray-traced | bias vs ray-traced "
                  "| RMSE vs screen-space GT | bias vs screen-space GT | JND p99 | above 1 JND % "
                  "| pooled JND |",
                  "|---|---|---|---|---|---|---|---|---|---|---|"]
        for estimator in estimators_in(rows):
            for method in ("full-32", "gaze-s1"):
                label = label_of(method, estimator)
                r = next((r for r in rows if r["label"] == label), None)
                if r is None:
                    continue
                jnd = r.get("jnd", {}).get("raytraced") or {}
                above1 = jnd.get("above1")
                errors = [fmt(measure(r, "errors", ref, name))
                          for ref in ("raytraced", "heightfield") for name in ("rmse", "bias")]
                lines.append(
                    f"| {label} | {fmt(r.get('mean_samples'), 4)} | {fmt(r.get('ao_ms'))} | "
                    f"{fmt(r.get('ao_ratio'))} | {' | '.join(errors)} | "
                    f"{fmt(jnd.get('p99'))} | {fmt(None if above1 is None else 100 * above1)} | "
                    f"{fmt(jnd.get('pooled'))} |")
        lines.append("")
    return lines


def at_time(curve, time_ms, value):
    """value(row) of a uniform method's curve at AO time `time_ms`,
    interpolated linearly in time between its measured rows (sorted by
    time); outside them the nearest end's value: the alternative is given
    its cheapest point where it cannot be as fast, its best where it could
    be slower. None for an empty curve or a missing value."""
    rows = sorted(curve, key=lambda r: r["ao_ms"])
    if not rows:
        return None
    if time_ms <= rows[0]["ao_ms"]:
        return value(rows[0])
    for a, b in zip(rows, rows[1:]):
        if a["ao_ms"] <= time_ms <= b["ao_ms"]:
            va, vb = value(a), value(b)
            if va is None or vb is None:
                return None
            span = b["ao_ms"] - a["ao_ms"]
            t = 0.0 if span <= 0 else (time_ms - a["ao_ms"]) / span
            return va + t * (vb - va)
    return value(rows[-1])


# The uniform alternatives a user would otherwise pick (issue 16), by method.
UNIFORM = (("full", "full-frame"), ("half", "half-resolution"),
           ("full-temporal", "full-frame + temporal"), ("half-temporal", "half-res. + temporal"))


def beyond_verdicts(groups, method="multirate"):
    """Per configuration with a `method` s = 1 (Nmax 32) row (multirate, or
    multirate-temporal): its AO time and p99 JND against SSAO-512, each
    uniform alternative's p99 at the same AO time (at_time), and whether it
    is lower than the best of them."""
    out = []
    for key, rows in groups.items():
        mine = of_estimator(rows, "hemisphere")
        multi = next((r for r in mine if r["method"] == method and r["scale"] == 1
                      and r["samples"] == 32), None)
        if multi is None or jnd_of(multi) is None:
            continue
        alternatives = {}
        for uniform, _ in UNIFORM:
            curve = [r for r in mine if r["method"] == uniform and jnd_of(r) is not None]
            alternatives[uniform] = at_time(curve, multi["ao_ms"], lambda r: jnd_of(r)["p99"])
        known = [v for v in alternatives.values() if v is not None]
        best = min(known) if known else None
        paper = gd_s1(mine)
        out.append({"key": key, "ms": multi["ao_ms"], "p99": jnd_of(multi)["p99"],
                    "alternatives": alternatives, "best": best,
                    "wins": None if best is None else jnd_of(multi)["p99"] < best,
                    "ao_ratio": multi["ao_ratio"], "frame_ratio": multi["frame_ratio"],
                    "paper_p99": None if paper is None or jnd_of(paper) is None
                    else jnd_of(paper)["p99"]})
    return out


def beyond_sections(groups):
    lines = []
    for method, name in (("multirate", "multi-rate"),
                         ("multirate-temporal", "multi-rate + temporal")):
        verdicts = beyond_verdicts(groups, method)
        if not verdicts:
            continue
        decided = [v for v in verdicts if v["wins"] is not None]
        wins = sum(1 for v in decided if v["wins"])
        alternatives = [(m, n) for m, n in UNIFORM
                        if any(v["alternatives"][m] is not None for v in verdicts)]
        lines += [
            f"## Beyond the paper: {name} AO at equal time",
            "",
            f"{name.capitalize()} s = 1 (Nmax 32, hemisphere) against the uniform alternatives "
            "at its own AO time: each alternative's p99 JND (against SSAO-512) interpolated "
            "linearly in AO time between its measured sample counts (outside them, its nearest "
            f"measured count). {name.capitalize()} is lower than the best alternative in "
            f"{wins} of {len(decided)} configurations.",
            "",
            f"| config | AO ms | AO ratio | frame ratio | p99 {name} | p99 GD-SSAO s=1 | "
            + " | ".join(f"p99 {n}" for _, n in alternatives) + " | lower than best |",
            "|---|---|---|---|---|---|" + "---|" * len(alternatives) + "---|",
        ]
        for v in verdicts:
            alts = " | ".join(fmt(v["alternatives"][m]) for m, _ in alternatives)
            verdict = "-" if v["wins"] is None else ("yes" if v["wins"] else "no")
            lines.append(f"| {config_tag(v['key'])} | {v['ms']:.2f} | {v['ao_ratio']:.2f} | "
                         f"{v['frame_ratio']:.2f} | {fmt(v['p99'])} | {fmt(v['paper_p99'])} | "
                         f"{alts} | {verdict} |")
        lines.append("")
    return lines


def summary(groups, results, raw):
    lines = [
        f"Timing: {results['timing_mode']}, median of {results['frames']} frames after "
        f"{results['warmup']} warm-up, methods interleaved; {results['context']}.",
        "",
        *estimator_tables(groups),
        *verdict_sections(groups),
        *beyond_sections(groups),
        "## Full 32 and GD-SSAO s = 1",
        "",
        "Per scene, resolution and gaze: the mean over the scene's cameras (and over the four "
        "corners for `corners`); the foveal errors are the largest of them. Each estimator "
        "against its own full-frame rows (GTAO's equal-work and equal-time n are full-frame "
        "GTAO's); the errors vs full-32 are against full-32 SSAO, the paper's reference.",
        "",
        SUMMARY_HEADER.format(what="scene | res | gaze | configs"),
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    pooled = {}
    for key, rows, r, name in summary_rows(groups):
        scene, camera, width, height, gaze = key
        pooled.setdefault((scene, width, height, gaze_group(gaze), name), []).append(
            summary_columns(key, rows, r, raw))
    for (scene, width, height, gaze, name), columns in pooled.items():
        lines.append(summary_line(f"{scene} | {width}x{height} | {gaze} | {len(columns)}", name,
                                  mean_columns(columns)))
    lines += ["", "Every configuration:", "",
              SUMMARY_HEADER.format(what="scene | res | gaze"),
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for key, rows, r, name in summary_rows(groups):
        scene, camera, width, height, gaze = key
        lines.append(summary_line(f"{scene} (cam {camera}) | {width}x{height} | {gaze}",
                                  name, summary_columns(key, rows, r, raw)))
    return "\n".join(lines) + "\n"


def main():
    if len(sys.argv) != 2:
        print("usage: plot_bench.py DIR (a fovea bench output folder)", file=sys.stderr)
        return 2
    if matplotlib is None:
        print("plot_bench: needs matplotlib (Debian's python3-matplotlib, through "
              "/usr/bin/python3)", file=sys.stderr)
        return 1
    root = sys.argv[1]
    with open(os.path.join(root, "results.json"), encoding="utf-8") as f:
        results = json.load(f)
    groups = {}
    for row in results["rows"]:
        groups.setdefault(config_key(row), []).append(row)
    out_dir = os.path.join(root, "plots")
    os.makedirs(out_dir, exist_ok=True)
    written = []
    for key, rows in groups.items():
        written.append(plot_errors(key, rows, out_dir))
        written.append(plot_crops(key, rows, os.path.join(root, "images"), out_dir))
    path = os.path.join(root, "summary.md")
    with open(path + ".tmp", "w", encoding="utf-8") as f:
        f.write(summary(groups, results, raw_white_spot(root)))
    commit(path + ".tmp", path)
    if not all(has_jnd(rows) for rows in groups.values()):
        print(f"plot_bench: {JND_NOTE}")
    print(f"plot_bench: wrote {len(written)} plots to {out_dir} and {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
