"""Tests of the statistical verdicts of the claims (workflow/pipeline/claims/, issue 15, item 6): each
test builds data on which the previous rule (retired; in the history up to f1699d4) and the revised
one disagree, or checks a revised rule's error rate, or checks a claim's judge and the report on data
made for it.

    python3 -m unittest -v test_claims        (from tests/python; CTest runs it: tests/python/CMakeLists.txt)
"""

import json
import math
import os
import sys
import tempfile
import unittest
import warnings

import numpy as np

WORKFLOW = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "workflow")
sys.path[:0] = [WORKFLOW, os.path.join(WORKFLOW, "scripts")]
import forces  # noqa: E402
from pipeline import stats  # noqa: E402
from pipeline.claims import (common, exponents, faster_is_slower, force_network, friction, orderings,  # noqa: E402
                             polydispersity, report, speed)

TELL = (1.5, 1.9)


def fit(beta, ci, chi2=1.0, dof=3, converged=True, message=""):
    return {"converged": converged, "message": message, "beta": beta, "beta_ci_cov": ci,
            "beta_ci_boot": ci, "chi2": chi2, "dof": dof}


class Combine(unittest.TestCase):
    def test_verdicts(self):
        H, F, I, U, N = common.HOLDS, common.FAILS, common.INCONCLUSIVE, common.UNTESTABLE, common.NOT_TESTED
        self.assertEqual(common.combine([H, H]), "reproduced")
        self.assertEqual(common.combine([H, F]), "partly")
        self.assertEqual(common.combine([F, I]), "not reproduced")
        self.assertEqual(common.combine([H, I]), "inconclusive")
        self.assertEqual(common.combine([H, U, I]), "untestable")
        self.assertEqual(common.combine([N, N]), "not tested")
        self.assertEqual(common.combine([]), "not tested")

    def test_best_of_two_forms(self):
        self.assertEqual(common.best(["not reproduced", "inconclusive"]), "inconclusive")
        self.assertEqual(common.best(["partly", "reproduced"]), "reproduced")
        self.assertEqual(common.best([]), "not tested")


class SeedMean(unittest.TestCase):
    """pipeline.stats.seed_mean: the error is the larger of the seeds' scatter and the runs' block errors."""

    def test_the_larger_error_wins(self):
        q, err, se_seeds, se_within = stats.seed_mean([10.0, 12.0, 14.0], [0.1, 0.1, 0.1])
        self.assertEqual(q, 12.0)
        self.assertAlmostEqual(se_seeds, 2.0 / math.sqrt(3), places=12)
        self.assertAlmostEqual(se_within, math.sqrt(3 * 0.01) / 3, places=12)
        self.assertEqual(err, se_seeds)
        _, err, _, se_within = stats.seed_mean([10.0, 10.0], [3.0, 4.0])
        self.assertEqual((err, se_within), (2.5, 2.5), "identical seeds: the block errors")

    def test_one_run_and_none(self):
        q, err, se_seeds, se_within = stats.seed_mean([5.0], [None])
        self.assertEqual((q, err, se_within), (5.0, 0.0, 0.0))
        self.assertTrue(math.isnan(se_seeds))
        self.assertTrue(all(math.isnan(v) for v in stats.seed_mean([], [])))


class Readers(unittest.TestCase):
    def test_series_and_seeds(self):
        means = [{"value": "0", "D_over_d": "4", "Q_mean": "7.4", "Q_err": "0.6"},
                 {"value": "0", "D_over_d": "6", "Q_mean": "", "Q_err": ""},  # no flow rate: left out
                 {"value": "0.5", "D_over_d": "4", "Q_mean": "5.0", "Q_err": ""}]  # no error: 0
        self.assertEqual(common.series(means), {"0": {4.0: (7.4, 0.6)}, "0.5": {4.0: (5.0, 0.0)}})
        runs = [{"value": "0", "D_over_d": "4", "status": "ok", "Q": "7.6", "flow_rate": "1"},
                {"value": "0", "D_over_d": "4", "status": "ok", "Q": "", "flow_rate": "7.2"},  # no Q: flow_rate
                {"value": "0", "D_over_d": "4", "status": "unstable", "Q": "9", "flow_rate": "9"}]
        np.testing.assert_array_equal(common.seed_values(runs)["0"][4.0], [7.6, 7.2])

    def test_load_fits_groups_the_forms_and_names_the_model(self):
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "exp_fit.json"), "w") as fh:
                json.dump({"fits": [{"group": "0", "model": "power", "beta": 1.5},
                                    {"group": "0", "model": "beverloo", "beta": 1.6},
                                    {"group": "1", "model": "power", "beta": 1.4}]}, fh)
            with open(os.path.join(d, "exp.csv"), "w") as fh:
                fh.write("value,model\n0,granular\n1,pedestrian\n")
            fits = common.load_fits([os.path.join(d, "exp_fit.json")])
        self.assertEqual([(e, g, m, sorted(fm)) for e, g, m, fm in fits],
                         [("exp", "0", "granular", ["beverloo", "power"]), ("exp", "1", "pedestrian", ["power"])])


