"""The claims' precision (workflow/pipeline/claims/precision.py) on synthetic data with known variance: the
smallest detectable difference has its power, TOST's interval its coverage, the cost scales as 1/sqrt(seeds),
a rejected form is misfit-bound, and a rejected but close form is judged on its exponent."""

import math
import os
import sys
import unittest

import numpy as np
from scipy import stats

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "workflow"))
from pipeline.claims import common, exponents, precision  # noqa: E402

TELL = (1.5, 1.9)


class Detectable(unittest.TestCase):
    def test_a_difference_of_that_size_is_found_with_the_stated_power(self):
        rng = np.random.default_rng(7)
        sigma, n, alpha, power = 1.0, 10, 0.05, 0.8
        for dof, lo, hi in ((2 * n - 2, power - 0.025, power + 0.025), (None, power - 0.07, power)):
            d = precision.detectable(sigma * math.sqrt(2 / n), alpha, power, dof=dof)
            hits = 0
            for _ in range(4000):
                a, b = rng.normal(d, sigma, n), rng.normal(0, sigma, n)
                hits += stats.ttest_ind(a, b, alternative="greater").pvalue < alpha
            self.assertTrue(lo <= hits / 4000 <= hi, (dof, hits / 4000))   # the normal form is optimistic

    def test_two_sided_needs_more(self):
        self.assertGreater(precision.detectable(1, 0.05, 0.8, 2), precision.detectable(1, 0.05, 0.8, 1))


class Tost(unittest.TestCase):
    def test_the_90_percent_interval_covers_the_true_difference(self):
        rng = np.random.default_rng(3)
        cover = 0
        for _ in range(2000):
            a, b = rng.normal(10.0, 0.5, 8), rng.normal(10.0, 0.5, 8)
            hw = precision.tost_halfwidth(a, b, 0.05) * 0.5 * (a.mean() + b.mean())
            cover += abs(a.mean() - b.mean()) <= hw
        self.assertAlmostEqual(cover / 2000, 0.90, delta=0.02)

    def test_one_seed_has_no_estimate(self):
        self.assertTrue(math.isnan(precision.tost_halfwidth([1.0], [1.0, 2.0], 0.05)))


class Shares(unittest.TestCase):
    def test_the_worst_of_the_best_share(self):
        self.assertEqual(precision.at_share([0.1, 0.5, 0.2, 0.3, 0.4], 0.8), 0.4)
        self.assertEqual(precision.at_share([0.1, 0.5, 0.2, 0.3, 0.4], 1.0), 0.5)
        self.assertTrue(math.isnan(precision.at_share([math.nan], 0.8)))


