"""Tests of workflow/studies/pedflow.py and of reference/bottleneck_experiments.yaml: the reference file's
form (every entry has a source and a width range; bad entries are refused with file, entry and key), the
straight-line fit and the pooled fits on made-up data with a known answer, the band comparison, the
stadium of the size rule, and the whole script on synthetic CSV files.

    python3 -m unittest -v test_pedflow        (from tests/python; CTest runs it: tests/python/CMakeLists.txt)
"""

import copy
import csv
import json
import math
import os
import re
import sys
import tempfile
import unittest
from types import SimpleNamespace

import numpy as np
import yaml

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path[:0] = [os.path.join(ROOT, "workflow"), os.path.join(ROOT, "workflow", "scripts")]
from studies import pedflow  # noqa: E402

REFERENCE = os.path.join(ROOT, "reference", "bottleneck_experiments.yaml")


def write_yaml(folder, data, name="ref.yaml"):
    path = os.path.join(folder, name)
    with open(path, "w") as fh:
        yaml.safe_dump(data, fh)
    return path


class ReferenceFile(unittest.TestCase):
    def setUp(self):
        with open(REFERENCE) as fh:
            self.ref = yaml.safe_load(fh)
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def test_the_committed_file_passes(self):
        ref = pedflow.load_reference(REFERENCE)
        ids = [e["id"] for e in ref["experiments"]]
        for needed in ("seyfried2009", "kretz2006", "liao2014"):
            self.assertIn(needed, ids)

    def test_every_entry_has_a_source_and_a_range(self):
        for e in self.ref["experiments"]:
            for k in ("authors", "journal", "year", "pages", "measured", "checked"):
                self.assertTrue(e.get(k), (e["id"], k))
            lo, hi = e["width_range_m"]
            self.assertLess(lo, hi, e["id"])
            if e["in_figure"]:
                self.assertTrue(e["data"]["source"], e["id"])
                bs = [b for b, _ in e["data"]["points"]]
                self.assertEqual((min(bs), max(bs)), (lo, hi), e["id"])
            else:
                self.assertTrue(e.get("why"), e["id"])

    def refused(self, mutate, key):
        bad = copy.deepcopy(self.ref)
        mutate(bad["experiments"][0])
        path = write_yaml(self.tmp.name, bad)
        with self.assertRaises(pedflow.ReferenceError) as cm:
            pedflow.load_reference(path)
        msg = str(cm.exception)
        self.assertIn(path, msg)
        self.assertIn(f"'{key}'", msg)
        self.assertIn(self.ref["experiments"][0]["id"], msg)

    def test_bad_entries_are_refused_naming_file_entry_and_key(self):
        self.refused(lambda e: e.pop("journal"), "journal")
        self.refused(lambda e: e.update(year="2009"), "year")
        self.refused(lambda e: e.update(width_range_m=[1.2, 0.8]), "width_range_m")
        self.refused(lambda e: e["data"]["points"].append([3.0, 5.0]), "data.points")
        self.refused(lambda e: e["data"]["points"].append([1.0, -1.0]), "data.points")
        self.refused(lambda e: e.update(data=None), "data")
        self.refused(lambda e: e.update(in_figure=False), "why")
        self.refused(lambda e: e.update(attribution="maybe"), "attribution")
        self.refused(lambda e: e["checked"].pop("numbers"), "checked")


class Fits(unittest.TestCase):
    def test_straight_line_recovers_known_a_and_b(self):
        rng = np.random.default_rng(5)
        D = np.linspace(1.0, 4.0, 8)
        err = np.full_like(D, 0.3)
        hits = 0
        for _ in range(200):
            Q = 3.0 + 2.0 * D + rng.normal(0, 0.3, D.size)
            fit = pedflow.linear_fit(D, Q, err, 0.95)
            hits += fit["b_ci"][0] <= 2.0 <= fit["b_ci"][1]
        self.assertGreater(hits / 200, 0.88)  # a 95 % interval: about 190 of 200
        exact = pedflow.linear_fit(D, 3.0 + 2.0 * D, err, 0.95)
        self.assertAlmostEqual(exact["a"], 3.0, places=8)
        self.assertAlmostEqual(exact["b"], 2.0, places=8)
        self.assertAlmostEqual(exact["chi2"], 0.0, places=10)
        self.assertEqual(exact["dof"], 6)

    def test_straight_line_rejected_for_curved_data(self):
        D = np.linspace(1.0, 4.0, 8)
        fit = pedflow.linear_fit(D, 0.5 * D ** 2.7, np.full_like(D, 0.05), 0.95)
        self.assertLess(fit["p"], 1e-6)

    def test_no_fit_without_degrees_of_freedom(self):
        self.assertIsNone(pedflow.linear_fit([1.0, 2.0], [2.0, 4.0], [0.1, 0.1], 0.95))

    def test_pooled_fits_of_a_specific_flow_concept(self):
        pts = [("x", b, 1.9 * b) for b in (0.5, 1.0, 2.0, 4.0)]
        po = pedflow.pooled_fits(pts, 0.95)
        self.assertAlmostEqual(po["slope"], 1.9, places=10)
        self.assertAlmostEqual(po["intercept"], 0.0, places=10)
        self.assertAlmostEqual(po["beta"], 1.0, places=10)