class Exponents(unittest.TestCase):
    def test_interval_that_cannot_tell_3_2_from_1_9_is_inconclusive(self):
        wide = fit(1.7, [1.45, 1.95])  # 0.5 wide: the previous rule (<= 0.6) called it conclusive
        self.assertEqual(exponents.exponent_part(wide, 1.4, 1.7, 0.6, 0.05, TELL)[0], common.INCONCLUSIVE)
        narrow = fit(1.55, [1.45, 1.65])
        self.assertEqual(exponents.exponent_part(narrow, 1.4, 1.7, 0.6, 0.05, TELL)[0], common.HOLDS)
        above = fit(2.0, [1.85, 2.15])
        self.assertEqual(exponents.exponent_part(above, 1.4, 1.7, 0.6, 0.05, TELL)[0], common.FAILS)

    def test_chi2_rejection_fails_the_form(self):
        bad = fit(1.55, [1.45, 1.65], chi2=30.0, dof=3)  # p ~ 1e-6
        self.assertEqual(exponents.exponent_part(bad, 1.4, 1.7, 0.6, 0.05, TELL)[0], common.FAILS)
        self.assertLess(exponents.chi2_p(bad), 1e-5)

    def test_refused_fit_is_not_tested_and_failed_fit_counts(self):
        refused = fit(0, None, converged=False, message="refused: no degrees of freedom (3 points for 3 parameters)")
        self.assertEqual(exponents.exponent_part(refused, 1.4, 1.7, 0.6, 0.05, TELL)[0], common.NOT_TESTED)
        series = [("e", "a", "granular", {"power": refused, "beverloo": refused})]
        self.assertEqual(exponents.judge_c1(series, 1.4, 1.7, 0.6, 0.05, TELL)["verdict"], "not tested")
        failed = fit(0, None, converged=False, message="Levenberg-Marquardt status 5")
        self.assertEqual(exponents.exponent_part(failed, 1.4, 1.7, 0.6, 0.05, TELL)[0], common.INCONCLUSIVE)

    def test_c7_does_not_pass_on_the_converged_subset(self):
        good = fit(1.9, [1.8, 2.0])
        failed = fit(0, None, converged=False, message="Levenberg-Marquardt status 5")
        ped = [("pedexp", "1.1", "pedestrian", {"power": good, "beverloo": failed}),
               ("pedexp", "2", "pedestrian", {"power": failed, "beverloo": failed})]
        self.assertNotEqual(exponents.judge_c7(ped, [], 1.8, 2.0, 0.6, 0.05, TELL)["verdict"], "reproduced")
        # the previous reading dropped the failed series: the same data were 'reproduced'
        kept = [(e, g, m, {k: x for k, x in fm.items() if x["converged"]}) for e, g, m, fm in ped
                if any(x["converged"] for x in fm.values())]
        self.assertEqual(len(kept), 1)
        both = [("pedexp", "1.1", "pedestrian", {"power": good}), ("pedexp", "2", "pedestrian", {"power": good})]
        self.assertEqual(exponents.judge_c7(both, [], 1.8, 2.0, 0.6, 0.05, TELL)["verdict"], "reproduced")


