"""The design step (workflow/pipeline/design.py, tools/design.py) on synthetic runs with known variance per
seed and per second of window: the estimates recover them, the allocation reaches its target standard error
at the least cost, and the tool sizes, refuses over budget and skips misfit-bound claims."""

import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(ROOT, "workflow"))
from pipeline import design  # noqa: E402


def synthetic(rng, s_b, s_T, T, seeds, points=5, q=10.0, c1=2.0, lead=8.0, blocks=8):
    """Runs whose relative Q scatters by s_b between seeds and s_T / sqrt(T) within a window T; each run's
    block error is its own estimate of the latter (from `blocks` block means)."""
    runs = []
    for p in range(points):
        for _ in range(seeds):
            mu = q * (1 + p) * (1 + rng.normal(0, s_b))
            b = rng.normal(mu, mu * s_T / math.sqrt(T / blocks), blocks)
            runs.append({"point": p, "Q": float(b.mean()), "Q_stderr": float(b.std(ddof=1) / math.sqrt(blocks)),
                         "T": T, "wall_seconds": c1 * (T + lead), "sim_time": T + lead})
    return runs


class Estimate(unittest.TestCase):
    def test_recovers_the_variances_and_the_cost(self):
        rng = np.random.default_rng(5)
        est = design.estimate(synthetic(rng, 0.03, 0.4, 40.0, seeds=40, points=8))
        self.assertAlmostEqual(est["s_T2"], 0.16, delta=0.02)
        self.assertAlmostEqual(math.sqrt(est["s_b2"]), 0.03, delta=0.006)
        self.assertAlmostEqual(est["c1"], 2.0)
        self.assertAlmostEqual(est["c0"], 16.0)
        self.assertEqual((est["points"], est["n"], est["T"]), (8, 40, 40.0))

    def test_no_seed_variance_is_floored_at_zero(self):
        est = design.estimate(synthetic(np.random.default_rng(2), 0.0, 0.4, 40.0, seeds=30))
        self.assertLess(est["s_b2"], 2e-4)
        self.assertGreaterEqual(est["s_b2"], 0.0)


class Allocate(unittest.TestCase):
    est = {"s_b2": 0.02 ** 2, "s_T2": 0.3 ** 2, "c0": 16.0, "c1": 2.0, "T": 20.0, "points": 4}

    def test_the_window_is_the_two_stage_optimum(self):
        n, T, hours = design.allocate(self.est, 0.005, min_seeds=1)
        self.assertAlmostEqual(T, math.sqrt(16.0 * 0.09 / (2.0 * 0.0004)))
        self.assertGreaterEqual(T, 20.0)
        var = (self.est["s_b2"] + self.est["s_T2"] / T) / n
        self.assertLessEqual(math.sqrt(var), 0.005)

        def cost(T):   # the least seeds at window T, as a real number, times a run's cost
            return (self.est["s_b2"] + self.est["s_T2"] / T) / 0.005 ** 2 * (16.0 + 2.0 * T)
        self.assertLessEqual(cost(T), cost(0.8 * T))
        self.assertLessEqual(cost(T), cost(1.25 * T))
        self.assertAlmostEqual(hours, 4 * n * (16.0 + 2.0 * T) / 3600)

    def test_the_window_is_capped_and_floored(self):
        self.assertEqual(design.allocate(self.est, 0.005, max_window=30.0)[1], 30.0)
        flat = dict(self.est, s_b2=0.0)
        self.assertEqual(design.allocate(flat, 0.005, max_window=120.0)[1], 120.0)
        self.assertEqual(design.allocate(dict(self.est, s_b2=1.0), 0.5)[1], 20.0)   # never below the pilot's

    def test_the_design_reaches_its_target_on_fresh_runs(self):
        rng = np.random.default_rng(9)
        est = design.estimate(synthetic(rng, 0.02, 0.3, 20.0, seeds=6, points=6))
        n, T, _ = design.allocate(est, 0.004, max_window=200.0)
        means = [np.mean([r["Q"] for r in synthetic(rng, 0.02, 0.3, T, seeds=n, points=1)]) for _ in range(300)]
        self.assertLess(np.std(means) / 10.0, 0.004 * 1.25)   # within the pilot's estimation error

    def test_seeds_for_an_observed_effect_have_their_power(self):
        rng = np.random.default_rng(4)
        a, b = rng.normal(11.0, 1.0, 400), rng.normal(10.0, 1.0, 400)   # a pilot that knows the effect well
        n = design.seeds_for_effect(a, b, 0.05, 0.8)
        self.assertTrue(11 <= n <= 15, n)                                 # 2 (1.645 + 0.842)^2 = 12.4, t a little more
        from scipy import stats
        hits = sum(stats.ttest_ind(rng.normal(11.0, 1.0, n), rng.normal(10.0, 1.0, n), equal_var=False,
                                   alternative="greater").pvalue < 0.05 for _ in range(2000))
        self.assertAlmostEqual(hits / 2000, 0.8, delta=0.04)
        self.assertIsNone(design.seeds_for_effect(b, a, 0.05, 0.8))       # no rise: nothing to size

    def test_seeds_only(self):
        self.assertEqual(design.seeds_only(5, 4.0), 20)
        self.assertEqual(design.seeds_only(2, 0.1), 3)


