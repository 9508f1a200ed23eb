"""The obstacles study (workflow/studies/obstacles/) on synthetic data: the ratio's error, the power
calculation, the verdicts of C9 and C10 and the clog rate's exact interval."""

import math
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "workflow"))
from studies.obstacles import clog, design, flow  # noqa: E402


def point(model, size, h, q, D=3.0):
    """A point of flow.summarise's shape from its seeds' Q values."""
    q = np.asarray(q, dtype=float)
    n = len(q)
    sd = float(np.std(q, ddof=1)) if n >= 2 else math.nan
    return {"model": model, "D_over_d": D, "size": size, "h": h, "n": n, "Q_mean": float(np.mean(q)), "Q_sd": sd,
            "Q_se": sd / math.sqrt(n) if n >= 2 else math.nan, "Q_block": 0.1, "phi_c": 0.8, "v_c": 1.0,
            "_q": q}


def finish(points):
    """The obstacle-free statistics beside each point, as flow.summarise does."""
    base = {(p["model"], p["D_over_d"]): p for p in points if p["size"] is None}
    for p in points:
        b = base[(p["model"], p["D_over_d"])]
        p["Q0"], p["n0"] = b["Q_mean"], b["n"]
        p["ratio"], p["ratio_se"] = flow.ratio(p["Q_mean"], p["Q_se"], b["Q_mean"], b["Q_se"])
        p["phi_ratio"], p["v_ratio"] = 1.0, 1.0
        p["p"] = flow.welch_p(p["_q"], b["_q"], "greater") if p["size"] is not None else math.nan
        p["raised"] = None
    return points


class Ratio(unittest.TestCase):
    def test_propagated_error_matches_monte_carlo(self):
        q, se, q0, se0 = 11.0, 0.2, 10.0, 0.15
        r, e = flow.ratio(q, se, q0, se0)
        self.assertAlmostEqual(r, 1.1)
        rng = np.random.default_rng(1)
        mc = rng.normal(q, se, 200000) / rng.normal(q0, se0, 200000)
        self.assertAlmostEqual(e, float(np.std(mc)), delta=0.02 * e)

    def test_no_baseline(self):
        self.assertTrue(math.isnan(flow.ratio(1.0, 0.1, 0.0, 0.1)[0]))


class Q(unittest.TestCase):
    def test_the_flowing_rate_only_with_the_breaker(self):
        s = {"flow_rate": 3.0, "flow_rate_stderr": 0.3, "flow_rate_flowing": 4.0, "flow_rate_flowing_stderr": 0.4}
        self.assertEqual(flow.q_of(s, 2.0), (4.0, 0.4))
        self.assertEqual(flow.q_of(s, 0.0), (3.0, 0.3))


class Power(unittest.TestCase):
    def test_closed_form(self):
        # sigma = delta Q0, alpha 0.05 one-sided, power 0.8: 2 (1.6449 + 0.8416)^2 = 12.37 -> 13
        self.assertEqual(flow.power_n(0.5, 10.0, 0.05, 0.05, 0.8), 13)
        # half the scatter, a quarter of the seeds; alpha / m raises the count
        self.assertEqual(flow.power_n(0.25, 10.0, 0.05, 0.05, 0.8), 4)
        self.assertGreater(flow.power_n(0.5, 10.0, 0.05, 0.05, 0.8, m=10), 13)
        self.assertTrue(math.isnan(flow.power_n(0.0, 10.0, 0.05, 0.05, 0.8)))

    def test_the_count_gives_its_power(self):
        # simulate the one-sided Welch test at the count: it detects a 5 % raise about 80 % of the time
        n = flow.power_n(0.5, 10.0, 0.05, 0.05, 0.8)
        rng = np.random.default_rng(7)
        hits = sum(flow.welch_p(rng.normal(10.5, 0.5, n), rng.normal(10.0, 0.5, n), "greater") < 0.05
                   for _ in range(2000))
        self.assertGreater(hits / 2000, 0.74)
        self.assertLess(hits / 2000, 0.86)


