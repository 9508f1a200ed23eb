"""timestep_choice: the equivalence rule that picks each experiment's steps per t_c (issue 14), on
synthetic study runs and bias tables."""
import math
import os
import sys
import unittest

import numpy as np

sys.path[:0] = [os.path.join(os.path.dirname(__file__), "..", "..", "workflow", d) for d in ("scripts", "")]
import timestep_choice as tc  # noqa: E402
import timestep_plan  # noqa: E402

STEPS = [10.0, 25.0, 70.0]
REF = 200.0


def settings(seeds, window=10.0, fraction=1 / 3):
    return {"steps_per_tc": STEPS, "default": 70, "reference": REF, "seeds": seeds, "transient": 5.0,
            "window": window, "blocks": 5, "fraction": fraction, "floor": {"safety": 2.0, "cases": ["dense"]},
            "mode": "auto"}


def study(seeds, bias, rel_sd=0.02, widths=(1.44, 2.88), window=10.0, rng_seed=1):
    """model -> width -> spt -> [summary]: Q = Q0(width) (1 + bias(spt, width)) + scatter of
    relative sd rel_sd per run (at the study window), the runs' block errors of the same size."""
    rng = np.random.default_rng(rng_seed)
    out = {}
    for w in widths:
        q0 = 10.0 * w ** 1.5
        for s in STEPS + [REF]:
            b = bias(s, w) if s != REF else 0.0
            out.setdefault(w, {})[s] = [
                {"status": "ok", "flow_rate": q0 * (1 + b) * (1 + rel_sd * z), "flow_rate_stderr": rel_sd * q0,
                 "wall_seconds": s / 70.0 * 10, "sim_time": 18.0, "window_start": 8.0, "restitution": 0.636}
                for z in rng.standard_normal(seeds)]
    return {"m": out}


def experiment(fitted, widths=(1.44, 2.88), seeds=3, window=10.0):
    return {"experiment": "e", "value": "v", "model": "m", "auto": True, "fitted": fitted, "title": "e",
            "widths": [{"width": w, "seeds": seeds, "transient": 5.0, "window": window} for w in widths]}


STABILITY = [  # the settling boxes (Verlet) at two stiffnesses, zeta 0 and 1
    {"method": "box", "scheme": "verlet", "k_n": "1e5", "zeta": "0", "dt_over_tc_max": "0.40"},
    {"method": "box", "scheme": "verlet", "k_n": "1e5", "zeta": "1", "dt_over_tc_max": "0.20"},
    {"method": "box", "scheme": "verlet", "k_n": "1e7", "zeta": "0", "dt_over_tc_max": "0.50"},
    {"method": "box", "scheme": "verlet", "k_n": "1e7", "zeta": "1", "dt_over_tc_max": "0.26"},
    {"method": "linear", "scheme": "verlet", "k_n": "", "zeta": "0", "dt_over_tc_max": "0.64"},
]
STABLE = {"dense": {s: {"status": "ok", "wall_seconds": 0.1} for s in STEPS}}


def decide(seeds, bias, fitted=False, floor_runs=STABLE, exp_seeds=3, exp_window=10.0, **kw):
    res = tc.decide(settings(seeds), [experiment(fitted, seeds=exp_seeds, window=exp_window)],
                    study(seeds, bias, **kw), STABILITY, floor_runs)
    return res["experiments"]["e"]["v"], res


class Choose(unittest.TestCase):
    def test_coarsest_step_whose_finer_steps_all_pass(self):
        self.assertEqual(tc.choose({10: 0.1, 25: 0.2, 70: 0.1}, 70, 1 / 3, 0)[:2], (10, "equivalence"))

    def test_a_passing_step_with_a_failing_finer_step_is_not_chosen(self):
        spt, rule, bound = tc.choose({10: 0.1, 25: 0.5, 70: 0.1}, 70, 1 / 3, 0)
        self.assertEqual((spt, rule), (70, "default"))
        self.assertEqual(bound[10], 0.5, "the bound of a step includes every finer one")

    def test_the_floor_applies(self):
        self.assertEqual(tc.choose({10: 0.1, 25: 0.1, 70: 0.1}, 70, 1 / 3, 12)[:2], (25, "floor"))
        self.assertEqual(tc.choose({10: 0.1, 25: 0.1, 70: 0.1}, 70, 1 / 3, 100)[:2], (70, "floor"))

    def test_a_failing_default_is_kept_as_not_established(self):
        self.assertEqual(tc.choose({10: 0.1, 25: 0.1, 70: 0.4}, 70, 1 / 3, 0)[:2], (70, "not established"))
        self.assertEqual(tc.choose({10: 0.1, 25: 0.1, 70: math.inf}, 70, 1 / 3, 0)[:2], (70, "not established"))