class Similar(unittest.TestCase):
    def test_equal_point_estimates_are_not_equivalence(self):
        rng = np.random.default_rng(4)
        noisy_a, noisy_b = 20 + 3 * rng.standard_normal(3), 20 + 3 * rng.standard_normal(3)
        rel = abs(noisy_a.mean() - noisy_b.mean()) / 20
        p_eq, _ = stats.tost(noisy_a, noisy_b, 0.1 * 20)
        self.assertGreater(p_eq, 0.05, (rel, p_eq))  # 15 % noise, 3 seeds: equivalence within 10 % not shown
        tight_a, tight_b = 20 + 0.1 * rng.standard_normal(5), 20.2 + 0.1 * rng.standard_normal(5)
        self.assertLess(stats.tost(tight_a, tight_b, 2.0)[0], 0.01)
        far_a, far_b = 20 + 0.1 * rng.standard_normal(5), 25 + 0.1 * rng.standard_normal(5)
        p_eq, p_diff = stats.tost(far_a, far_b, 2.0)
        self.assertGreater(p_eq, 0.5)
        self.assertLess(p_diff, 0.01)

    def test_welch_p_without_two_values_or_spread(self):
        self.assertTrue(np.isnan(stats.welch_p([1.0], [1.0, 2.0], "less")))
        with warnings.catch_warnings():  # scipy warns of the zero spread it returns NaN for
            warnings.simplefilter("ignore")
            self.assertEqual(stats.welch_p([1.0, 1.0], [1.0, 1.0], "less"), 1.0)

    def test_c2_equivalent_nonzero_and_faster_zero(self):
        rng = np.random.default_rng(7)
        widths = (4.0, 6.0, 8.0)
        runs = {v: {x: q + 0.05 * rng.standard_normal(5) for x in widths}
                for v, q in (("0", 12.0), ("0.3", 10.0), ("0.6", 10.0))}
        means = {v: {x: (q.mean(), q.std(ddof=1) / np.sqrt(5)) for x, q in d.items()} for v, d in runs.items()}
        self.assertEqual(friction.judge_c2(means, runs, 2.0, 0.8, 0.1, 0.05)["verdict"], "reproduced")
        runs["0.6"] = {x: q + 3.0 for x, q in runs["0.6"].items()}  # 30 % apart: not similar
        self.assertEqual(friction.judge_c2(means, runs, 2.0, 0.8, 0.1, 0.05)["verdict"], "partly")
        one = {"0": means["0"], "0.3": means["0.3"]}  # one value of mu != 0: similarity not tested
        self.assertIn("not testable", friction.judge_c2(one, runs, 2.0, 0.8, 0.1, 0.05)["evidence"])

    def test_tost_size_at_the_margin(self):
        # true difference exactly at the margin: equivalence may be declared at most alpha of the time
        rng = np.random.default_rng(8)
        hits = sum(stats.tost(10 + rng.standard_normal(4) + 1.0, 10 + rng.standard_normal(4), 1.0)[0] < 0.05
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
                m, rejected, _ = speed.speed_drops(runs, means, alpha)
                self.assertEqual(m, (n_v0 - 1) * n_widths)
                new_fail += rejected > 0
                vs = sorted(means, key=float)
                old_fail += any(common.compare(means[hi], means[lo], 2.0)[2] for lo, hi in zip(vs, vs[1:]))
            self.assertLessEqual(new_fail / trials, alpha + 0.03, (n_v0, n_widths, new_fail))
            if n_v0 * n_widths >= 35:  # the uncorrected rule fails ever more often
                self.assertGreater(old_fail / trials, 3 * alpha, (n_v0, n_widths, old_fail))

    def test_holm(self):
        np.testing.assert_array_equal(stats.holm([0.01, 0.04, 0.03, 0.5], 0.05), [True, False, False, False])
        np.testing.assert_array_equal(stats.holm([0.001, 0.012, 0.02], 0.05), [True, True, True])


class Polydispersity(unittest.TestCase):
    def test_gap_growing_with_the_width(self):
        mono = {x: (x, 0.1) for x in (4.0, 6.0, 8.0, 10.0)}
        growing = {x: (x + 0.5 * x, 0.1) for x in mono}
        self.assertEqual(polydispersity.judge_c3({"mono": mono, "poly": growing}, 2.0, 0.8)["verdict"], "reproduced")
        constant = {x: (x + 2.0, 0.1) for x in mono}  # above at every width, but the gap does not grow
        self.assertEqual(polydispersity.judge_c3({"mono": mono, "poly": constant}, 2.0, 0.8)["verdict"], "partly")
        self.assertEqual(polydispersity.judge_c3({"mono": mono}, 2.0, 0.8)["verdict"], "not tested")


class Speed(unittest.TestCase):
    def test_faster_flows_faster_unless_it_drops(self):
        rng = np.random.default_rng(11)
        runs = {v: {x: q * x + 0.05 * rng.standard_normal(3) for x in (4.0, 6.0)}
                for v, q in (("1", 1.0), ("2", 1.2), ("4", 1.5))}
        means = {v: {x: (q.mean(), q.std(ddof=1) / np.sqrt(3)) for x, q in d.items()} for v, d in runs.items()}
        self.assertEqual(speed.judge_c4(means, runs, 2.0, 0.8, 0.05)["verdict"], "reproduced")
        runs["2"] = {x: q + 3.0 for x, q in runs["2"].items()}  # v0 = 2 far above v0 = 4: a decrease
        self.assertEqual(speed.judge_c4(means, runs, 2.0, 0.8, 0.05)["verdict"], "partly")


class Orderings(unittest.TestCase):
    def test_c5_four_orderings(self):
        t1 = {("granular", 1.0): (30.0, 0.1, 3), ("granular", 2.0): (25.0, 0.1, 3),
              ("pedestrian", 1.0): (20.0, 0.1, 3), ("pedestrian", 2.0): (15.0, 0.1, 3)}
        pub = {"granular": {"aspect_1.0": 30.0, "aspect_2.0": 25.0},
               "pedestrian": {"aspect_1.0": 20.0, "aspect_2.0": 15.0}}
        self.assertEqual(orderings.judge_c5(t1, pub, 2.0)["verdict"], "reproduced")
        t1[("pedestrian", 2.0)] = (26.0, 0.1, 3)  # above the granular one at aspect 2 and the pedestrian at 1
        self.assertEqual(orderings.judge_c5(t1, pub, 2.0)["verdict"], "partly")
        del t1[("pedestrian", 2.0)]
        self.assertEqual(orderings.judge_c5(t1, pub, 2.0)["verdict"], "not tested")

    def test_gap_below_precision_is_untestable(self):
        # published 26.0 vs 25.79 (0.8 %); a difference of 0.3 with errors of 0.4: not significant, and the
        # 95 % interval (~2.4 wide) is wider than the published gap (~0.2): untestable
        p, _ = orderings.ordering_part((23.2, 0.41, 3), (22.9, 0.26, 3), 26.0046, 25.7880, 2.0)
        self.assertEqual(p, common.UNTESTABLE)
        # our own difference significant: it decides, however small the published gap
        p, _ = orderings.ordering_part((24.6, 0.41, 3), (22.9, 0.26, 3), 26.0046, 25.7880, 2.0)
        self.assertEqual(p, common.HOLDS)
        p, _ = orderings.ordering_part((22.9, 0.26, 3), (24.6, 0.41, 3), 26.0046, 25.7880, 2.0)
        self.assertEqual(p, common.FAILS)
        p, _ = orderings.ordering_part((24.6, 0.02, 30), (22.9, 0.02, 30), 26.0046, 25.7880, 2.0)
        self.assertEqual(p, common.HOLDS)
        # one seed each (1 degree of freedom): 4.8 is beyond 2 SE but inside the 95 % t interval: untestable
        p, _ = orderings.ordering_part((11.3, 0.47, 1), (6.5, 0.47, 1), 26.0, 25.3, 2.0)
        self.assertEqual(p, common.UNTESTABLE)
        # not significant, but precise enough that the published gap (here 7.5 %) would have shown
        p, _ = orderings.ordering_part((24.10, 0.05, 30), (24.05, 0.05, 30), 26.0, 24.06, 2.0)
        self.assertEqual(p, common.FAILS)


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
        r = force_network.judge_c6(rows, 0.05)
        self.assertIn("fails)", r["evidence"])
        self.assertNotEqual(r["verdict"], "reproduced")

    def test_a_change_common_to_the_seeds_is_seen(self):
        rng = np.random.default_rng(5)
        rows = force_rows("v", 3, 10, lambda s, k: 0.3 + 0.03 * k + 0.01 * rng.standard_normal(), 0.3)
        self.assertEqual(force_network.judge_c6(rows, 0.05)["verdict"], "reproduced")

    def test_anova_false_alarm_rate(self):
        rng = np.random.default_rng(9)
        hits = 0
        for _ in range(300):
            rows = force_rows("v", 3, 10, lambda s, k: 0.4 + 0.05 * rng.standard_normal(), 0.3)
            hits += "fails)" not in force_network.judge_c6(rows, 0.05)["evidence"]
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
        r = force_network.judge_c6(rows, 0.05)
        self.assertIn(", fails); band", r["evidence"])
        self.assertLess(max(rel), 0.2)

    def test_force_chains_are_not_democratic(self):
        # exponential loads (force chains) on top of the same gradient: relative top-10 share ~ 0.33
        rng = np.random.default_rng(6)
        rel = [self.shares(*self.snapshot(rng, lambda x, y, g: (10 - y) * 100 * g.exponential(1.0, len(x))))[1]
               for _ in range(3)]
        rows = [{"variant": "v", "seed": str(s), "K": "0", "top10_share": "0.4",
                 "top10_share_relative": str(rel[s]), "frac_safe": "0.5"} for s in range(3)]
        self.assertIn(", holds); band", force_network.judge_c6(rows, 0.05)["evidence"])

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


class FasterIsSlower(unittest.TestCase):
    def verdict(self, social, none, helbing="not reproduced"):
        def model(rep, verdict):
            return {"aspect": "2", "mu": "0.3", "desire": "paper", "D": "3", "rep": rep, "verdict": verdict,
                    "significant": [{"measure": "Q", "v0": "1.5", "v0_next": "6", "p": 0.001}] if verdict == "seen" else [],
                    "smallest_p": 0.5 if verdict == "not seen" else None}
        with tempfile.TemporaryDirectory() as d:
            hb, so = os.path.join(d, "helbing.json"), os.path.join(d, "social.json")
            with open(hb, "w") as fh:
                json.dump({"verdict": helbing, "measures": {"T_k": {"v0_min": 1.5, "p_one_sided": None}}}, fh)
            with open(so, "w") as fh:
                json.dump({"alpha": 0.05, "seeds_per_point": 1, "v0": [1.5, 6.0],
                           "models": [model("social", social), model("none", none)]}, fh)
            return faster_is_slower.judge_c8(hb, so)["verdict"]

    def test_the_repulsion_alone_shows_it(self):
        self.assertEqual(self.verdict("seen", "not seen"), "reproduced")
        self.assertEqual(self.verdict("seen", "seen"), "partly")  # also without the repulsion
        self.assertEqual(self.verdict("not seen", "not seen"), "not reproduced")
        self.assertEqual(self.verdict("not seen", "not seen", helbing="reproduced"), "partly")
        self.assertEqual(self.verdict("inconclusive", "not seen"), "not tested")


class Report(unittest.TestCase):
    def test_outputs(self):
        results = {"C1": {"verdict": "reproduced", "criterion": "c1", "evidence": "e1"},
                   "C2": {"verdict": "not tested", "criterion": "c2", "evidence": "e2",
                          "precision": {"reached": 0.2, "needed": 0.1, "status": "needs more runs", "factor": 4.0,
                                        "core_hours_needed": 30.0, "affordable": False}}}
        criteria = {"sigmas": 2.0, "majority": 0.8, "similar": 0.1, "max_interval": 0.6, "alpha": 0.05}
        with tempfile.TemporaryDirectory() as d:
            report.write_json(os.path.join(d, "c.json"), results, {"C1": "Q ~ D^1.5"}, criteria)
            report.write_table(os.path.join(d, "c.tex"), results, {"C1": "Q ~ D^1.5"})
            report.write_vars(os.path.join(d, "v.tex"), results, criteria)
            with open(os.path.join(d, "c.json")) as fh:
                out = json.load(fh)
            with open(os.path.join(d, "c.tex")) as fh:
                table = fh.read()
            with open(os.path.join(d, "v.tex")) as fh:
                macros = fh.read()
        self.assertEqual(out["C1"]["text"], "Q ~ D^1.5")
        self.assertEqual(out["C2"]["text"], "")
        self.assertEqual(out["_criteria"], criteria)
        self.assertIn(r"C1 & Q \textasciitilde{} D\textasciicircum{}1.5 & \textbf{reproduced} & -- & "
                      r"\emph{Criterion:} c1. \emph{Evidence:} e1. \\", table)
        self.assertIn(r"20\% (needs $\leq$ 10\%); would need 30 core-h (4.0$\times$)", table)
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "p.tex")
            results["C2"]["precision"].update({"what": "w", "why": "y", "seeds": 3, "seeds_needed": 12, "core_hours": 0.1})
            report.write_precision_table(path, results, 2.0, {"claims": [
                {"claim": "C2", "decision": "would need 30 core-hours", "core_hours": 30.0}]})
            with open(path) as fh:
                self.assertIn("full: would need 30 core-h", fh.read())
        for line in (r"\newcommand{\ClaimsReproduced}{1}", r"\newcommand{\ClaimsNotTested}{1}",
                     r"\newcommand{\ClaimsPartly}{0}", r"\newcommand{\ClaimMajority}{80\%}",
                     r"\newcommand{\VerdictCOne}{reproduced}", r"\newcommand{\VerdictCTwo}{not tested}"):
            self.assertIn(line, macros.splitlines())


if __name__ == "__main__":
    unittest.main()
