"""The study of Helbing's room (workflow/studies/helbing.py): its runs and its verdict on synthetic data."""

import os
import sys
import unittest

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