class Cost(unittest.TestCase):
    def test_seeds_scale_with_the_square_of_the_ratio(self):
        k, n, h, st = precision.cost(0.2, 0.1, 5, 1.5)
        self.assertEqual((k, n, h, st), (4.0, 20, 6.0, "needs more runs"))
        self.assertEqual(precision.cost(0.05, 0.1, 5, 1.5)[3], "reached")
        self.assertEqual(precision.cost(0.3, 0.1, 5, 1.5, misfit=True)[3], "misfit-bound")
        self.assertEqual(precision.cost(math.nan, 0.1, 5, 1.5)[3], "no estimate")

    def test_c2_sizes_the_cheaper_of_equivalence_and_difference_at_the_observed_difference(self):
        # widths 4 % apart with SD 1 % of Q: at n seeds TOST's interval ends at 0.04 + hw, and the factor brings
        # hw to margin - 0.04; a width 12 % apart can only be shown different beyond the 10 % margin
        rng = np.random.default_rng(5)
        a = {x: 100 + rng.normal(0, 1, 6) for x in (3, 4, 5)}
        b = {3: a[3] - 4, 4: a[4] - 4, 5: a[5] - 12}
        rel = lambda x: abs(a[x].mean() - b[x].mean()) / (0.5 * (a[x].mean() + b[x].mean()))
        hw = {x: precision.tost_halfwidth(a[x], b[x], 0.05) for x in a}
        reached, k = precision.c2({"0.25": a, "0.5": b}, ["0.25", "0.5"], 0.05, 0.6, 0.1)
        self.assertAlmostEqual(reached, sorted(rel(x) + hw[x] for x in a)[1])
        k_eq = max((hw[x] / (0.1 - rel(x))) ** 2 for x in (3, 4))        # 2 of 3 widths equivalent
        se, dof = precision.welch_se(a[5], b[5])
        hw5 = stats.t.ppf(0.975, dof) * se / (0.5 * (a[5].mean() + b[5].mean()))
        k_diff = (hw5 / (rel(5) - 0.1)) ** 2
        self.assertAlmostEqual(k, k_eq)          # failing 60 % needs 2 widths different: only one can be
        # all three must be equivalent: impossible at 12 %; the failure needs only the one width
        self.assertAlmostEqual(precision.c2({"0.25": a, "0.5": b}, ["0.25", "0.5"], 0.05, 1.0, 0.1)[1], k_diff)
        self.assertEqual(precision.cost(0.2, 0.1, 5, 1.0, factor=math.inf)[3], "difference-bound")
        self.assertEqual(precision.cost(0.2, 0.1, 5, 1.0, factor=9.0)[:2], (9.0, 45))

    def test_the_design_reaches_its_target_on_synthetic_runs(self):
        # runs whose Q has a known seed-to-seed SD: the pilot's reached precision, scaled by the cost's factor,
        # lands on the target when the experiment is rerun at the seeds it asks for
        rng = np.random.default_rng(11)
        q, sd, pilot, target = 10.0, 0.8, 3, 0.05
        se = lambda n: sd * math.sqrt(2 / n)
        reached = precision.detectable(se(pilot), 0.05, 0.8) / q
        _, n, _, _ = precision.cost(reached, target, pilot, 1.0)
        runs = [np.std(rng.normal(q, sd, n), ddof=1) for _ in range(200)]
        rerun = precision.detectable(float(np.mean(runs)) * math.sqrt(2 / n), 0.05, 0.8) / q
        self.assertLessEqual(rerun, target * 1.05)
        self.assertGreater(rerun, target * 0.85)


def fit(beta, ci, chi2=1.0, dof=5, rms=0.0):
    return {"converged": True, "beta": beta, "beta_ci_cov": ci, "chi2": chi2, "dof": dof, "rms_rel": rms}


class Exponents(unittest.TestCase):
    def test_a_rejected_form_is_misfit_bound(self):
        forms = [{"power": fit(1.5, [1.4, 1.6])}, {"power": fit(1.6, [1.2, 2.0], chi2=60.0, dof=5)}]
        hw, rejected = precision.exponents(forms, "power", 0.05)
        self.assertAlmostEqual(hw, 0.4)
        self.assertTrue(rejected)
        hw, rejected = precision.exponents([{"power": fit(1.6, [1.2, 2.0], chi2=6.0, dof=5)}], "power", 0.05)
        self.assertFalse(rejected)   # chi2/dof > 1 but not rejected: noise, which more runs shrink

    def test_a_rejected_but_close_form_is_judged_on_its_exponent(self):
        close = fit(1.55, [1.45, 1.65], chi2=60.0, dof=5, rms=0.005)
        far = fit(1.55, [1.45, 1.65], chi2=60.0, dof=5, rms=0.03)
        self.assertEqual(exponents.exponent_part(close, 1.4, 1.7, 0.6, 0.05, TELL, 0.01)[0], common.HOLDS)
        self.assertEqual(exponents.exponent_part(far, 1.4, 1.7, 0.6, 0.05, TELL, 0.01)[0], common.FAILS)

    def test_rms_residual_of_a_form(self):
        f = {"converged": True, "model": "power", "C": 2.0, "beta": 1.5, "k": 0}
        pts = [(x, 2.0 * x ** 1.5 * (1 + e)) for x, e in ((4, 0.01), (6, -0.01), (8, 0.01))]
        self.assertAlmostEqual(common.rms_relative(f, pts), 0.01, places=6)
        j = {"converged": True, "model": "janda", "C": 1.0, "beta": 1.5, "a1": 0.5, "a2": 1.0}
        self.assertAlmostEqual(common.form_value(j, 2.0), (1 - 0.5 * math.exp(-1)) * 2 ** 1.5)


if __name__ == "__main__":
    unittest.main()
