#!/usr/bin/python3
"""Plots for `fovea bench` (docs/bench.md): reads DIR/results.json and the AO
images in DIR/images, writes DIR/plots/:

  error_vs_time_<config>.png  error against AO-pass time, one curve per method
                              (full-frame SSAO n = 2..64, GD-SSAO s = 1, 1.5, 2,
                              GD-SSAO s = 1 at Nmax = 8..32), one panel per
                              error measure (RMSE, SSIM, JND)
  crops_<config>.png          AO at the fovea and in the periphery, per method
                              and reference, beside the region of interest

and DIR/summary.md, the README's table: full-32 and GD-SSAO (s = 1) per
configuration, and the full-frame error at GD-SSAO's AO time.

Run with Debian's matplotlib: /usr/bin/python3 tools/plot_bench.py DIR
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")  # headless: no display here
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

# (table in a row, reference, measure, panel title); "jnd" rows come from a
# bench with the perceptual columns, older results.json files lack them.
MEASURES = [
    ("errors", "full32", "rmse", "RMSE vs full-32 SSAO"),
    ("errors", "ssao512", "rmse", "RMSE vs 512-sample SSAO"),
    ("errors", "raytraced", "rmse", "RMSE vs ray-traced AO"),
    ("errors", "raytraced", "visible_rmse", "visible RMSE vs ray-traced"),
    ("errors", "full32", "visible_rmse", "visible RMSE vs full-32"),
    ("errors", "raytraced", "ssim", "SSIM vs ray-traced (higher is better)"),
    ("jnd", "ssao512", "p99", "JND p99 vs 512-sample SSAO (lit frame)"),
    ("jnd", "ssao512", "above1", "share of pixels above 1 JND vs 512-sample SSAO"),
]


def measure(row, table, ref, name):
    """One measure of a row, None where the row lacks it (or it is null)."""
    return row.get(table, {}).get(ref, {}).get(name)


def curves(rows):
    """The methods' curves of one configuration: full-frame SSAO over n,
    GD-SSAO (Nmax 32) over s, and GD-SSAO at s = 1 over Nmax (the Nmax-32
    row included, where the two curves meet)."""
    full = [r for r in rows if r["method"] == "full"]
    scales = [r for r in rows if r["method"] == "gaze" and r["samples"] == 32]
    budgets = [r for r in rows if r["method"] == "gaze" and r["scale"] == 1]
    return [
        ("full-frame SSAO (n)", "o-", full, lambda r: str(r["samples"])),
        ("GD-SSAO Nmax 32 (s)", "s-", scales, lambda r: f"s={r['scale']:g}"),
        ("GD-SSAO s=1, Nmax 8..32", "^--", budgets, lambda r: f"N={r['samples']}"),
    ]


def save(fig, path):
    """Written whole or not at all: a temporary beside the target, renamed."""
    tmp = path + ".tmp"
    fig.savefig(tmp, dpi=90, format="png")
    os.replace(tmp, path)
    plt.close(fig)


def config_key(row):
    return (row["scene"], row["camera"], row["width"], row["height"], row["gaze"])


def config_tag(key):
    scene, camera, width, height, gaze = key
    return f"{scene}_cam{camera}_{width}x{height}_{gaze}"


def plot_errors(key, rows, out_dir):
    fig, axes = plt.subplots(2, 4, figsize=(20, 8))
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


def equal_time_error(rows, time_ms, ref):
    """Full-frame SSAO's RMSE against `ref` at the same AO time as `time_ms`.
    Single medians are noisy on a shared machine, so the time is fitted as
    linear in n over all full-frame rows (llvmpipe's cost is close to linear
    in shader work), the fit gives the equal-time n, and the error is
    interpolated between the measured counts around it (None outside them)."""
    full = sorted((r for r in rows if r["method"] == "full"), key=lambda r: r["samples"])
    if len(full) < 2:
        return None, None
    ns = [r["samples"] for r in full]
    ts = [r["ao_ms"] for r in full]
    mean_n, mean_t = sum(ns) / len(ns), sum(ts) / len(ts)
    slope = sum((n - mean_n) * (t - mean_t) for n, t in zip(ns, ts)) / \
        sum((n - mean_n) ** 2 for n in ns)
    if slope <= 0:
        return None, None
    n_equal = mean_n + (time_ms - mean_t) / slope
    for a, b in zip(full, full[1:]):
        if a["samples"] <= n_equal <= b["samples"]:
            t = (n_equal - a["samples"]) / (b["samples"] - a["samples"])
            ea, eb = a["errors"][ref]["rmse"], b["errors"][ref]["rmse"]
            return n_equal, ea + t * (eb - ea)
    return n_equal, None


def error_at_samples(rows, n, ref):
    """Full-frame SSAO's RMSE against `ref` at n samples, interpolated between
    the measured counts: the equal-work comparison (no timing noise)."""
    full = sorted((r for r in rows if r["method"] == "full"), key=lambda r: r["samples"])
    for a, b in zip(full, full[1:]):
        if a["samples"] <= n <= b["samples"]:
            t = (n - a["samples"]) / (b["samples"] - a["samples"])
            return a["errors"][ref]["rmse"] + t * (b["errors"][ref]["rmse"] - a["errors"][ref]["rmse"])
    return None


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


def summary(groups, results, raw):
    lines = [
        f"Timing: {results['timing_mode']}, median of {results['frames']} frames after "
        f"{results['warmup']} warm-up, methods interleaved; {results['context']}.",
        "",
        "Per scene, resolution and gaze: the mean over the scene's cameras (and over the four "
        "corners for `corners`); the foveal errors are the largest of them.",
        "",
        SUMMARY_HEADER.format(what="scene | res | gaze | configs"),
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    pooled = {}
    for key, rows in groups.items():
        scene, camera, width, height, gaze = key
        gaze_group = "corners" if gaze.startswith("corner-") else gaze
        for r in rows:
            if r["label"] in ("full-32", "gaze-s1"):
                pooled.setdefault((scene, width, height, gaze_group, r["method"]), []).append(
                    summary_columns(key, rows, r, raw))
    for (scene, width, height, gaze, method), columns in pooled.items():
        name = "full 32" if method == "full" else "GD-SSAO s=1"
        lines.append(summary_line(f"{scene} | {width}x{height} | {gaze} | {len(columns)}", name,
                                  mean_columns(columns)))
    lines += ["", "Every configuration:", "",
              SUMMARY_HEADER.format(what="scene | res | gaze"),
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for key, rows in groups.items():
        scene, camera, width, height, gaze = key
        for r in rows:
            if r["label"] in ("full-32", "gaze-s1"):
                name = "full 32" if r["method"] == "full" else "GD-SSAO s=1"
                lines.append(summary_line(f"{scene} (cam {camera}) | {width}x{height} | {gaze}",
                                          name, summary_columns(key, rows, r, raw)))
    return "\n".join(lines) + "\n"


def main():
    if len(sys.argv) != 2:
        print("usage: plot_bench.py DIR (a fovea bench output folder)", file=sys.stderr)
        return 2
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
    os.replace(path + ".tmp", path)
    print(f"plot_bench: wrote {len(written)} plots to {out_dir} and {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
