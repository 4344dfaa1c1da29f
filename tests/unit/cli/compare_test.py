#!/usr/bin/env python3
"""`fovea compare` on the oracle's own images (../shared/oracle/fvvdp):

- a reference against itself: JOD exactly 10, masked and strict JND 0;
- a 0.5 % Gabor patch (nothing left after 8 bits): JOD exactly 10;
- one real pair: JOD within the held-out accuracy measured by
  tools/fit_jod.py (docs/metrics.md) of FovVideoVDP's score in pairs.csv;
- --map writes a PNG of the images' size;
- a size mismatch and a gaze off the image are one-line errors, exit != 0.

compare_test.py FOVEA PROJECT_ROOT. Exits 77 (skipped) without the oracle.
"""
import csv
import json
import os
import struct
import subprocess
import sys
import tempfile

fovea, root = sys.argv[1], sys.argv[2]
oracle = os.path.join(root, "..", "shared", "oracle", "fvvdp")
if not os.path.isdir(oracle):
    print(f"no oracle at {oracle}: skipped")
    sys.exit(77)
ao = os.path.join(oracle, "ao")
grey = os.path.join(oracle, "stimuli", "grey.png")
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def compare(*args):
    return subprocess.run([fovea, "compare", *args], capture_output=True, text=True)


# The pair: GD-SSAO (s = 1) against the hemisphere's 64-sample frame in the
# dragon box, gaze at the centre. The expected value is the oracle's own; the
# tolerance is the held-out target, 0.05 JOD: tools/fit_jod.py
# measured this view's held-out mean |dJOD| at 0.042 and this pair's at 0.038
# (docs/metrics.md, "The JOD score").
TEST = "dragon_box_c0_hemisphere_640_360_gaze-s1.png"
with open(os.path.join(ao, "pairs.csv")) as f:
    row = next(r for r in csv.DictReader(f) if r["test"] == TEST)
expected = float(row["fvvdp_jod"])
TOLERANCE = 0.05

ref = os.path.join(ao, row["reference"])
# Identical images: an 8 % Gabor patch against itself (640 x 360: quick).
patch = os.path.join(oracle, "stimuli", "gabor_e5_f2_c0.08.png")
same = compare(patch, patch, "--gaze", "320,180", "--json")
check(same.returncode == 0, f"identical images exit 0 ({same.stderr.strip()})")
if same.returncode == 0:
    j = json.loads(same.stdout)
    check(j["jod"] == 10.0, f"identical images: JOD {j['jod']} == 10")
    check(j["masked_p99"] == 0.0 and j["strict_p99"] == 0.0,
          f"identical images: masked p99 {j['masked_p99']}, strict p99 {j['strict_p99']} == 0")

with tempfile.TemporaryDirectory() as tmp:
    heat = os.path.join(tmp, "heat.png")
    real = compare(os.path.join(ao, TEST), ref, "--gaze", f"{row['gaze_x']},{row['gaze_y']}",
                   "--json", "--map", heat)
    check(real.returncode == 0, f"the real pair exits 0 ({real.stderr.strip()})")
    if real.returncode == 0:
        j = json.loads(real.stdout)
        check(abs(j["jod"] - expected) <= TOLERANCE,
              f"{TEST}: JOD {j['jod']:.4f}, FovVideoVDP {expected:.4f} (tolerance {TOLERANCE})")
        check(0.0 < j["masked_p99"] <= j["strict_p99"],
              f"masked p99 {j['masked_p99']:.4f} in (0, strict p99 {j['strict_p99']:.4f}]")
        with open(heat, "rb") as f:
            header = f.read(24)
        check(header[:8] == b"\x89PNG\r\n\x1a\n" and struct.unpack(">II", header[16:24]) ==
              (1280, 720), "--map wrote a 1280x720 PNG")

# A 0.5 % Gabor patch rounds away in 8 bits: FovVideoVDP's 10, exactly.
faint = compare(os.path.join(oracle, "stimuli", "gabor_e5_f2_c0.005.png"), grey, "--gaze",
                "320,180", "--json")
check(faint.returncode == 0 and json.loads(faint.stdout)["jod"] == 10.0,
      f"a 0.5 % Gabor patch scores exactly 10 ({faint.stdout.strip()[:40]})")
mismatch = compare(grey, ref, "--gaze", "10,10")
lines = mismatch.stderr.strip().splitlines()
check(mismatch.returncode != 0 and len(lines) == 1 and "640x360" in lines[0] and
      "1280x720" in lines[0] and "grey.png" in lines[0],
      f"size mismatch: one line naming both sizes and the file ({mismatch.stderr.strip()})")
off = compare(ref, ref, "--gaze", "1281,10")
lines = off.stderr.strip().splitlines()
check(off.returncode != 0 and len(lines) == 1 and "off the 1280x720 image" in lines[0],
      f"gaze off the image: one line ({off.stderr.strip()})")

sys.exit(1 if failures else 0)