class Bands(unittest.TestCase):
    BANDS = [{"id": "a", "w_lo": 0.5, "w_hi": 1.5, "qd_lo": 1.5, "qd_hi": 2.0},
             {"id": "b", "w_lo": 1.0, "w_hi": 2.0, "qd_lo": 1.8, "qd_hi": 2.4}]

    def test_comparison(self):
        z = 1.959963984540054
        self.assertEqual(pedflow.compare(0.8, 3.0, 0.1, self.BANDS, 0.95), ("above", ["a"]))
        self.assertEqual(pedflow.compare(0.8, 1.8, 0.1, self.BANDS, 0.95)[0], "within")
        self.assertEqual(pedflow.compare(0.8, 1.0, 0.1, self.BANDS, 0.95)[0], "below")
        # just above the band, but not by z errors
        self.assertEqual(pedflow.compare(0.8, 2.0 + z * 0.1 - 1e-6, 0.1, self.BANDS, 0.95)[0], "within")
        self.assertEqual(pedflow.compare(0.8, 2.0 + z * 0.1 + 1e-6, 0.1, self.BANDS, 0.95)[0], "above")
        # two bands cover 1.2 m: above means above both
        self.assertEqual(pedflow.compare(1.2, 2.2, 0.0, self.BANDS, 0.95), ("within", ["a", "b"]))
        self.assertEqual(pedflow.compare(1.2, 2.5, 0.0, self.BANDS, 0.95)[0], "above")
        self.assertEqual(pedflow.compare(3.0, 2.0, 0.1, self.BANDS, 0.95), ("no band", []))

    def test_bands_from_points(self):
        ref = {"experiments": [{"id": "e", "in_figure": True, "width_range_m": [1.0, 2.0], "attribution": "named",
                                "data": {"points": [[1.0, 1.5], [2.0, 4.4]]}},
                               {"id": "f", "in_figure": False, "width_range_m": [0, 5], "attribution": "none",
                                "data": None}]}
        (b,) = pedflow.bands(ref)
        self.assertEqual((b["id"], b["qd_lo"], b["qd_hi"]), ("e", 1.5, 2.2))


class Stadium(unittest.TestCase):
    def test_equal_area_keeps_the_disk_area(self):
        for a in (1.0, 1.1, 2.0, 5.0):
            s = pedflow.stadium(0.36, a, "equal_area")
            self.assertAlmostEqual(s["area"], math.pi * 0.36 ** 2 / 4, places=12)
            self.assertAlmostEqual(s["length"] / s["width"], a, places=12)
        self.assertAlmostEqual(pedflow.stadium(0.36, 1.0, "equal_area")["length"], 0.36, places=12)

    def test_equal_width(self):
        s = pedflow.stadium(0.36, 2.0, "equal_width")
        self.assertAlmostEqual(s["width"], 0.36, places=12)
        self.assertAlmostEqual(s["length"], 0.72, places=12)
        with self.assertRaises(ValueError):
            pedflow.stadium(0.36, 2.0, "equal_volume")


def write_rows(path, header, rows):
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        w.writerows(rows)


