"""The study of Helbing's room (workflow/studies/helbing.py): its runs and its verdict on synthetic data."""

import math
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "workflow"))
from studies import helbing  # noqa: E402


def table(means_by_v0, spread=0.5, n=3):
    """data/helbing.csv and data/helbing_runs.csv rows as read back (strings), T_k only."""
    means, runs = [], []
    for v0, m in means_by_v0.items():
        values = [m + spread * (i - (n - 1) / 2) for i in range(n)]
        means.append({"v0": v0, "Tk_mean": str(sum(values) / n)})
        runs += [{"v0": v0, "Tk": str(x)} for x in values]
    return means, runs


class Verdict(unittest.TestCase):
    def test_an_interior_minimum_with_a_significant_rise_is_reproduced(self):
        means, runs = table({"0.8": 60, "1.5": 40, "5": 70})
        r = helbing.judge("Tk", means, runs, alpha=0.05, seeds=3, published_v0=1.5)
        self.assertEqual((r["verdict"], r["v0_min"], r["interior"]), ("reproduced", 1.5, True))
        self.assertLess(r["p_one_sided"], 0.05)
        self.assertTrue(r["agrees_with_published"])

    def test_a_minimum_at_an_end_is_not_reproduced(self):
        means, runs = table({"0.8": 60, "1.5": 50, "5": 40})
        r = helbing.judge("Tk", means, runs, alpha=0.05, seeds=3, published_v0=1.5)
        self.assertEqual((r["verdict"], r["v0_min"]), ("not reproduced", 5.0))

    def test_a_rise_within_the_noise_is_not_reproduced(self):
        means, runs = table({"0.8": 60, "1.5": 40, "5": 40.2}, spread=5)
        r = helbing.judge("Tk", means, runs, alpha=0.05, seeds=3, published_v0=1.5)
        self.assertEqual(r["verdict"], "not reproduced")
        self.assertGreater(r["p_one_sided"], 0.05)

    def test_one_seed_is_inconclusive(self):
        means, runs = table({"0.8": 60, "1.5": 40, "5": 70}, n=1)
        r = helbing.judge("Tk", means, runs, alpha=0.05, seeds=1, published_v0=1.5)
        self.assertEqual(r["verdict"], "inconclusive")

    def test_overall(self):
        self.assertEqual(helbing.overall(["reproduced", "reproduced"]), "reproduced")
        self.assertEqual(helbing.overall(["reproduced", "inconclusive"]), "inconclusive")
        self.assertEqual(helbing.overall(["reproduced", "not reproduced"]), "not reproduced")


GRID = ["0.8", "1", "1.2", "1.4", "1.6", "1.8", "2", "2.25", "2.5", "3", "5"]


def noisy(T, rng, n, sd=1.0, grid=GRID):
    """means and runs rows of T_k = T(v0) + normal noise (sd), n seeds per v0 of the grid."""
    means, runs = [], []
    for v0 in grid:
        values = T(float(v0)) + rng.normal(0, sd, n)
        means.append({"v0": v0, "Tk_mean": str(values.mean())})
        runs += [{"v0": v0, "Tk": str(x)} for x in values]
    return means, runs


def position(means, runs, seeds, neighbours=2, seed=1):
    return helbing.minimum("Tk", means, runs, seeds, published_v0=1.7, neighbours=neighbours, replicates=1000,
                           seed=seed)


