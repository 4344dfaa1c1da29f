#!/usr/bin/python3
"""plot_bench_test.py SOURCE_DIR: the verdicts of tools/plot_bench.py's
summary on tests/data/bench/summary/results.json, a hand-made bench of three
configurations (64x36, gaze center) whose answers are worked out here:

  A  cathedral cam 0   full AO time 1 + 0.1 n ms, GD-SSAO s=1 (Nmax 32) 3.0 ms
  B  cathedral cam 1   full AO time 2 + 0.2 n ms, GD-SSAO s=1 6.0 ms
  C  dragon_box cam 0  full AO time 1 + 0.1 n ms, GD-SSAO s=1 1.1 ms

The times lie exactly on lines, so the fit returns them.
"""
import copy
import json
import os
import sys
import unittest

SOURCE = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__),
                                                                 "..", "..", "..")
sys.path.insert(0, os.path.join(SOURCE, "tools"))
# The verdicts need no matplotlib: blocking it keeps the test fast (its import
# is most of a second) and shows the summary's functions work without it.
sys.modules["matplotlib"] = None
import plot_bench  # noqa: E402


def load():
    with open(os.path.join(SOURCE, "tests/data/bench/summary/results.json"), encoding="utf-8") as f:
        rows = json.load(f)["rows"]
    groups = {}
    for r in rows:
        groups.setdefault(plot_bench.config_key(r), []).append(r)
    return groups


A = ("cathedral", 0, 64, 36, "center")
B = ("cathedral", 1, 64, 36, "center")
C = ("dragon_box", 0, 64, 36, "center")


class EqualTime(unittest.TestCase):
    def setUp(self):
        self.groups = load()

    def test_a_wins_at_the_default_k(self):
        # n = (3.0 − 1) / 0.1 = 20, halfway between the measured 16 and 24:
        # above 1 (0.2 + 0.1)/2 = 0.15, pooled (1.4 + 1.0)/2 = 1.2, p99
        # (1.5 + 1.1)/2 = 1.3. GD-SSAO's own: 0.12 < 0.15 and 1.1 < 1.2: wins.
        v = plot_bench.equal_time_jnd(self.groups[A])
        self.assertAlmostEqual(v["n"], 20)
        self.assertAlmostEqual(v["full"]["above1"], 0.15)
        self.assertAlmostEqual(v["full"]["pooled"], 1.2)
        self.assertAlmostEqual(v["full"]["p99"], 1.3)
        self.assertEqual(v["gd"], {"above1": 0.12, "pooled": 1.1, "p99": 0.95})
        self.assertIs(v["wins"], True)

    def test_a_loses_at_k_0_030(self):
        # Full-frame figures at k = 0.030 are half the default's: above 1
        # 0.075; GD-SSAO's 0.08 is more: no win, whatever the pooled JND.
        v = plot_bench.equal_time_jnd(self.groups[A], "0.03")
        self.assertAlmostEqual(v["full"]["above1"], 0.075)
        self.assertIs(v["wins"], False)

    def test_b_loses_then_wins(self):
        # n = (6 − 2) / 0.2 = 20: above 1 (0.1 + 0.05)/2 = 0.075 < GD's 0.1: no.
        # k = 0.030: full 0.0375 and 0.5 against GD's 0.03 and 0.4: yes.
        # k = 0.057: full 0.15 and 2.0 against GD's 0.1 and 1.5: yes.
        groups = self.groups
        self.assertIs(plot_bench.equal_time_jnd(groups[B])["wins"], False)
        self.assertIs(plot_bench.equal_time_jnd(groups[B], "0.03")["wins"], True)
        self.assertIs(plot_bench.equal_time_jnd(groups[B], "0.057")["wins"], True)

    def test_c_has_no_verdict(self):
        # n = (1.1 − 1) / 0.1 = 1, below the smallest measured count 2.
        v = plot_bench.equal_time_jnd(self.groups[C])
        self.assertAlmostEqual(v["n"], 1)
        self.assertIsNone(v["full"]["above1"])
        self.assertIsNone(v["wins"])

    def test_the_count_in_the_summary(self):
        # Default k: A yes, B no, C none. k = 0.030: A no, B yes. k = 0.057:
        # A yes (full 0.3 / 2.4 against 0.2 / 2.0), B yes.
        text = "\n".join(plot_bench.verdict_sections(self.groups))
        self.assertIn("GD-SSAO wins on both in 1 of 2 configurations at k = 0.0435, "
                      "1 of 2 at k = 0.030, 2 of 2 at k = 0.057** (1 of 3 configurations "
                      "without a verdict at k = 0.0435).", text)
        self.assertIn("| cathedral (cam 0) | 64x36 | center | 3 | 20 | 0.15 / 0.12 | 1.2 / 1.1 | "
                      "1.3 / 0.95 | yes | no | yes |", text)
        self.assertIn("| dragon_box (cam 0) | 64x36 | center | 1.1 | 1 | – / 0.3 | – / 2.2 | "
                      "– / 1.1 | – | – | – |", text)


