"""Tests of workflow/studies/avalanches.py on synthetic runs: the avalanche sizes between clogs (merged breaks,
the cut first and last avalanches), the exact interval of <s>, the exponential form's test, Janda's fit of <s>
against D/d, the sizing, the lapse tail only above the minimum, and the runs as the sweeps' values.

    python3 -m unittest -v test_avalanches        (from tests/python; CTest runs it: tests/python/CMakeLists.txt)
"""

import json
import math
import os
import sys
import tempfile
import unittest

import numpy as np
from scipy import stats

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path[:0] = [os.path.join(ROOT, "workflow", d) for d in ("", "scripts")]
from pipeline import config as pconfig  # noqa: E402
from studies import avalanches as av  # noqa: E402

BLOCK = {"level": 0.95, "target_clogs": 100, "budget_core_min": 1.5, "seed": 1, "replicates": 499, "alpha": 0.05,
         "tmin_factor": 5, "burst_factor": 5}


class Sizes(unittest.TestCase):
    def test_exits_between_clogs_and_the_cut_ends(self):
        exits = [1, 2, 3, 5, 6, 7, 8, 10, 11, 20, 21]
        clogs = [(3, 5 - 0.5), (8, 9.5), (11, 13)]  # (start = the last exit, break)
        complete, cut, n = av.sizes(exits, clogs, (0, 30))
        # 5, 6, 7, 8 between the first and second break; 10, 11 between the second and third
        self.assertEqual(complete, [4, 2])
        self.assertEqual(n, 3)
        self.assertEqual(cut, 2)  # 1, 2, 3 before the first clog; 20, 21 after the last

    def test_breaks_without_an_exit_between_them_are_one_clog(self):
        exits = [1, 2, 4, 5, 6]
        clogs = [(2, 3.0), (3.0, 3.5), (6, 7)]  # the second break follows the first with no exit: one arrest
        complete, cut, n = av.sizes(exits, clogs, (0, 10))
        self.assertEqual((complete, n), ([3], 2))
        self.assertEqual(cut, 1)  # nothing after the last clog in the window

    def test_only_clogs_that_start_in_the_window(self):
        exits = [1, 2, 4, 5, 7, 8, 9]
        clogs = [(2, 3), (5, 6), (9, 10)]
        complete, cut, n = av.sizes(exits, clogs, (3.5, 8.5))
        self.assertEqual((complete, n, cut), ([], 1, 2))  # one clog (at 5) in the window: no complete avalanche
        self.assertEqual(av.sizes(exits, [], (0, 10)), ([], 1, 0))  # no clog: the whole window is cut


class MeanAndForm(unittest.TestCase):
    def test_mean_interval_is_exact_for_exponential_sizes(self):
        rng = np.random.default_rng(4)
        hits, trials = 0, 400
        for _ in range(trials):
            t = av.mean_interval(rng.exponential(20.0, 15), 0.95)
            hits += t["lo"] <= 20.0 <= t["hi"]
            self.assertGreater(t["lo"], 0)
        self.assertGreater(hits / trials, 0.92)
        self.assertLess(hits / trials, 0.98)
        self.assertIsNone(av.mean_interval([], 0.95)["mean"])

    def test_geometric_sizes_fit_and_others_do_not(self):
        rng = np.random.default_rng(5)
        ps = [av.exp_fit(stats.geom.rvs(1 / 30, size=200, random_state=rng), 199, rng)[1] for _ in range(20)]
        self.assertLess(np.mean(np.array(ps) < 0.05), 0.25)  # about 5 % rejections under the null
        narrow = np.round(rng.normal(30, 3, 200)).astype(int)  # sizes all about 30: not exponential
        self.assertLess(av.exp_fit(narrow, 199, rng)[1], 0.01)
        self.assertTrue(math.isnan(av.exp_fit([3, 4], 199, rng)[1]))  # fewer than MIN_SIZES: no test

    def test_janda_growth_fit_recovers_C(self):
        A, C = 2.0, 0.3
        pts = [{"D_over_d": D, "s_mean": A * math.exp(C * D * D), "avalanches": 100,
                "s_se": A * math.exp(C * D * D) / 10} for D in (2.5, 3, 3.5, 4)]
        ft = av.growth_fit(pts, 0.95)
        self.assertAlmostEqual(ft["C"], C, places=9)
        self.assertAlmostEqual(ft["A"], A, places=6)
        self.assertLess(ft["C_lo"], C)
        self.assertGreater(ft["C_hi"], C)
        self.assertEqual((ft["widths"], ft["dof"]), (4, 2))
        self.assertTrue(math.isnan(av.growth_fit(pts[:1], 0.95)["C"]))

    def test_poisson_bound_without_clogs(self):
        self.assertAlmostEqual(av.rate_bound(0, 100.0, 0.95), -math.log(0.05) / 100.0, places=9)