class Script(unittest.TestCase):
    """The whole script on made-up runs whose specific flow is a constant 2 persons/(m s) (Q = 2 D) at
    aspect 2 and 4 persons/(m s) at aspect 1.1, against one band of 1.8-2.2 over 1-3 m."""

    def test_end_to_end(self):
        with tempfile.TemporaryDirectory() as t:
            ref = {"experiments": [{
                "id": "made_up", "authors": "A. B, C. D", "title": "t", "journal": "J", "year": 2000, "volume": 1,
                "pages": "1-2", "doi": None, "setup": "s", "measured": "m", "statement": "s",
                "checked": {"statement": "x", "numbers": "y"}, "width_range_m": [1.0, 3.0], "in_figure": True,
                "attribution": "named",
                "data": {"source": "s", "how": "h", "points": [[1.0, 1.8], [2.0, 4.4], [3.0, 6.0]]}}],
                "body_dimensions": {"source": "s", "sample": 3, "shoulder_width_m": [0.4, 0.5],
                                    "body_depth_m": [0.2, 0.3]}}
            reference = write_yaml(t, ref)
            published = write_yaml(t, {"table1": {"exit_width": 2.73, "pedestrian": {"aspect_1.1": 8.19, "aspect_2.0": 5.46}},
                                       "power_law": {"pedestrian_beta": {"value": 1.9, "err": 0.1}}}, "pub.yaml")
            widths = [1.2, 1.6, 2.0, 2.4, 2.8]
            pedexp = os.path.join(t, "pedexp.csv")
            write_rows(pedexp, ["value", "exit_width", "n_ok", "Q_mean", "Q_err"],
                       [["2", D, 2, 2.0 * D, 0.1] for D in widths] + [["1.1", D, 2, 4.0 * D, 0.1] for D in widths])
            fit = os.path.join(t, "fit.json")
            with open(fit, "w") as fh:
                json.dump({"fits": [{"group": "2", "model": "power", "converged": True, "beta": 1.0,
                                     "beta_ci_boot": [0.9, 1.1]}]}, fh)
            table1 = os.path.join(t, "table1.csv")
            write_rows(table1, ["value", "model", "aspect_ratio", "exit_width", "n_ok", "Q_mean", "Q_err"],
                       [["pedestrian-2.0", "pedestrian", "2", 2.73, 3, 5.46, 0.1],
                        ["granular-2.0", "granular", "2", 2.73, 3, 30.0, 0.1]])
            social = os.path.join(t, "social.csv")
            write_rows(social, ["aspect", "mu", "rep", "desire", "D", "v0", "n_steady", "n_steady_clogged",
                                "n_steady_unstable", "Q_mean", "Q_err"],
                       [["2", "0.3", "social", "paper", "3", "1.5", 1, 0, 0, 2.16, 0.1],   # D = 1.08 m, Q/D 2
                        ["2", "0.3", "social", "paper", "3", "6", 1, 1, 0, 0.0, 0.0],      # clogged: left out
                        ["2", "0.3", "none", "paper", "3", "6", 1, 0, 0, 9.0, 0.1]])       # no repulsion: left out
            run = os.path.join(t, "runs", "r1")
            os.makedirs(run)
            with open(os.path.join(run, "scene.yaml"), "w") as fh:
                yaml.safe_dump({"model": "pedestrian", "driving": {"v0": 6.0, "g": 1.0},
                                "particles": {"diameter": 0.36, "aspect_ratio": 2, "size_rule": "equal_area"}}, fh)
            out = {k: os.path.join(t, k) for k in ("points", "bands", "experiments", "curves", "json", "vars", "table")}
            pedflow.run(SimpleNamespace(
                reference=reference, published=published, pedexp=pedexp, pedexp_fit=fit, table1=table1, social=social,
                social_d=0.36, level=0.95, profile="test", summaries=[os.path.join(run, "summary.json")], **out))

            with open(out["points"], newline="") as fh:
                pts = list(csv.DictReader(fh))
            by = {}
            for p in pts:
                by.setdefault(p["series"], []).append(p)
            self.assertEqual(len(by["pedexp:2"]), 5)
            self.assertTrue(all(p["status"] == "within" for p in by["pedexp:2"]))
            self.assertTrue(all(p["status"] == "above" for p in by["pedexp:1.1"]))
            self.assertEqual([p["status"] for p in by["table1"]], ["within"])          # 5.46 / 2.73 = 2
            self.assertEqual([p["status"] for p in by["social:paper"]], ["within"])    # only the flowing social run
            self.assertEqual(len(by["published"]), 2)
            with open(out["json"]) as fh:
                res = json.load(fh)
            lin = res["series"]["2"]["linear"]
            self.assertAlmostEqual(lin["a"], 0.0, places=6)
            self.assertAlmostEqual(lin["b"], 2.0, places=6)

            with open(out["vars"]) as fh:
                tex = fh.read()
            names = re.findall(r"\\newcommand\{\\(\w+)\}", tex)
            self.assertEqual(len(names), len(set(names)), "a macro defined twice")
            macros = dict(re.findall(r"\\newcommand\{\\(\w+)\}\{(.*)\}", tex))
            self.assertEqual(macros["PfMainAspect"], "2")              # most widths, ties to the larger aspect
            self.assertEqual(macros["PfMainLinB"], "2.00")
            self.assertEqual(macros["PfMainNWithin"], "5")
            self.assertEqual(macros["PfMainShoulder"], "0.478")
            self.assertEqual(macros["PfShoulderCmpTwo"], "within that range")
            self.assertEqual(macros["PfTableOneOnepOneQD"], "--")      # published, no model point
            self.assertEqual(macros["PfSocialN"], "1")
            # 1.9 over widths 1-3 m: Q/D grows 3^0.9-fold
            self.assertEqual(macros["PfPubFactor"], pedflow.f(3 ** 0.9))
            for k in ("PfExpSlope", "PfMainLinP", "PfMainBeta", "PfWithinList"):
                self.assertNotIn(macros[k], ("", "nan"))


if __name__ == "__main__":
    unittest.main()
