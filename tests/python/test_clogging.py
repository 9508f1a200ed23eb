"""Tests of workflow/pipeline/clogging.py: the power-law MLE on synthetic Pareto samples of known
alpha, the censoring rule of the last lapse, the Kaplan-Meier CCDF and the burst counting.

    python3 -m unittest -v test_clogging        (from tests/python; CTest runs it: tests/python/CMakeLists.txt)
"""

import json
import os
import sys
import tempfile
import unittest

import numpy as np
from scipy import stats

sys.path[:0] = [os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "workflow", d) for d in ("", "scripts")]
from pipeline import clogging  # noqa: E402


def pareto(alpha, tmin, n, rng):
    """n samples of the continuous power law p(x) ~ x^-alpha, x >= tmin (inverse transform)."""
    return tmin * (1 - rng.random(n)) ** (-1 / (alpha - 1))


class PowerLawMLE(unittest.TestCase):
    def test_recovers_alpha_within_its_interval(self):
        rng = np.random.default_rng(7)
        for alpha in (1.5, 2.0, 2.5, 3.5):
            x = pareto(alpha, 0.4, 3000, rng)
            fit = clogging.power_law_mle(x, np.array([]), 0.4, 0.95)
            self.assertEqual(fit["n_tail"], 3000)
            self.assertLessEqual(fit["alpha_lo"], alpha, fit)
            self.assertGreaterEqual(fit["alpha_hi"], alpha, fit)
            self.assertLess(fit["alpha_hi"] - fit["alpha_lo"], 0.15 * alpha)

    def test_agrees_with_scipy_pareto_fit(self):
        # without censoring the estimate is scipy's Pareto MLE with the scale fixed at tmin: alpha = b + 1
        x = pareto(2.7, 1.0, 500, np.random.default_rng(3))
        b, _, _ = stats.pareto.fit(x, floc=0, fscale=1.0)
        self.assertAlmostEqual(clogging.power_law_mle(x, np.array([]), 1.0, 0.95)["alpha"], b + 1, places=6)

    def test_interval_coverage(self):
        # the interval's coverage over many samples is its level (95 %), not much more nor less
        rng = np.random.default_rng(11)
        hits = 0
        trials = 400
        for _ in range(trials):
            fit = clogging.power_law_mle(pareto(2.2, 1.0, 30, rng), np.array([]), 1.0, 0.95)
            hits += fit["alpha_lo"] <= 2.2 <= fit["alpha_hi"]
        self.assertGreater(hits / trials, 0.91)
        self.assertLess(hits / trials, 0.99)

    def test_only_the_tail_counts(self):
        rng = np.random.default_rng(5)
        x = np.concatenate([rng.uniform(0.01, 1.0, 5000), pareto(2.5, 1.0, 2000, rng)])
        fit = clogging.power_law_mle(x, np.array([]), 1.0, 0.95)
        self.assertGreaterEqual(fit["n_tail"], 2000)
        self.assertLessEqual(fit["alpha_lo"], 2.5)
        self.assertGreaterEqual(fit["alpha_hi"], 2.5)


class MinimumTail(unittest.TestCase):
    """No exponent below the config's clogging.min_tail: a set with fewer uncensored tail lapses gets none (no
    alpha, no interval, no fitted CCDF, verdict 'too few lapses'); one with more gets it, near the true alpha."""

    MIN_TAIL = 50  # config/base.yaml's clogging.min_tail

    def _set(self, n, alpha, seed):
        # pure Pareto lapses from 1 s: above any Delta t_min >= 1 still a power law of the same alpha
        lapses = pareto(alpha, 1.0, n, np.random.default_rng(seed))
        times = np.cumsum(lapses)
        return [{"status": "ok", "times": times, "lapses": np.diff(times), "censored": None, "broken": []}]

    def test_fewer_tail_lapses_than_the_minimum_get_no_exponent(self):
        runs = self._set(80, 2.5, 1)  # tmin = the median: about 40 lapses in the tail
        res, km = clogging.analyse("x", runs, 1.0, 5, 0.95, self.MIN_TAIL)
        self.assertGreater(res["n_tail"], 10)  # the old hard-coded minimum would have fitted it
        self.assertLess(res["n_tail"], self.MIN_TAIL)
        self.assertIsNone(res["alpha"])
        self.assertIsNone(res["alpha_lo"])
        self.assertEqual(res["verdict"], "too few lapses")
        self.assertTrue(all(row[3] == "" for row in clogging.ccdf_rows("x", res, km)))  # the CCDF alone

    def test_more_tail_lapses_get_an_exponent_near_the_true_one(self):
        for alpha, seed in ((1.7, 2), (2.6, 3)):
            res, km = clogging.analyse("x", self._set(3000, alpha, seed), 1.0, 5, 0.95, self.MIN_TAIL)
            self.assertGreaterEqual(res["n_tail"], self.MIN_TAIL)
            self.assertLessEqual(res["alpha_lo"], alpha, res)
            self.assertGreaterEqual(res["alpha_hi"], alpha, res)
            self.assertLess(abs(res["alpha"] - alpha), 0.15 * (alpha - 1))
            self.assertEqual(res["verdict"], "clogged" if alpha < 2 else "flowing")
            self.assertTrue(any(row[3] != "" for row in clogging.ccdf_rows("x", res, km)))

    def test_the_minimum_is_the_config_s(self):
        import yaml
        with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "config", "base.yaml")) as fh:
            self.assertEqual(yaml.safe_load(fh)["clogging"]["min_tail"], self.MIN_TAIL)