class Decide(unittest.TestCase):
    # The experiment is short (1 s window, 1 seed) beside the study, so that a large study can establish
    # an equivalence: sigma_exp = rho sqrt(10 / 1), the study's error of a bias about rho sqrt(2 / n).
    short = {"exp_seeds": 1, "exp_window": 1.0}

    def test_unbiased_and_precise_accepts_the_coarsest_step(self):
        r, _ = decide(40, lambda s, w: 0.0, **self.short)
        self.assertEqual((r["steps_per_tc"], r["rule"]), (10, "equivalence"))

    def test_a_noisier_study_accepts_no_coarser_step(self):
        """The same scene (same scatter per run) studied with fewer seeds: its errors are larger, the
        tolerance (the experiment's error) is not, so it must not accept a coarser step. (The old rule,
        |bias| <= 2 err, would accept 10 here too: the bias is zero.)"""
        precise, _ = decide(40, lambda s, w: 0.0, **self.short)
        for seeds in (2, 3, 5):
            noisy, _ = decide(seeds, lambda s, w: 0.0, **self.short)
            self.assertGreaterEqual(noisy["steps_per_tc"], precise["steps_per_tc"], seeds)
            self.assertEqual((noisy["steps_per_tc"], noisy["rule"]), (70, "not established"), seeds)
            self.assertLessEqual(abs(noisy["tolerance"] / precise["tolerance"] - 1), 0.5,
                                 "the tolerance is a property of the scene, not of the study's size")
            self.assertGreater(noisy["needed_window_s"], seeds * 10.0, "a larger study is asked for")

    def test_a_large_bias_at_the_coarsest_step_is_refused(self):
        r, _ = decide(40, lambda s, w: 0.3 if s == 10 else 0.0, **self.short)
        self.assertEqual((r["steps_per_tc"], r["rule"]), (25, "equivalence"))

    def test_a_fitted_sweep_ignores_a_bias_that_is_the_same_fraction_at_every_width(self):
        same = lambda s, w: 0.3 if s == 10 else 0.0  # noqa: E731
        q, _ = decide(40, same, fitted=False, **self.short)
        b, _ = decide(40, same, fitted=True, **self.short)
        self.assertEqual((b["quantity"], b["steps_per_tc"]), ("beta", 10))
        self.assertEqual((q["quantity"], q["steps_per_tc"]), ("Q", 25))
        # ... but not one that differs between the narrowest and the widest exit
        tilt = lambda s, w: (0.3 if w > 2 else -0.3) if s == 10 else 0.0  # noqa: E731
        b, _ = decide(40, tilt, fitted=True, **self.short)
        self.assertEqual(b["steps_per_tc"], 25)
        self.assertAlmostEqual(b["checks"]["10"][0][0], 0.6 / math.log(2), delta=0.05)

    def test_only_the_experiments_own_widths_are_checked(self):
        """A model studied at three widths for several experiments: one of one width (2.73 m) is
        checked there only, not at a jamming narrow exit of another experiment."""
        bias = lambda s, w: 0.5 if w < 2 else 0.0  # noqa: E731
        st = study(40, bias, widths=(1.44, 2.73, 2.88))
        e = experiment(False, widths=(2.73,), seeds=1, window=1.0)
        r = tc.decide(settings(40), [e], st, STABILITY, STABLE)["experiments"]["e"]["v"]
        self.assertEqual((r["steps_per_tc"], len(r["checks"]["10"])), (10, 1))

    def test_an_unstable_step_fails(self):
        def bias(s, w):
            return 0.0
        st = study(40, bias)
        for r in st["m"][1.44][10.0]:
            r["status"] = "unstable"
        res = tc.decide(settings(40), [experiment(False, seeds=1, window=1.0)], st, STABILITY, STABLE)
        self.assertEqual(res["experiments"]["e"]["v"]["steps_per_tc"], 25)

    def test_the_floor_of_the_dense_cases_and_of_the_boxes(self):
        unstable10 = {"dense": {10.0: {"status": "unstable"}, 25.0: {"status": "ok"}, 70.0: {"status": "ok"}}}
        r, res = decide(40, lambda s, w: 0.0, floor_runs=unstable10, **self.short)
        self.assertEqual((r["steps_per_tc"], r["rule"]), (25, "floor"))
        self.assertEqual(res["floor"]["from_cases"], 25)
        # the boxes: zeta of e = 0.636 is 0.143; limit min over k_n of the interpolation at it
        zeta = tc.zeta_of(0.636)
        self.assertAlmostEqual(zeta, 0.1425, delta=2e-3)
        lim = min(0.40 + (0.20 - 0.40) * zeta, 0.50 + (0.26 - 0.50) * zeta)
        self.assertAlmostEqual(res["models"]["m"]["floor_box"], 2.0 / lim, places=6)

    def test_seed_scatter_enters_the_error(self):
        """Runs whose block errors are tiny but whose seeds scatter: the error is the scatter's."""
        st = study(10, lambda s, w: 0.0, rel_sd=0.02)
        for by in st["m"].values():
            for rs in by.values():
                for r in rs:
                    r["flow_rate_stderr"] = 1e-9
        ws = tc.width_stats(st["m"][1.44], REF)
        q0 = 10.0 * 1.44 ** 1.5
        self.assertAlmostEqual(ws["s_pool"] / q0, 0.02, delta=0.006)
        self.assertAlmostEqual(ws["steps"][10.0]["err"], ws["s_pool"] / math.sqrt(10), places=9)


