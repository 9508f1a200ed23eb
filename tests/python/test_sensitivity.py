"""The sensitivity table: changes from the default, what each choice changed, and C5 per choice."""
import json
import os
import sys
import tempfile
import unittest
from types import SimpleNamespace

from inprocess import call

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path[:0] = [os.path.join(ROOT, "workflow")]
from studies.fidelity import sensitivity  # noqa: E402

MODELS = ["granular-1.1", "granular-2.0", "pedestrian-1.1", "pedestrian-2.0"]


class Sensitivity(unittest.TestCase):
    def run_script(self, cells, sigmas="2"):
        """cells: (model, choice) -> ([Q per seed], {scene keys}); block error 0.1 per run."""
        with tempfile.TemporaryDirectory() as tmp:
            runs = []
            for (model, choice), (qs, scene) in cells.items():
                for k, q in enumerate(qs):
                    d = os.path.join(tmp, f"{model}.{choice}", f"seed~{k + 1}")
                    os.makedirs(d)
                    with open(os.path.join(d, "summary.json"), "w") as fh:
                        json.dump({"status": "ok", "flow_rate": q, "flow_rate_stderr": 0.1, "wall_seconds": 6.0}, fh)
                    with open(os.path.join(d, "scene.yaml"), "w") as fh:
                        json.dump({"seed": k + 1, **scene}, fh)  # JSON is YAML
                    runs.append((model, choice, f"{d}/summary.json"))
            out = {k: os.path.join(tmp, k) for k in ("csv", "json", "vars", "table")}
            p = call(sensitivity.analyse, SimpleNamespace(published=os.path.join(ROOT, "config/published.yaml"),
                                                          sigmas=float(sigmas), profile="test", **out), runs)
            if p.returncode:
                return p, None, None
            with open(out["json"]) as fh:
                js = json.load(fh)
            with open(out["table"]) as fh:
                table = fh.read()
            with open(out["vars"]) as fh:
                self.vars = {ln.split("}{", 1)[0][len("\\newcommand{\\"):]: ln.split("}{", 1)[1][:-1]
                             for ln in fh.read().splitlines() if ln.startswith("\\newcommand")}
            return p, js, table

    def base(self):
        scene = {"particles": {"size_rule": "equal_area", "count": 600}, "pedestrian": {"zeta": 1.0}}
        q = {"granular-1.1": 24.0, "granular-2.0": 25.0, "pedestrian-1.1": 23.0, "pedestrian-2.0": 20.0}
        return {(m, "default"): ([q[m] - 0.2, q[m] + 0.2], scene) for m in MODELS}, scene

    def test_changes_orderings_and_verdicts(self):
        cells, scene = self.base()
        wide = {**scene, "particles": {"size_rule": "equal_width", "count": 600}}
        # the size rule makes granular 1.1 much faster: the published ordering appears
        for m, q in (("granular-1.1", 28.0), ("granular-2.0", 25.0), ("pedestrian-1.1", 23.0), ("pedestrian-2.0", 20.0)):
            cells[(m, "size_rule")] = ([q - 0.2, q + 0.2], wide)
        # zeta only on the pedestrians: the granular gap stays the default's (reversed)
        soft = {**scene, "pedestrian": {"zeta": 0.5}}
        for m in ("pedestrian-1.1", "pedestrian-2.0"):
            cells[(m, "zeta")] = ([22.8, 23.2], soft)
        for m, q in (("granular-1.1", 27.0), ("granular-2.0", 25.0)):
            cells[(m, "close")] = ([q - 0.2, q + 0.2], scene)
        p, js, table = self.run_script(cells)
        self.assertEqual(p.returncode, 0, p.stderr)
        rows = {r["choice"]: r for r in js["rows"]}
        self.assertEqual(rows["default"]["granular_c5"], "cannot")  # 24 vs 25 with errors ~0.2
        self.assertEqual(rows["size_rule"]["granular_c5"], "produces")
        self.assertEqual(rows["zeta"]["granular_c5"], "cannot")
        g = rows["size_rule"]["models"]["granular-1.1"]
        self.assertAlmostEqual(g["dQ"], 4.0)
        self.assertAlmostEqual(g["dQ_err"], 2 ** 0.5 * 0.2, places=6)  # seed scatter 0.2 > block 0.1/sqrt2
        self.assertEqual(rows["size_rule"]["changes"], {"particles.size_rule": {m: ["equal_area", "equal_width"] for m in MODELS}})
        self.assertFalse(rows["zeta"]["models"]["granular-1.1"]["run"])
        self.assertIn("equal\\_area$\\to$equal\\_width", table)
        self.assertIn("zeta", table)
        order = rows["size_rule"]["orderings"]["granular-1.1 > granular-2.0"]
        self.assertAlmostEqual(order["published_diff"], 26.0046 - 24.0638)
        self.assertFalse(order["consistent"])  # 3.0 +- 0.4 vs the published 1.94
        # only `close` has the published gap (2.0 +- 0.4 vs 1.94); size_rule overshoots, zeta keeps -1 +- 0.4
        self.assertEqual(self.vars["SensConsistent"], "\\texttt{close}")
        self.assertEqual(self.vars["Sensproduces"], "\\texttt{size\\_rule}, \\texttt{close}")

    def test_an_unresolved_gap_is_undecided(self):
        cells, scene = self.base()
        for m in MODELS:
            cells[(m, "steps")] = ([24.5, 25.0] if m.startswith("granular") else [22.0, 22.0], scene)
        p, js, _ = self.run_script(cells)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual({r["choice"]: r["granular_c5"] for r in js["rows"]}["steps"], "undecided")

    def test_without_a_baseline_it_refuses(self):
        cells, scene = self.base()
        del cells[("granular-2.0", "default")]
        cells[("granular-2.0", "steps")] = ([25.0], scene)
        p, _, _ = self.run_script(cells)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("default", p.stderr)


if __name__ == "__main__":
    unittest.main()