class C9(unittest.TestCase):
    def test_a_clear_raise_is_reproduced(self):
        pts = finish([point("g", None, None, [10.0, 10.1, 9.9, 10.05]), point("g", 1, 1.5, [11.5, 11.6, 11.4, 11.55]),
                      point("g", 1, 3, [10.0, 10.1, 9.95, 10.0])])
        out = flow.judge_c9(pts, 0.05, 0.05)
        self.assertEqual(out["verdict"], "reproduced")
        self.assertTrue(pts[1]["raised"])
        self.assertFalse(pts[2]["raised"])
        peak = flow.peaks(pts)[0]
        self.assertEqual(peak["h_peak"], 1.5)

    def test_a_tight_null_is_not_reproduced(self):
        pts = finish([point("g", None, None, [10.0, 10.02, 9.98, 10.01]), point("g", 1, 1, [9.0, 9.02, 8.98, 9.01]),
                      point("g", 1, 2, [10.0, 10.01, 9.99, 10.0])])
        self.assertEqual(flow.judge_c9(pts, 0.05, 0.05)["verdict"], "not reproduced")

    def test_a_point_that_clogs_for_good_is_no_raise(self):
        pts = finish([point("g", None, None, [10.0, 10.02, 9.98]), point("g", 1, 1, [30.0]),
                      point("g", 1, 2, [10.0, 10.01, 9.99])])
        pts[1]["stuck"] = 2
        out = flow.judge_c9(pts, 0.05, 0.05)
        self.assertEqual(out["family"], 2)
        self.assertFalse(pts[1]["raised"])
        self.assertEqual(out["verdict"], "not reproduced")

    def test_a_wide_null_is_inconclusive(self):
        pts = finish([point("g", None, None, [10.0, 12.0]), point("g", 1, 1, [9.0, 12.0])])
        self.assertEqual(flow.judge_c9(pts, 0.05, 0.05)["verdict"], "inconclusive")

    def test_one_seed_is_inconclusive(self):
        pts = finish([point("g", None, None, [10.0]), point("g", 1, 1, [20.0])])
        out = flow.judge_c9(pts, 0.05, 0.05)
        self.assertEqual(out["verdict"], "inconclusive")
        self.assertEqual(out["family"], 0)

    def test_holm_runs_over_the_whole_family(self):
        # a raise that passes alone (p < 0.05) but not among many points
        base = [10.0, 10.2, 9.8]
        raise_ = [10.4, 10.55, 10.45]
        alone = finish([point("g", None, None, base), point("g", 1, 1, raise_)])
        p = alone[1]["p"]
        self.assertLess(p, 0.05)
        self.assertGreater(p * 10, 0.05)
        flow.judge_c9(alone, 0.05, 0.05)
        self.assertTrue(alone[1]["raised"])
        many = finish([point("g", None, None, base), point("g", 1, 1, raise_)]
                      + [point("g", 1, h, base) for h in (1.5, 2, 3, 4, 5, 6, 7, 8, 9)])
        flow.judge_c9(many, 0.05, 0.05)
        self.assertFalse(many[1]["raised"])


