"""Tests of the statistical verdicts of workflow/scripts/claims.py (issue 15, item 6): each test
builds data on which the previous rule (retired; in the history up to f1699d4) and the revised one
disagree, or checks a revised rule's error rate.

    python3 -m unittest -v test_claims        (from tests/python; CTest runs it: tests/python/CMakeLists.txt)
"""

import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "workflow", "scripts"))
import claims  # noqa: E402
import forces  # noqa: E402

TELL = (1.5, 1.9)


def fit(beta, ci, chi2=1.0, dof=3, converged=True, message=""):
    return {"converged": converged, "message": message, "beta": beta, "beta_ci_cov": ci,
            "beta_ci_boot": ci, "chi2": chi2, "dof": dof}


class Combine(unittest.TestCase):
    def test_verdicts(self):
        H, F, I, U, N = claims.HOLDS, claims.FAILS, claims.INCONCLUSIVE, claims.UNTESTABLE, claims.NOT_TESTED
        self.assertEqual(claims.combine([H, H]), "reproduced")
        self.assertEqual(claims.combine([H, F]), "partly")
        self.assertEqual(claims.combine([F, I]), "not reproduced")
        self.assertEqual(claims.combine([H, I]), "inconclusive")
        self.assertEqual(claims.combine([H, U, I]), "untestable")
        self.assertEqual(claims.combine([N, N]), "not tested")
        self.assertEqual(claims.combine([]), "not tested")


class Exponents(unittest.TestCase):
    def test_interval_that_cannot_tell_3_2_from_1_9_is_inconclusive(self):
        wide = fit(1.7, [1.45, 1.95])  # 0.5 wide: the previous rule (<= 0.6) called it conclusive
        self.assertEqual(claims.exponent_part(wide, 1.4, 1.7, 0.6, 0.05, TELL)[0], claims.INCONCLUSIVE)
        narrow = fit(1.55, [1.45, 1.65])
        self.assertEqual(claims.exponent_part(narrow, 1.4, 1.7, 0.6, 0.05, TELL)[0], claims.HOLDS)
        above = fit(2.0, [1.85, 2.15])
        self.assertEqual(claims.exponent_part(above, 1.4, 1.7, 0.6, 0.05, TELL)[0], claims.FAILS)

    def test_chi2_rejection_fails_the_form(self):
        bad = fit(1.55, [1.45, 1.65], chi2=30.0, dof=3)  # p ~ 1e-6
        self.assertEqual(claims.exponent_part(bad, 1.4, 1.7, 0.6, 0.05, TELL)[0], claims.FAILS)
        self.assertLess(claims.chi2_p(bad), 1e-5)

    def test_refused_fit_is_not_tested_and_failed_fit_counts(self):
        refused = fit(0, None, converged=False, message="refused: no degrees of freedom (3 points for 3 parameters)")
        self.assertEqual(claims.exponent_part(refused, 1.4, 1.7, 0.6, 0.05, TELL)[0], claims.NOT_TESTED)
        series = [("e", "a", "granular", {"power": refused, "beverloo": refused})]
        self.assertEqual(claims.judge_c1(series, 1.4, 1.7, 0.6, 0.05, TELL)["verdict"], "not tested")
        failed = fit(0, None, converged=False, message="Levenberg-Marquardt status 5")
        self.assertEqual(claims.exponent_part(failed, 1.4, 1.7, 0.6, 0.05, TELL)[0], claims.INCONCLUSIVE)

    def test_c7_does_not_pass_on_the_converged_subset(self):
        good = fit(1.9, [1.8, 2.0])
        failed = fit(0, None, converged=False, message="Levenberg-Marquardt status 5")
        ped = [("pedexp", "1.1", "pedestrian", {"power": good, "beverloo": failed}),
               ("pedexp", "2", "pedestrian", {"power": failed, "beverloo": failed})]
        self.assertNotEqual(claims.judge_c7(ped, [], 1.8, 2.0, 0.6, 0.05, TELL)["verdict"], "reproduced")
        # the previous reading dropped the failed series: the same data were 'reproduced'
        kept = [(e, g, m, {k: x for k, x in fm.items() if x["converged"]}) for e, g, m, fm in ped
                if any(x["converged"] for x in fm.values())]
        self.assertEqual(len(kept), 1)
        both = [("pedexp", "1.1", "pedestrian", {"power": good}), ("pedexp", "2", "pedestrian", {"power": good})]
        self.assertEqual(claims.judge_c7(both, [], 1.8, 2.0, 0.6, 0.05, TELL)["verdict"], "reproduced")