class Position(unittest.TestCase):
    def test_the_interval_covers_a_known_minimum_in_most_trials(self):
        # T = 100 + 40 (ln v0 - ln 1.7)^2 + noise, 10 seeds per v0 (the full profile's): 95 % nominal; the
        # percentile bootstrap of few seeds is a little narrow (n resampled values spread as (n-1)/n of
        # theirs: about 90 % with 5 seeds, 80 % with 3), so: at least 85 of 100 trials (94 here)
        rng = np.random.default_rng(7)
        covered = 0
        for trial in range(100):
            p = position(*noisy(lambda v: 100 + 40 * (math.log(v) - math.log(1.7)) ** 2, rng, 10), 10, seed=trial)
            self.assertEqual(p["status"], "minimum")
            self.assertTrue(p["interval"][0] <= p["v0_min"] <= p["interval"][1])
            covered += p["interval"][0] <= 1.7 <= p["interval"][1]
            self.assertEqual(p["contains_published"], p["interval"][0] <= 1.7 <= p["interval"][1])
        self.assertGreaterEqual(covered, 85)

    def test_exact_data_give_the_vertex_and_a_point_interval(self):
        p = position(*noisy(lambda v: 50 + 10 * (math.log(v) - math.log(1.7)) ** 2, np.random.default_rng(1),
                            3, sd=0), 3)
        self.assertAlmostEqual(p["v0_min"], 1.7)
        self.assertAlmostEqual(p["interval"][0], 1.7)
        self.assertAlmostEqual(p["interval"][1], 1.7)
        # the grid point nearest 1.7 in ln v0 is 1.8: the window is 1.4-2.25 m/s
        self.assertEqual((p["window"], p["n_points"], p["n_runs"], p["proper_fraction"]), ([1.4, 2.25], 5, 15, 1.0))

    def test_a_monotone_series_has_no_position(self):
        p = position(*noisy(lambda v: 100 / v, np.random.default_rng(2), 3), 3)
        self.assertEqual(p["status"], "beyond the window")  # its smallest mean is at the end of the grid
        self.assertIsNone(p["v0_min"])
        self.assertIsNone(p["interval"])
        # a falling series, straight in ln v0 but for the noise, around an interior grid point: no minimum
        # in the window (curvature not positive, or the vertex beyond the window's upper end)
        means, runs = noisy(lambda v: 100 - 10 * math.log(v), np.random.default_rng(3), 3, sd=0.1)
        means[5]["Tk_mean"] = "0"  # the window: 1.4-2.25 m/s around 1.8
        p = position(means, runs, 3)
        self.assertIn(p["status"], ("no minimum", "beyond the window"))
        self.assertIsNone(p["v0_min"])
        self.assertLess(p["proper_fraction"], 0.5)

    def test_a_parabola_opening_down_has_no_minimum(self):
        p = position(*noisy(lambda v: 100 - 10 * (math.log(v) - math.log(1.7)) ** 2, np.random.default_rng(4), 3,
                            sd=0.1, grid=["1", "1.7", "3"]), 3, neighbours=1)
        self.assertEqual((p["status"], p["v0_min"]), ("beyond the window", None))  # the smallest mean at an end
        means, runs = noisy(lambda v: 100 - 10 * (math.log(v) - math.log(1.7)) ** 2, np.random.default_rng(4), 3,
                            sd=0.1, grid=["1", "1.7", "3"])
        means[1]["Tk_mean"] = "0"
        p = position(means, runs, 3, neighbours=1)
        self.assertEqual((p["status"], p["v0_min"], p["interval"]), ("no minimum", None, None))
        self.assertEqual(p["proper_fraction"], 0.0)

    def test_one_seed_is_inconclusive(self):
        p = position(*noisy(lambda v: 100 + 40 * (math.log(v) - math.log(1.7)) ** 2, np.random.default_rng(5), 1), 1)
        self.assertEqual((p["status"], p["v0_min"], p["interval"]), ("inconclusive", None, None))

    def test_the_bootstrap_is_reproducible(self):
        data = noisy(lambda v: 100 + 40 * (math.log(v) - math.log(1.7)) ** 2, np.random.default_rng(6), 4)
        self.assertEqual(position(*data, 4, seed=3)["interval"], position(*data, 4, seed=3)["interval"])


class Runs(unittest.TestCase):
    def test_one_run_per_speed_and_seed_with_g_from_tau(self):
        c = {"helbing": {"scene": "scenes/helbing_room.yaml", "v0": [0.8, 5], "seeds": 2, "tau": 0.5,
                         "set": {"measure.window": 900.0}}}
        got = helbing.runs(c)
        self.assertEqual([d for d, _ in got], ["data/runs/helbing/v0~0.8/seed~1", "data/runs/helbing/v0~0.8/seed~2",
                                               "data/runs/helbing/v0~5/seed~1", "data/runs/helbing/v0~5/seed~2"])
        r = got[2][1]
        self.assertEqual(r.sets, {"measure.window": 900.0, "driving.v0": 5, "driving.g": 10.0})
        self.assertEqual((r.seed, r.unstable_is_result), (1, True))
        self.assertEqual(helbing.sets(c["helbing"], "0.8")["driving.g"], 1.6)


if __name__ == "__main__":
    unittest.main()
