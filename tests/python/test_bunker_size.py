"""The bunker-size study: the saturation fit, the fill height against the engine, the run design, the script."""
import json
import os
import subprocess
import sys
import tempfile
import unittest
from types import SimpleNamespace

from inprocess import call

import numpy as np

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path[:0] = [os.path.join(ROOT, "workflow")]
from studies.fidelity import bunker_size  # noqa: E402
from studies.fidelity import design as fidelity_design  # noqa: E402


def exitflow():
    path = os.environ.get("EXITFLOW", os.path.join(ROOT, "build", "exitflow"))
    return path if os.path.exists(path) else None


class Fit(unittest.TestCase):
    def test_recovers_a_known_saturation(self):
        x = np.array([300.0, 600, 900, 1200, 1800, 2400])
        q = 25.0 * (1 - 0.3 * np.exp(-x / 400.0))
        r = bunker_size.fit_saturation(x, q, np.full_like(x, 0.05), 0.01)
        self.assertTrue(r["determined"], r)
        self.assertAlmostEqual(r["Q_inf"], 25.0, delta=0.05)
        self.assertAlmostEqual(r["x_tol"], 400.0 * np.log(0.3 / 0.01), delta=20)
        self.assertLess(r["x_tol_lo"], r["x_tol"])
        self.assertGreater(r["x_tol_hi"], r["x_tol"])

    def test_three_points_are_no_fit(self):
        r = bunker_size.fit_saturation([1, 2, 3], [1.0, 1.1, 1.2], [0.1, 0.1, 0.1], 0.01)
        self.assertFalse(r["determined"])
        self.assertIn("needs 4", r["reason"])

    def test_a_line_still_rising_is_not_determined(self):
        x = np.array([300.0, 600, 900, 1200])
        q = 20 + 0.004 * x
        r = bunker_size.fit_saturation(x, q, np.full_like(x, 0.3), 0.01)
        self.assertFalse(r["determined"], r)


class FillHeight(unittest.TestCase):
    """fidelity_design.fill_height() is the engine's rule: a bunker just below it is refused, just above it runs."""

    def check(self, scene, sets):
        binary = exitflow()
        if binary is None:
            self.skipTest("no build/exitflow (set EXITFLOW)")
        keys = fidelity_design.resolved(scene, sets)
        need = fidelity_design.fill_height(keys)
        for h, ok in ((need - 0.01, False), (need + 0.01, True)):
            args = [binary, "show", scene] + [f"--set={k}={v}" for k, v in sets.items()]
            args.append(f"--set=bunker.height={h}")
            p = subprocess.run(args, capture_output=True, text=True, cwd=ROOT)
            self.assertEqual(p.returncode == 0, ok, f"{scene} {sets} height {h}: {p.stderr[-300:]}")
            if not ok:
                self.assertIn("bunker.height", p.stderr)

    def test_stadia_and_disks(self):
        os.chdir(ROOT)
        self.check("scenes/granular_silo_aspect1.1.yaml", {"particles.count": 1200})
        self.check("scenes/pedestrian_room_aspect2.yaml", {"particles.count": 900, "bunker.width": 9.0})
        self.check("scenes/granular_silo.yaml", {"particles.count": 1500, "particles.diameter": 0.36})
        self.check("scenes/granular_silo_aspect2.yaml", {"particles.size_rule": "equal_width"})


def config():
    return {
        "defaults": {"measure.window": 5.0},
        "experiments": {
            "table1": {"param": "model", "variants": {
                "granular-1.1": {"scene": "scenes/granular_silo_aspect1.1.yaml"},
                "granular-2.0": {"scene": "scenes/granular_silo_aspect2.yaml"}},
                "exit_width": [2.73], "seeds": 3, "set": {"measure.force_times": [10.0]}},
            "fig2a": {"scene": "scenes/granular_silo.yaml", "param": "mu", "key": "contact.mu",
                      "values": [0, 0.5], "d": 0.36, "D_over_d": [4, 8], "seeds": 3,
                      "set": {"particles.diameter": 0.36}}},
        "table1": {"experiment": "table1"},
        "bunker_size": {
            "models": {"granular-1.1": {"experiment": "table1", "value": "granular-1.1", "exit_width": 2.73},
                       "disk": {"experiment": "fig2a", "value": "0.5", "D_over_d": 12}},
            "counts": [300, 600, 1500], "widths": [8, 12], "seeds": 2, "headroom": 1.0, "tolerance": 0.01,
            "set": {"measure.force_times": []}},
        "sensitivity": {"models": ["granular-1.1", "granular-2.0"], "seeds": 2, "headroom": 1.0,
                        "set": {"measure.force_times": []},
                        "choices": {"count_1500": {"set": {"particles.count": 1500}},
                                    "mu": {"set": {"contact.mu": 0.1}, "models": ["granular-2.0"]}}},
    }