class Similar(unittest.TestCase):
    def test_equal_point_estimates_are_not_equivalence(self):
        rng = np.random.default_rng(4)
        noisy_a, noisy_b = 20 + 3 * rng.standard_normal(3), 20 + 3 * rng.standard_normal(3)
        rel = abs(noisy_a.mean() - noisy_b.mean()) / 20
        p_eq, _ = claims.tost(noisy_a, noisy_b, 0.1 * 20)
        self.assertGreater(p_eq, 0.05, (rel, p_eq))  # 15 % noise, 3 seeds: equivalence within 10 % not shown
        tight_a, tight_b = 20 + 0.1 * rng.standard_normal(5), 20.2 + 0.1 * rng.standard_normal(5)
        self.assertLess(claims.tost(tight_a, tight_b, 2.0)[0], 0.01)
        far_a, far_b = 20 + 0.1 * rng.standard_normal(5), 25 + 0.1 * rng.standard_normal(5)
        p_eq, p_diff = claims.tost(far_a, far_b, 2.0)
        self.assertGreater(p_eq, 0.5)
        self.assertLess(p_diff, 0.01)

    def test_tost_size_at_the_margin(self):
        # true difference exactly at the margin: equivalence may be declared at most alpha of the time
        rng = np.random.default_rng(8)
        hits = sum(claims.tost(10 + rng.standard_normal(4) + 1.0, 10 + rng.standard_normal(4), 1.0)[0] < 0.05
                   for _ in range(2000))
        self.assertLessEqual(hits / 2000, 0.06)


class Multiplicity(unittest.TestCase):
    def test_pure_noise_fails_at_most_alpha_at_growing_size(self):
        rng = np.random.default_rng(1)
        trials, alpha = 300, 0.05
        for n_v0, n_widths in ((3, 5), (5, 7), (8, 9)):
            new_fail = old_fail = 0
            # the previous rule: a decrease beyond 2 combined standard errors in any pair, uncorrected
            for _ in range(trials):
                means, runs = {}, {}
                for i in range(n_v0):
                    v = str(i + 1)
                    runs[v] = {x: 20 + rng.standard_normal(3) for x in range(4, 4 + n_widths)}
                    means[v] = {x: (q.mean(), q.std(ddof=1) / np.sqrt(3)) for x, q in runs[v].items()}
                m, rejected, _ = claims.speed_drops(runs, means, alpha)
                self.assertEqual(m, (n_v0 - 1) * n_widths)
                new_fail += rejected > 0
                vs = sorted(means, key=float)
                old_fail += any(claims.compare(means[hi], means[lo], 2.0)[2] for lo, hi in zip(vs, vs[1:]))
            self.assertLessEqual(new_fail / trials, alpha + 0.03, (n_v0, n_widths, new_fail))
            if n_v0 * n_widths >= 35:  # the uncorrected rule fails ever more often
                self.assertGreater(old_fail / trials, 3 * alpha, (n_v0, n_widths, old_fail))

    def test_holm(self):
        np.testing.assert_array_equal(claims.holm([0.01, 0.04, 0.03, 0.5], 0.05), [True, False, False, False])
        np.testing.assert_array_equal(claims.holm([0.001, 0.012, 0.02], 0.05), [True, True, True])


class Orderings(unittest.TestCase):
    def test_gap_below_precision_is_untestable(self):
        # published 26.0 vs 25.79 (0.8 %); a difference of 0.3 with errors of 0.4: not significant, and the
        # 95 % interval (~2.4 wide) is wider than the published gap (~0.2): untestable
        p, _ = claims.ordering_part((23.2, 0.41, 3), (22.9, 0.26, 3), 26.0046, 25.7880, 2.0)
        self.assertEqual(p, claims.UNTESTABLE)
        # our own difference significant: it decides, however small the published gap
        p, _ = claims.ordering_part((24.6, 0.41, 3), (22.9, 0.26, 3), 26.0046, 25.7880, 2.0)
        self.assertEqual(p, claims.HOLDS)
        p, _ = claims.ordering_part((22.9, 0.26, 3), (24.6, 0.41, 3), 26.0046, 25.7880, 2.0)
        self.assertEqual(p, claims.FAILS)
        p, _ = claims.ordering_part((24.6, 0.02, 30), (22.9, 0.02, 30), 26.0046, 25.7880, 2.0)
        self.assertEqual(p, claims.HOLDS)
        # one seed each (1 degree of freedom): 4.8 is beyond 2 SE but inside the 95 % t interval: untestable
        p, _ = claims.ordering_part((11.3, 0.47, 1), (6.5, 0.47, 1), 26.0, 25.3, 2.0)
        self.assertEqual(p, claims.UNTESTABLE)
        # not significant, but precise enough that the published gap (here 7.5 %) would have shown
        p, _ = claims.ordering_part((24.10, 0.05, 30), (24.05, 0.05, 30), 26.0, 24.06, 2.0)
        self.assertEqual(p, claims.FAILS)


def force_rows(variant, n_seeds, n_times, frac, top_rel):
    """forces.csv rows; frac(seed, K) -> fraction of the first band."""
    rows = []
    for s in range(1, n_seeds + 1):
        for k in range(n_times):
            p = frac(s, k)
            rows.append({"variant": variant, "seed": str(s), "K": str(k), "n_particles": "600",
                         "frac_safe": str(p), "frac_in_danger": str(1 - p), "top10_share": "0.3",
                         "top10_share_relative": str(top_rel)})
    return rows