class EqualQuality(unittest.TestCase):
    def setUp(self):
        self.groups = load()

    def test_one_configuration(self):
        # A's p99: 1.1 at n = 24, 0.7 at 32: measured n = 32 (4.2 ms);
        # interpolated 24 + (1.1 − 1)/(1.1 − 0.7)·8 = 26, fitted 1 + 2.6 = 3.6 ms.
        # GD-SSAO: p99 1.6, 1.2, 0.98 at Nmax 8, 12, 16: Nmax 16 (2.0 ms).
        measured, interpolated = plot_bench.cheapest_uniform(self.groups[A])
        self.assertEqual(measured, (32, 4.2))
        self.assertAlmostEqual(interpolated[0], 26)
        self.assertAlmostEqual(interpolated[1], 3.6)
        self.assertEqual(plot_bench.cheapest_gd(self.groups[A]), (16, 2.0))
        # B: p99 1.2 at 16, 0.9 at 24: measured 24; interpolated
        # 16 + 0.2/0.3·8 = 21.33. GD-SSAO: 1.3 at Nmax 8, 0.9 at 12: Nmax 12.
        measured, interpolated = plot_bench.cheapest_uniform(self.groups[B])
        self.assertEqual(measured[0], 24)
        self.assertAlmostEqual(interpolated[0], 16 + 16 / 3)
        self.assertEqual(plot_bench.cheapest_gd(self.groups[B])[0], 12)
        # C never reaches p99 ≤ 1 (1.2 at n = 64, 1.1 at Nmax 32).
        self.assertEqual(plot_bench.cheapest_uniform(self.groups[C]), (None, None))
        self.assertIsNone(plot_bench.cheapest_gd(self.groups[C]))

    def test_cameras_pooled(self):
        # cathedral, 64x36, center = A and B. Counts: the larger of the two.
        # Measured n = max(32, 24) = 32 at (4.2 + (2 + 0.2·32)) / 2 = 6.3 ms;
        # interpolated n = max(26, 21.33) = 26 at (3.6 + (2 + 0.2·26)) / 2 = 5.4 ms;
        # Nmax = max(16, 12) = 16 at (2.0 + 4.0) / 2 = 3.0 ms.
        # Ratios 6.3 / 3.0 = 2.1 and 5.4 / 3.0 = 1.8.
        q = plot_bench.equal_quality(self.groups)
        cathedral = q[("cathedral", 64, 36, "center")]
        self.assertEqual(cathedral["configs"], 2)
        self.assertEqual(cathedral["measured"][0], 32)
        self.assertAlmostEqual(cathedral["measured"][1], 6.3)
        self.assertAlmostEqual(cathedral["interpolated"][0], 26)
        self.assertAlmostEqual(cathedral["interpolated"][1], 5.4)
        self.assertEqual(cathedral["gd"], (16, 3.0))
        self.assertAlmostEqual(cathedral["ratio_measured"], 2.1)
        self.assertAlmostEqual(cathedral["ratio_interpolated"], 1.8)
        dragon = q[("dragon_box", 64, 36, "center")]
        self.assertIsNone(dragon["measured"])
        self.assertIsNone(dragon["gd"])
        self.assertIsNone(dragon["ratio_measured"])
        text = "\n".join(plot_bench.verdict_sections(self.groups))
        self.assertIn("| cathedral | 64x36 | center | 2 | 32 | 26 | 16 | 2.1 | 1.8 | 1.59× |",
                      text)
        self.assertIn("| dragon_box | 64x36 | center | 1 | none | none | none | – | – | 1.56× |",
                      text)