class Tool(unittest.TestCase):
    def pilot(self, d, precision):
        data = os.path.join(d, "data")
        os.makedirs(data)
        rng = np.random.default_rng(1)
        cols = ["value", "D_over_d", "status", "Q", "Q_stderr", "window_start", "window_end", "wall_seconds", "sim_time"]
        for exp in ("fig2a", "fig2b", "fig2c", "pedexp", "table1"):
            runs = synthetic(rng, 0.02, 0.3, 25.0, seeds=3, points=3)
            with open(os.path.join(data, f"{exp}_runs.csv"), "w") as fh:
                fh.write(",".join(cols) + "\n")
                for r in runs:
                    fh.write(f"v,{4 + r['point']},ok,{r['Q']},{r['Q_stderr']},8,33,{r['wall_seconds']},{r['sim_time']}\n")
            with open(os.path.join(data, f"{exp}.csv"), "w") as fh:
                model = "pedestrian" if exp == "pedexp" else "granular"
                fh.write(f"value,model,profile,git_commit\nv,{model},quick,abc123\n")
            with open(os.path.join(data, f"{exp}_fit.json"), "w") as fh:
                json.dump({"fits": []}, fh)
        with open(os.path.join(data, "claims.json"), "w") as fh:
            json.dump({c: {"precision": p} for c, p in precision.items()}, fh)
        return d

    def test_sizes_refuses_and_skips(self):
        pr = {"C1": {"status": "misfit-bound", "reached": 0.5, "needed": 0.2},
              "C2": {"status": "needs more runs", "reached": 0.2, "needed": 0.1, "seeds": 3},
              "C4": {"status": "needs more runs", "reached": 5.0, "needed": 0.05, "seeds": 3},
              "C8": {"status": "needs more runs", "reached": 0.1, "needed": 0.05, "seeds": 3, "core_hours": 0.01}}
        with tempfile.TemporaryDirectory() as d:
            self.pilot(d, pr)
            out = os.path.join(d, "design.yaml")
            r = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "design.py"), "--pilot", d,
                                "--profile", "config/quick.yaml", "--out", out], capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            import yaml
            with open(out) as fh:
                o = yaml.safe_load(fh)
        rows = {x["claim"]: x for x in o["design"]["claims"]}
        self.assertTrue(rows["C1"]["decision"].startswith("not sized"))
        self.assertEqual(rows["C2"]["decision"], "sized")
        self.assertTrue(rows["C4"]["decision"].startswith("would need"))
        self.assertNotIn("fig2c", o["experiments"])          # the claim over budget sizes nothing
        self.assertGreaterEqual(o["experiments"]["fig2a"]["seeds"], 3)
        self.assertEqual(o["helbing"]["seeds"], 12)            # 3 x (0.1 / 0.05)^2
        self.assertEqual(o["design"]["pilot"]["commit"], "abc123")


if __name__ == "__main__":
    unittest.main()


class Obstacles(unittest.TestCase):
    def test_rate_ratio_seeds_find_a_halving_with_the_stated_power(self):
        # Poisson clogs at c per seed and c / 2 with an obstacle: the exact conditional binomial test at the
        # seeds the formula gives rejects in about `power` of the experiments
        from scipy import stats
        rng = np.random.default_rng(3)
        c, alpha, power = 2.8, 0.005, 0.8
        n = design.seeds_for_rate_ratio(c, 0.5, alpha, power)
        hits = 0
        for _ in range(2000):
            k0, k = rng.poisson(n * c), rng.poisson(n * c / 2)
            hits += stats.binomtest(k, k + k0, 0.5, alternative="less").pvalue < alpha
        self.assertGreater(hits / 2000, power - 0.06)
        self.assertLess(hits / 2000, power + 0.06)
        self.assertIsNone(design.seeds_for_rate_ratio(0.0, 0.5, alpha, power))

    def test_fund_raises_the_cheapest_needs_within_the_budget(self):
        cost = lambda m, n: n * {"a": 0.01, "b": 0.1}[m]
        n, funded, left = design.fund({"a": 5, "b": 5}, [("a", 3, 100), ("a", 5, 20), ("b", 3, 10)], cost, 1.6)
        # a to 20 costs 0.15 more, b to 10 0.5 more, a to 100 0.8 more than at 20: 0.2 + 1.0 = 1.2, then 2.0 > 1.6
        self.assertEqual(n, {"a": 20, "b": 10})
        self.assertEqual([x[:3] for x in funded], [("a", 5, 20), ("b", 3, 10)])
        self.assertEqual(left[0][:3], ("a", 3, 100))
        self.assertAlmostEqual(left[0][3], 2.0)