LADDER = [5.0, 7.0]


def ladder_study(seeds, ladder_seeds, bias, rel_sd=0.02, widths=(1.44, 2.88), rng_seed=3):
    """As study(), with the coarse ladder steps run ladder_seeds times; bias(h, width) with h = 1/spt
    (the reference biased too: the fit, unlike the direct comparison, does not take it as exact)."""
    rng = np.random.default_rng(rng_seed)
    out = {}
    for w in widths:
        q0 = 10.0 * w ** 1.5
        for s in LADDER + STEPS + [REF]:
            n = ladder_seeds if s in LADDER else seeds
            out.setdefault(w, {})[s] = [
                {"status": "ok", "flow_rate": q0 * (1 + bias(1.0 / s, w)) * (1 + rel_sd * z),
                 "flow_rate_stderr": rel_sd * q0, "wall_seconds": s / 70.0 * 10, "sim_time": 18.0,
                 "window_start": 8.0, "restitution": 0.636}
                for z in rng.standard_normal(n)]
    return {"m": out}


def extrapolating(seeds, order=1.0):
    return {**settings(seeds), "extrapolate": {"order": order, "ladder": LADDER, "seeds": 40}}


class Extrapolate(unittest.TestCase):
    """Richardson-style: Q = a + b h^order over every step, the candidates' biases from the fit."""

    def fit(self, bias, order, seeds=40, rel_sd=1e-4):
        st = ladder_study(seeds, seeds, bias, rel_sd=rel_sd, widths=(2.88,))
        return tc.fit_steps(tc.width_stats(st["m"][2.88], REF), order), st

    def test_the_fit_recovers_the_bias_and_the_order(self):
        for p in (1.0, 2.0):
            f, _ = self.fit(lambda h, w: 0.5 * h ** p, p)
            self.assertTrue(f["used"], f["why"])
            self.assertTrue(f["resolved"])
            self.assertAlmostEqual(f["free_order"], p, delta=0.05)
            self.assertAlmostEqual(f["b"] / (10.0 * 2.88 ** 1.5), 0.5, delta=0.01)

    def test_a_wrong_order_is_refused(self):
        """The bias falls as h^2 and the config claims first order: the free order says otherwise, or the
        first-order fit does not describe the data; either way the direct biases are kept."""
        f, _ = self.fit(lambda h, w: 2.0 * h ** 2, 1.0)
        self.assertFalse(f["used"])

    def test_the_fit_establishes_what_the_direct_comparison_cannot(self):
        """Two seeds at the candidates, 40 at the cheap coarse steps, a first-order bias of 0.3 h: the direct
        comparison cannot show 25 within the tolerance, the fit (whose error at 25 is the coarse steps'
        scaled by h) does, and refuses 10, where the bias itself (3 %) exceeds the tolerance (2.1 %)."""
        bias = lambda h, w: 0.3 * h  # noqa: E731
        st = ladder_study(2, 40, bias)
        e = [experiment(False, seeds=1, window=1.0)]
        direct = tc.decide(settings(2), e, st, STABILITY, STABLE)["experiments"]["e"]["v"]
        fitted = tc.decide(extrapolating(2), e, st, STABILITY, STABLE)["experiments"]["e"]["v"]
        self.assertEqual((direct["steps_per_tc"], direct["rule"], direct["method"]), (70, "not established", "direct"))
        self.assertEqual((fitted["steps_per_tc"], fitted["rule"], fitted["method"]), (25, "equivalence", "fit"))
        self.assertAlmostEqual(fitted["checks"]["25"][0][0], 0.3 / 25, delta=0.003)

    def test_a_bias_that_does_not_fall_with_the_step_is_not_extrapolated(self):
        """5 % at every step but the reference: no a + b h describes it (chi^2), so the direct biases stay."""
        bias = lambda h, w: 0.05 if h > 1 / 100 else 0.0  # noqa: E731
        st = ladder_study(40, 40, bias, rel_sd=0.005)
        res = tc.decide(extrapolating(40), [experiment(False, seeds=1, window=1.0)], st, STABILITY, STABLE)
        r = res["experiments"]["e"]["v"]
        self.assertEqual(r["method"], "direct")
        self.assertFalse(res["models"]["m"]["widths"]["2.88"]["fit"]["used"])
        self.assertEqual(r["steps_per_tc"], 70, "the direct 5 % bias refuses every coarser step")

    def test_without_a_reference_only_the_fit_establishes(self):
        """A profile may leave the reference out: the direct biases are then undefined (no step passes by
        them), and the fit alone decides."""
        st = ladder_study(2, 40, lambda h, w: 0.3 * h)
        for by in st["m"].values():
            del by[REF]
        e = [experiment(False, seeds=1, window=1.0)]
        fitted = tc.decide({**extrapolating(2), "reference": None}, e, st, STABILITY, STABLE)["experiments"]["e"]["v"]
        self.assertEqual((fitted["steps_per_tc"], fitted["method"]), (25, "fit"))
        direct = tc.decide({**settings(2), "reference": None}, e, st, STABILITY, STABLE)["experiments"]["e"]["v"]
        self.assertEqual(direct["rule"], "not established")

    def test_an_unstable_ladder_step_is_left_out_of_the_fit(self):
        st = ladder_study(40, 40, lambda h, w: 0.3 * h, widths=(2.88,))
        for r in st["m"][2.88][5.0][:1]:
            r["status"] = "unstable"
        f = tc.fit_steps(tc.width_stats(st["m"][2.88], REF), 1.0)
        self.assertEqual(f["steps"], len(LADDER + STEPS))