def with_gtao(groups):
    """Each configuration's rows again as GTAO's (labels prefixed), whose AO
    times are 2 ms longer: full-frame GTAO 3 + 0.1 n ms in A, GTAO gaze s=1
    5.0 ms, so its equal-time n is A's 20 again, but only on GTAO's own fit
    (mixed with SSAO's rows, the fit and every verdict would move)."""
    out = copy.deepcopy(groups)
    for rows in out.values():
        for r in list(rows):
            g = copy.deepcopy(r)
            g["estimator"] = "gtao"
            g["label"] = "gtao-" + r["label"]
            g["ao_ms"] = r["ao_ms"] + 2
            r["estimator"] = "hemisphere"
            rows.append(g)
    return out


class Estimators(unittest.TestCase):
    def setUp(self):
        self.groups = load()
        self.both = with_gtao(self.groups)

    def test_each_estimator_against_its_own_rows(self):
        a = self.both[A]
        ssao = plot_bench.equal_time_jnd(plot_bench.of_estimator(a, "hemisphere"))
        gtao = plot_bench.equal_time_jnd(plot_bench.of_estimator(a, "gtao"))
        self.assertEqual(ssao, plot_bench.equal_time_jnd(self.groups[A]))
        self.assertAlmostEqual(gtao["n"], 20)
        self.assertAlmostEqual(gtao["gd_ms"], 5.0)
        self.assertIs(gtao["wins"], True)

    def test_rows_without_an_estimator_are_the_hemisphere(self):
        self.assertEqual(plot_bench.estimators_in(self.groups[A]), ["hemisphere"])
        self.assertEqual(plot_bench.estimators_in(self.both[A]), ["hemisphere", "gtao"])

    def test_verdicts_per_estimator(self):
        text = "\n".join(plot_bench.verdict_sections(self.both))
        # The hemisphere's verdicts read as they did before GTAO...
        self.assertIn("GD-SSAO wins on both in 1 of 2 configurations at k = 0.0435, "
                      "1 of 2 at k = 0.030, 2 of 2 at k = 0.057** (1 of 3 configurations "
                      "without a verdict at k = 0.0435).", text)
        self.assertIn("| cathedral | 64x36 | center | 2 | 32 | 26 | 16 | 2.1 | 1.8 | 1.59× |",
                      text)
        # ...and GTAO's follow, on its own times: C's equal-time n is
        # (3.1 − 3) / 0.1 = 1 again, no verdict; the equal-quality ratios are
        # (6.3 + 2) / (3.0 + 2) = 1.66 and (5.4 + 2) / 5.0 = 1.48, no paper figure.
        self.assertIn("## Equal time, on the JND (against 512-sample SSAO, gtao estimator)", text)
        self.assertIn("**gaze GTAO wins on both in 1 of 2 configurations at k = 0.0435, "
                      "1 of 2 at k = 0.030, 2 of 2 at k = 0.057** (1 of 3 configurations "
                      "without a verdict at k = 0.0435).", text)
        self.assertIn("| cathedral | 64x36 | center | 2 | 32 | 26 | 16 | 1.66 | 1.48 | – |", text)

    def test_the_estimators_table(self):
        text = "\n".join(plot_bench.estimator_tables(self.both))
        self.assertIn("### cathedral, camera 0, 64x36, gaze center", text)
        self.assertIn("| full-32 |", text)
        self.assertIn("| gtao-gaze-s1 |", text)