class ForcesChangeInTime(unittest.TestCase):
    def test_stationary_fluctuations_do_not_vary_in_time(self):
        # each snapshot fluctuates by 5 % (force chains are correlated: far above the binomial SD of
        # 2 %), independently of time: the previous rule says 'varies', the ANOVA does not
        rng = np.random.default_rng(3)
        noise = {(s, k): 0.4 + 0.05 * rng.standard_normal() for s in range(1, 4) for k in range(10)}
        rows = force_rows("v", 3, 10, lambda s, k: noise[(s, k)], 0.3)
        # the previous rule: some seed and band whose SD over times exceeds the binomial SD
        sd = np.std([noise[(1, k)] for k in range(10)], ddof=1)
        self.assertGreater(sd, np.sqrt(0.4 * 0.6 / 600))
        r = claims.judge_c6(rows, 0.05)
        self.assertIn("fails)", r["evidence"])
        self.assertNotEqual(r["verdict"], "reproduced")

    def test_a_change_common_to_the_seeds_is_seen(self):
        rng = np.random.default_rng(5)
        rows = force_rows("v", 3, 10, lambda s, k: 0.3 + 0.03 * k + 0.01 * rng.standard_normal(), 0.3)
        self.assertEqual(claims.judge_c6(rows, 0.05)["verdict"], "reproduced")

    def test_anova_false_alarm_rate(self):
        rng = np.random.default_rng(9)
        hits = 0
        for _ in range(300):
            rows = force_rows("v", 3, 10, lambda s, k: 0.4 + 0.05 * rng.standard_normal(), 0.3)
            hits += "fails)" not in claims.judge_c6(rows, 0.05)["evidence"]
        self.assertLessEqual(hits / 300, 0.08)


class ForcesDemocracy(unittest.TestCase):
    def snapshot(self, rng, load):
        n = 600
        x, y = rng.uniform(-5, 5, n), rng.uniform(0, 10, n)
        f = load(x, y, rng)
        f[rng.random(n) < 0.15] = 0.0  # in flight below the exit: no contact
        return f, x, y

    def shares(self, f, x, y):
        pos = {i: (x[i], y[i]) for i in range(len(f)) if f[i] > 0}
        _, rel = forces.null_top10_shares({i: f[i] for i in range(len(f))}, pos)
        return forces.top10_share(list(f)), rel

    def test_depth_gradient_is_democratic(self):
        # uniform load growing with depth (hydrostatic), 10 % noise: the previous rule's >= 20 % holds
        rng = np.random.default_rng(2)
        raw, rel = [], []
        for _ in range(3):
            r, q = self.shares(*self.snapshot(rng, lambda x, y, g: (10 - y) * 100 * (1 + 0.1 * g.standard_normal(len(x)))))
            raw.append(r)
            rel.append(q)
        self.assertGreaterEqual(np.mean(raw), 0.2, raw)
        rows = [{"variant": "v", "seed": str(s), "K": "0", "top10_share": str(raw[s]),
                 "top10_share_relative": str(rel[s]), "frac_safe": "0.5"} for s in range(3)]
        self.assertTrue(all(p for p in [np.mean(raw) >= 0.2]))  # previous 'non-democratic' part
        r = claims.judge_c6(rows, 0.05)
        self.assertIn(", fails); band", r["evidence"])
        self.assertLess(max(rel), 0.2)

    def test_force_chains_are_not_democratic(self):
        # exponential loads (force chains) on top of the same gradient: relative top-10 share ~ 0.33
        rng = np.random.default_rng(6)
        rel = [self.shares(*self.snapshot(rng, lambda x, y, g: (10 - y) * 100 * g.exponential(1.0, len(x))))[1]
               for _ in range(3)]
        rows = [{"variant": "v", "seed": str(s), "K": "0", "top10_share": "0.4",
                 "top10_share_relative": str(rel[s]), "frac_safe": "0.5"} for s in range(3)]
        self.assertIn(", holds); band", claims.judge_c6(rows, 0.05)["evidence"])

    def test_smooth_load_recovers_a_quadratic_field(self):
        rng = np.random.default_rng(0)
        x, y = rng.uniform(-1, 1, 50), rng.uniform(0, 2, 50)
        f = 3 + x - 2 * y + x * x + 0.5 * x * y + y * y
        np.testing.assert_allclose(forces.smooth_load(f, x, y), f, rtol=1e-9)

    def test_positions_from_contacts(self):
        contacts = [{"i": "0", "j": "1", "cx": "1.0", "cy": "2.0"}, {"i": "0", "j": "-1", "cx": "3.0", "cy": "0.0"}]
        pos = forces.positions_from_contacts(contacts)
        self.assertEqual(pos[0], (2.0, 1.0))
        self.assertEqual(pos[1], (1.0, 2.0))
        self.assertNotIn(-1, pos)


if __name__ == "__main__":
    unittest.main()