class Censoring(unittest.TestCase):
    def test_censored_mle_recovers_alpha_and_dropping_them_biases_it(self):
        # lapses beyond c are only known to exceed c (a run stopped c after its last exit)
        rng = np.random.default_rng(2)
        alpha, c = 1.8, 20.0
        x = pareto(alpha, 1.0, 4000, rng)
        seen, cens = x[x < c], np.full(int(np.sum(x >= c)), c)
        self.assertGreater(len(cens), 100)
        fit = clogging.power_law_mle(seen, cens, 1.0, 0.95)
        self.assertLessEqual(fit["alpha_lo"], alpha, fit)
        self.assertGreaterEqual(fit["alpha_hi"], alpha, fit)
        self.assertEqual(fit["n_tail_censored"], len(cens))
        naive = clogging.power_law_mle(seen, np.array([]), 1.0, 0.95)
        self.assertGreater(naive["alpha_lo"], alpha)  # leaving them out makes the tail look too steep

    def _run(self, folder, exits, status, sim_time, evacuation_time):
        os.makedirs(folder)
        with open(os.path.join(folder, "summary.json"), "w") as fh:
            json.dump({"status": status, "sim_time": sim_time, "evacuation_time": evacuation_time}, fh)
        with open(os.path.join(folder, "scene.yaml"), "w") as fh:
            fh.write("bunker: {settle_time: 3.0}\nmeasure: {clog_time: 10.0}\n")
        with open(os.path.join(folder, "exits.csv"), "w") as fh:
            fh.write("t,id,x\n" + "".join(f"{t},{i},0\n" for i, t in enumerate(exits)))
        return os.path.join(folder, "summary.json")

    def test_last_lapse_of_a_stopped_run_is_censored(self):
        with tempfile.TemporaryDirectory() as tmp:
            clogged = clogging.read_run(self._run(os.path.join(tmp, "data/runs/x/seed~1"), [4.0, 4.5, 6.0],
                                                  "clogged", 16.0, None))
            # times from the opening (3 s): lapses 0.5, 1.5; the run stopped 10 s after the last exit
            np.testing.assert_allclose(clogged["lapses"], [0.5, 1.5])
            self.assertAlmostEqual(clogged["censored"], 10.0)
            self.assertEqual(clogged["set"], "x")
            evacuated = clogging.read_run(self._run(os.path.join(tmp, "data/runs/x/seed~2"), [4.0, 5.0],
                                                    "ok", 5.0, 2.0))
            self.assertIsNone(evacuated["censored"])  # everyone left: no lapse is cut short


class CCDFAndBursts(unittest.TestCase):
    def test_kaplan_meier_without_censoring_is_the_empirical_ccdf(self):
        x = np.array([3.0, 1.0, 2.0, 2.0, 5.0])
        vals, surv = clogging.kaplan_meier(x, np.array([]))
        np.testing.assert_allclose(vals, [1, 2, 2, 3, 5])
        # P(X >= x) at each value: 5/5, 4/5 (first of the tie), ..., 1/5
        np.testing.assert_allclose(surv, [1.0, 0.8, 0.6, 0.4, 0.2])

    def test_kaplan_meier_with_censoring(self):
        vals, surv = clogging.kaplan_meier(np.array([1.0, 3.0]), np.array([2.0]))
        np.testing.assert_allclose(vals, [1, 3])
        # after the event at 1, S = 2/3; the lapse censored at 2 leaves S as it is but leaves the risk set
        np.testing.assert_allclose(surv, [1.0, 2 / 3])

    def test_bursts_between_long_lapses(self):
        run = {"times": np.array([0.1, 0.2, 0.3, 5.0, 5.1, 20.0]), "censored": 12.0}
        self.assertEqual(clogging.bursts(run, 1.0), ([3, 2, 1], []))  # a clog ends the last burst
        run["censored"] = 0.5  # the run ended at its window, not on a long lapse: the last one is cut
        self.assertEqual(clogging.bursts(run, 1.0), ([3, 2], [1]))
        run["censored"] = None  # everyone left
        self.assertEqual(clogging.bursts(run, 1.0), ([3, 2], [1]))
        self.assertEqual(clogging.bursts({"times": np.array([]), "censored": None}, 1.0), ([], []))


if __name__ == "__main__":
    unittest.main()