class Design(unittest.TestCase):
    def setUp(self):
        self.cwd = os.getcwd()
        os.chdir(ROOT)

    def tearDown(self):
        os.chdir(self.cwd)

    def test_runs_are_shared_and_fitted_into_the_bunker(self):
        c = config()
        d = fidelity_design.design(c)
        names = {(m, ch): run for m, ch, run in d["sensitivity"]}
        self.assertEqual(names[("granular-1.1", "default")], "granular-1.1.N600.W12")
        self.assertEqual(names[("granular-1.1", "count_1500")], "granular-1.1.N1500.W12")
        self.assertEqual(names[("granular-2.0", "mu")], "granular-2.0.mu")
        self.assertNotIn(("granular-1.1", "mu"), names)
        scene, sets = d["runs"]["granular-1.1.N1500.W12"]
        keys = fidelity_design.resolved(scene, sets)
        self.assertGreaterEqual(sets["bunker.height"], fidelity_design.fill_height(keys) + 1.0)
        self.assertNotIn("bunker.height", d["runs"]["granular-1.1.N300.W12"][1])
        # the width series holds the fill height: the count scales with the width
        self.assertIn("granular-1.1.N400.W8", d["runs"])
        # the disk model: fig2a's mu = 0.5 at D/d = 12, the study's set after the experiment's
        s = d["runs"]["disk.N600.W12"][1]
        self.assertAlmostEqual(s["bunker.exit_width"], 12 * 0.36)
        self.assertEqual(s["contact.mu"], 0.5)
        self.assertEqual(s["measure.force_times"], [])
        self.assertEqual(len(fidelity_design.bunker_summaries(c)), 2 * 4 * 2)

    def test_bad_model_or_choice_is_refused(self):
        c = config()
        c["bunker_size"]["models"]["disk"]["value"] = "0.7"
        with self.assertRaisesRegex(ValueError, "not a value of experiment fig2a"):
            fidelity_design.design(c)
        c = config()
        c["sensitivity"]["choices"]["mu"]["models"] = ["pedestrian-1.1"]
        with self.assertRaisesRegex(ValueError, "not in sensitivity.models"):
            fidelity_design.design(c)


class Script(unittest.TestCase):
    def run_script(self, qs, tol="0.01"):
        with tempfile.TemporaryDirectory() as tmp:
            runs = []
            for (model, series, n, w), q_seeds in qs.items():
                for k, q in enumerate(q_seeds):
                    d = os.path.join(tmp, f"{model}.{series}.N{n}.W{w}", f"seed~{k + 1}")
                    os.makedirs(d)
                    with open(os.path.join(d, "summary.json"), "w") as fh:
                        json.dump({"status": "ok", "flow_rate": q, "flow_rate_stderr": 0.1,
                                   "block_rates": [q, q], "wall_seconds": n / 100, "particles": n,
                                   "steps": 1000}, fh)
                    with open(os.path.join(d, "scene.yaml"), "w") as fh:
                        fh.write(f"bunker: {{height: 18.0, width: {w}}}\nparticles: {{count: {n}}}\n")
                    runs.append((model, series, n, float(w), f"{d}/summary.json"))
            out = {k: os.path.join(tmp, k) for k in ("csv", "points", "curves", "json", "vars", "table")}
            p = call(bunker_size.analyse, SimpleNamespace(
                tolerance=float(tol), profile="test", table1_models=[],
                height_scene={"granular-1.1": os.path.join(ROOT, "scenes/granular_silo_aspect1.1.yaml")}, **out), runs)
            if p.returncode:
                return p, None, None
            with open(out["json"]) as fh:
                js = json.load(fh)
            with open(out["vars"]) as fh:
                tex = fh.read()
            return p, js, tex

    def test_proposal_from_a_saturating_series(self):
        qs = {}
        for n in (300, 600, 900, 1200, 1800, 2400):
            q = 25.0 * (1 - 0.3 * np.exp(-n / 400.0))
            qs[("granular-1.1", "count", n, 12)] = [q - 0.05, q + 0.05]
        for w in (8, 12, 16, 20):
            q = 25.0 * (1 - 0.2 * np.exp(-w / 3.0))
            qs[("granular-1.1", "width", int(600 * w / 12), w)] = [q - 0.05, q + 0.05]
        p, js, tex = self.run_script(qs)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(js["count"], 1400)  # 400 ln 30 = 1360.5, up to the next 100
        self.assertEqual(js["width"], 9.0)  # 3 ln 20 = 8.99, up to the next metre
        self.assertIn("\\BsPropCount}{1400}", tex)
        self.assertGreater(js["height_needed"]["granular-1.1"]["needs"], 18.0)

    def test_no_proposal_when_still_rising(self):
        qs = {("granular-1.1", "count", n, 12): [20 + 0.004 * n] * 2 for n in (300, 600, 900, 1200)}
        qs[("granular-1.1", "width", 600, 12)] = [22.4, 22.4]
        p, js, tex = self.run_script(qs)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIsNone(js["count"])
        self.assertIn("not determined", tex)

    def test_bad_tolerance_is_refused(self):
        p, _, _ = self.run_script({("m", "count", 600, 12): [1.0]}, tol="1.5")
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("tolerance 1.5", p.stderr)


if __name__ == "__main__":
    unittest.main()