def write_run(folder, exits, clogs, window, sim_time, wall):
    os.makedirs(folder)
    with open(os.path.join(folder, "summary.json"), "w") as fh:
        json.dump({"status": "ok", "sim_time": sim_time, "wall_seconds": wall, "window_start": window[0],
                   "window_end": window[1], "evacuation_time": None}, fh)
    with open(os.path.join(folder, "scene.yaml"), "w") as fh:
        fh.write("bunker: {settle_time: 1.0}\nmeasure: {clog_time: 15.0, clog_break: 2.0}\n")
    with open(os.path.join(folder, "exits.csv"), "w") as fh:
        fh.write("t,id,x\n" + "".join(f"{t},{i},0\n" for i, t in enumerate(exits)))
    with open(os.path.join(folder, "clogs.csv"), "w") as fh:
        fh.write("start,break,removed,restart\n" + "".join(f"{a},{b},3,\n" for a, b in clogs))
    return os.path.join(folder, "summary.json")


class Study(unittest.TestCase):
    def _runs(self, tmp, mean, n_clogs, seed):
        """One run of n_clogs geometric avalanches of the given mean, exits 0.1 s apart, clogs of 2 s."""
        rng = np.random.default_rng(seed)
        t, exits, clogs = 2.0, [], []
        for _ in range(n_clogs + 1):
            for _ in range(stats.geom.rvs(1 / mean, random_state=rng)):
                t += 0.1
                exits.append(t)
            clogs.append((t, t + 2.0))
            t += 2.3
        folder = os.path.join(tmp, f"data/runs/avalanches/m/D~3/seed~{seed}")
        return write_run(folder, exits, clogs, (1.5, t + 1), t + 1, (t + 1) / 10)

    def test_points_and_sizing(self):
        with tempfile.TemporaryDirectory() as tmp:
            paths = [self._runs(tmp, 12.0, 60, s) for s in (1, 2)]
            pts = [{"model": "m", "D_over_d": 3.0, "seed": s, "dir": os.path.dirname(p)} for s, p in zip((1, 2), paths)]
            rows = av.read(pts, paths)
            (p,), ccdf = av.summarise(rows, BLOCK, 50)
        self.assertEqual(p["runs"], 2)
        self.assertEqual(p["avalanches"], sum(len(r["sizes"]) for r in rows))
        self.assertEqual(p["clogs"], p["avalanches"] + 2)  # each run: n clogs give n - 1 complete avalanches
        self.assertLess(p["s_lo"], 12.0)
        self.assertGreater(p["s_hi"], 12.0)
        self.assertGreater(p["p_exp"], 0.01)
        self.assertTrue(p["reached"])  # 122 clogs
        # the sizing: the clog rate and the cost per simulated s (wall / sim = 1/10) give the core-hours
        rate = p["clogs"] / p["window"]
        self.assertAlmostEqual(p["need_core_h"], 100 / rate * 0.1 / 3600, places=9)
        self.assertEqual(p["tail"], "too few lapses")  # lapses 0.1 s apart: no tail above 5 x the median
        self.assertIsNone(p["alpha"])
        self.assertAlmostEqual(ccdf[0]["ccdf"], 1.0)


class Runs(unittest.TestCase):
    def test_a_model_is_its_sweep_s_run_with_the_breaker(self):
        cfg = pconfig.load(os.path.join(ROOT, "config", "ci.yaml"), os.path.join(ROOT, "config", "base.yaml"))
        cfg["published"] = os.path.join(ROOT, cfg["published"])
        pts = av.points(cfg)
        b = cfg["avalanches"]
        self.assertEqual(len(pts), sum(len(av.grid(b, m)["D_over_d"]) * len(av.sweeps.seeds(av.grid(b, m)))
                                       for m in b["models"]))
        p = next(p for p in pts if p["model"] == "granular-mu0.5")
        keys = p["run"].sets
        self.assertEqual(keys["contact.mu"], 0.5)
        self.assertGreater(float(keys["measure.clog_break"]), 0)  # the experiment's clog breaker
        self.assertAlmostEqual(keys["bunker.exit_width"], p["D_over_d"] * 0.36)
        self.assertEqual(keys["measure.window"], b["set"]["measure.window"])  # the block's set after the sweep's
        self.assertTrue(p["dir"].startswith("data/runs/avalanches/granular-mu0.5/D~"))


if __name__ == "__main__":
    unittest.main()