def row(method, samples, scale, ao_ms, p99, key=A):
    scene, camera, width, height, gaze = key
    return {"scene": scene, "camera": camera, "width": width, "height": height, "gaze": gaze,
            "method": method, "estimator": "hemisphere", "samples": samples, "scale": scale,
            "ao_ms": ao_ms, "ao_ratio": 10.0 / ao_ms, "frame_ratio": 1.0,
            "jnd": {"ssao512": {"p99": p99, "above1": 0.0, "pooled": 0.0}}}


class BeyondThePaper(unittest.TestCase):
    """Multi-rate s = 1 against the uniform alternatives at its own AO time."""

    def groups(self, multi_ms, multi_p99):
        rows = [row("full", 8, 0, 4.0, 2.0), row("full", 16, 0, 6.0, 1.0),
                row("full", 32, 0, 10.0, 0.5), row("half", 16, 0, 2.0, 1.6),
                row("half", 32, 0, 3.0, 1.2), row("gaze", 32, 1, 8.0, 0.7),
                row("multirate", 32, 1, multi_ms, multi_p99)]
        return {A: rows}

    def test_interpolated_in_time_between_measured_counts(self):
        # At 5 ms: full lies halfway between 4 ms (2.0) and 6 ms (1.0): 1.5;
        # half is past its slowest count (3 ms): its best, 1.2. Best 1.2,
        # multi-rate's 1.1 is lower.
        v = plot_bench.beyond_verdicts(self.groups(5.0, 1.1))[0]
        self.assertAlmostEqual(v["alternatives"]["full"], 1.5)
        self.assertAlmostEqual(v["alternatives"]["half"], 1.2)
        self.assertAlmostEqual(v["best"], 1.2)
        self.assertIs(v["wins"], True)
        self.assertAlmostEqual(v["paper_p99"], 0.7)

    def test_below_every_count_the_alternative_keeps_its_cheapest(self):
        # At 1 ms both curves are slower than multi-rate: full's 4 ms (2.0),
        # half's 2 ms (1.6). Multi-rate's 1.7 is above 1.6: no win.
        v = plot_bench.beyond_verdicts(self.groups(1.0, 1.7))[0]
        self.assertAlmostEqual(v["alternatives"]["full"], 2.0)
        self.assertAlmostEqual(v["alternatives"]["half"], 1.6)
        self.assertIs(v["wins"], False)

    def test_the_count_in_the_summary(self):
        text = "\n".join(plot_bench.beyond_sections(self.groups(5.0, 1.1)))
        self.assertIn("Multi-rate is lower than the best alternative in 1 of 1 configurations.",
                      text)
        self.assertIn("| 5.00 | 2.00 | 1.00 | 1.1 | 0.7 | 1.5 | 1.2 | yes |", text)

    def test_without_multirate_rows_no_section(self):
        self.assertEqual(plot_bench.beyond_sections(load()), [])


class WithoutJnd(unittest.TestCase):
    def test_skipped_with_a_note(self):
        # A bench from before the JND metric: the lead says the verdicts are
        # skipped instead of failing or leaving them out silently.
        groups = copy.deepcopy(load())
        for rows in groups.values():
            for r in rows:
                del r["jnd"], r["jnd_k"]
        text = "\n".join(plot_bench.verdict_sections(groups))
        self.assertIn("Skipped: no JND figures in results.json", text)
        self.assertNotIn("Equal time", text)


if __name__ == "__main__":
    unittest.main()