class C10(unittest.TestCase):
    def test_rate_ratio_and_interval(self):
        rho, lo, hi, p = clog.rate_ratio(5, 1000, 50, 1000)
        self.assertAlmostEqual(rho, 0.1)
        self.assertLess(lo, 0.1)
        self.assertGreater(hi, 0.1)
        self.assertLess(hi, 1)
        self.assertLess(p, 1e-6)
        rho, lo, hi, p = clog.rate_ratio(0, 1000, 20, 500)  # no clog with the obstacle: R has no upper end
        self.assertEqual((rho, lo), (0.0, 0.0))
        self.assertTrue(math.isinf(clog.inv(lo)))
        self.assertTrue(all(math.isnan(x) for x in clog.rate_ratio(0, 100, 0, 100)))

    def test_interval_coverage(self):
        rng = np.random.default_rng(3)
        cover = 0
        for _ in range(500):
            k, k0 = rng.poisson(0.02 * 800), rng.poisson(0.05 * 1000)
            _, lo, hi, _ = clog.rate_ratio(int(k), 800, int(k0), 1000)
            cover += lo <= 0.4 <= hi
        self.assertGreater(cover / 500, 0.93)

    def rows(self, pairs, k0=40, e0=1000):
        rows = [{"size": None, "h": None, "R": 1.0, "R_lo": math.nan, "R_hi": math.nan, "p": math.nan,
                 "reduced": None}]
        for k, e in pairs:
            rho, lo, hi, p = clog.rate_ratio(k, e, k0, e0)
            rows.append({"size": 1, "h": 1, "R": clog.inv(rho), "R_lo": clog.inv(hi), "R_hi": clog.inv(lo), "p": p,
                         "reduced": None})
        return rows

    def test_verdicts(self):
        out = clog.judge_c10(self.rows([(10, 1000), (38, 1000)]), 0.05)
        self.assertEqual(out["verdict"], "reproduced")
        self.assertEqual(out["magnitude"], "falls short of")
        self.assertEqual(clog.judge_c10(self.rows([(400, 10000), (41, 1000)], k0=400, e0=10000), 0.05)["verdict"],
                         "not reproduced")
        self.assertEqual(clog.judge_c10(self.rows([(2, 100)], k0=3, e0=100), 0.05)["verdict"], "inconclusive")
        big = clog.judge_c10(self.rows([(0, 100000)], k0=400, e0=1000), 0.05)
        self.assertEqual(big["magnitude"], "reaches")


class Design(unittest.TestCase):
    def test_the_obstacle_free_point_is_the_sweep_s_run(self):
        config = {"defaults": {"measure.fields": "exit"},
                  "experiments": {"fig2a": {"scene": "scenes/granular_silo.yaml", "param": "mu", "key": "contact.mu",
                                            "values": [0.5], "d": 0.36, "seeds": 2, "D_over_d": [3],
                                            "set": {"measure.clog_break": 2.0}}},
                  "obstacles": {"models": {"g": {"experiment": "fig2a", "value": "0.5"}}, "D_over_d": [3],
                                "sizes": [1], "heights": [1.5], "seeds": 2}}
        from pipeline import sweeps
        pts = design.points(config)
        self.assertEqual([p["dir"] for p in pts][:2], ["data/runs/obstacles/g/D~3/none/seed~1",
                                                        "data/runs/obstacles/g/D~3/none/seed~2"])
        sweep = dict(sweeps.runs(config, "fig2a"))
        self.assertEqual(pts[0]["run"], sweep["data/runs/fig2a/mu~0.5/D~3/seed~1"])
        ob = pts[2]["run"].sets["obstacles"][0]
        self.assertEqual(ob["shape"], "disk")
        self.assertAlmostEqual(ob["h"], 1.5 * 1.08)
        self.assertAlmostEqual(ob["radius"], 0.54)


if __name__ == "__main__":
    unittest.main()


class Design(unittest.TestCase):
    def test_the_paper_says_where_the_seeds_come_from(self):
        from studies.obstacles import report
        self.assertIn("by hand", report.design_text(None))
        d = {"pilot": {"profile": "full", "commit": "abc"}, "budget_core_hours": 2.0,
             "claims": [{"claim": "C9", "decision": "sized in part: granular at D/d = 3 would need 186 seeds"},
                        {"claim": "C10", "decision": "sized"}, {"claim": "C1", "decision": "sized"}]}
        t = report.design_text(d)
        self.assertIn("C9: sized in part: granular at D/d = 3 would need 186 seeds; C10: sized", t)
        self.assertNotIn("C1:", t)
        self.assertIn("full profile at abc", t)