class Plan(unittest.TestCase):
    """Which runs read the choice, and where the study runs."""

    def setUp(self):
        import tempfile

        self.dir = tempfile.TemporaryDirectory()
        self.scene = os.path.join(self.dir.name, "silo.yaml")
        with open(self.scene, "w") as fh:
            fh.write("kind: bunker\nmeasure: {transient: 10.0, window: 40.0}\n")

    def tearDown(self):
        self.dir.cleanup()

    def config(self, mode="auto"):
        return {"defaults": {"measure.window": 5.0}, "experiments": {
            "sweep": {"scene": self.scene, "param": "mu", "key": "contact.mu", "values": [0, 0.5],
                      "d": 0.36, "D_over_d": [4, 6, 8], "seeds": 2},
            "table": {"scene": self.scene, "param": "model", "exit_width": [2.73], "seeds": 3, "fit": False,
                      "variants": {"a": {}, "b": {"set": {"integration.steps_per_tc": 140}}}},
            "other": {"scene": self.scene, "param": "mu", "key": "contact.mu", "values": [0],
                      "d": 0.36, "D_over_d": [4], "seeds": 1}},
            "numerics": {"timestep": {"mode": mode, "steps_per_tc": [10, 70], "default": 70, "reference": 200,
                                      "seeds": 1, "transient": 1, "window": 2, "blocks": 2, "fraction": 0.3,
                                      "floor": {"safety": 2, "cases": []},
                                      "models": {"disk": {"scene": self.scene}},
                                      "experiments": {"sweep": "disk", "table": {"a": "disk", "b": "disk"}}}}}

    def test_auto_and_opt_out(self):
        c = self.config()
        timestep_plan.check_config(c)
        self.assertTrue(timestep_plan.is_auto(c, "sweep", "0.5"))
        self.assertTrue(timestep_plan.is_auto(c, "table", "a"))
        self.assertFalse(timestep_plan.is_auto(c, "table", "b"), "an explicit step opts out")
        self.assertFalse(timestep_plan.is_auto(c, "other", "0"), "not mapped: the engine's default")
        self.assertFalse(timestep_plan.is_auto(self.config("fixed"), "sweep", "0"))
        self.assertEqual(timestep_plan.choice_inputs(c, "other", "0"), [])
        self.assertEqual(timestep_plan.step_shell("py", [], "other", "0"), "ts='';")

    def test_study_widths_are_the_narrowest_and_widest_exits(self):
        self.assertEqual(timestep_plan.study_widths(self.config()), {"disk": ["1.44", "2.73", "2.88"]})
        plan = {(p["experiment"], p["value"]): p for p in timestep_plan.experiment_plan(self.config())}
        self.assertTrue(plan[("sweep", "0")]["fitted"])
        self.assertFalse(plan[("table", "a")]["fitted"])
        self.assertEqual(plan[("sweep", "0")]["widths"][0]["window"], 5.0, "the config's defaults apply")

    def test_the_ladder_is_run_with_its_seeds(self):
        c = self.config()
        c["numerics"]["timestep"]["extrapolate"] = {"order": 1, "ladder": [5, 7], "seeds": 4}
        timestep_plan.check_config(c)
        self.assertEqual(timestep_plan.study_steps(c), ["5", "7", "10", "70", "200"])
        self.assertEqual(timestep_plan.study_seeds(c, "5"), [1, 2, 3, 4])
        self.assertEqual(timestep_plan.study_seeds(c, "70"), [1])
        c["numerics"]["extreme"] = {"transient": 1, "window": 1}
        runs = [d for d, _ in timestep_plan.runs(c) if "/timestep/disk/W~1.44/" in d]
        self.assertEqual(len(runs), 4 + 4 + 1 + 1 + 1)
        c["numerics"]["timestep"]["reference"] = None
        self.assertEqual(timestep_plan.study_steps(c), ["5", "7", "10", "70"], "no reference: not run")
        c["numerics"]["timestep"]["extrapolate"]["ladder"] = [5, 70]
        with self.assertRaisesRegex(ValueError, r"numerics.timestep.extrapolate.ladder"):
            timestep_plan.check_config(c)
        del c["numerics"]["timestep"]["extrapolate"]
        with self.assertRaisesRegex(ValueError, r"numerics.timestep.reference: required unless"):
            timestep_plan.check_config(c)

    def test_bad_mapping_is_refused_with_its_key(self):
        c = self.config()
        c["numerics"]["timestep"]["experiments"]["table"] = {"c": "disk"}
        with self.assertRaisesRegex(ValueError, r"numerics.timestep.experiments.table.c"):
            timestep_plan.check_config(c)
        c = self.config()
        c["numerics"]["timestep"]["experiments"]["sweep"] = "stadium"
        with self.assertRaisesRegex(ValueError, r"model 'stadium'"):
            timestep_plan.check_config(c)


if __name__ == "__main__":
    unittest.main()
