"""bench/equivalence.py's comparison: TOST shows equivalence within the margin, and refuses it for a shift
beyond the margin or for too few seeds."""

import importlib.util
import math
import os
import unittest

import numpy as np

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
spec = importlib.util.spec_from_file_location("equivalence", os.path.join(ROOT, "bench", "equivalence.py"))
eq = importlib.util.module_from_spec(spec)
spec.loader.exec_module(eq)


class Compare(unittest.TestCase):
    def test_the_same_engine_is_equivalent_with_enough_seeds(self):
        rng = np.random.default_rng(1)
        old = rng.normal(20.0, 0.2, 30)
        new = old + rng.normal(0, 0.01, 30)        # bit-changing noise, far below the margin
        r = eq.compare(old, new, 0.01, 0.05)
        self.assertTrue(r["equivalent"])
        self.assertLess(r["hi"], 0.01)
        self.assertGreater(r["lo"], -0.01)

    def test_a_shift_beyond_the_margin_is_not(self):
        rng = np.random.default_rng(2)
        old, new = rng.normal(20.0, 0.2, 30), rng.normal(20.6, 0.2, 30)   # +3 %
        r = eq.compare(old, new, 0.01, 0.05)
        self.assertFalse(r["equivalent"])
        self.assertLess(r["p_diff"], 0.05)
        self.assertAlmostEqual(r["rel"], 0.03, delta=0.005)

    def test_few_seeds_cannot_show_it(self):
        rng = np.random.default_rng(3)
        old = rng.normal(20.0, 0.4, 3)
        self.assertFalse(eq.compare(old, old.copy(), 0.01, 0.05)["equivalent"])


if __name__ == "__main__":
    unittest.main()


class Scenes(unittest.TestCase):
    def test_the_default_scene_list_names_every_scene(self):
        # --scenes defaults to the names joined by commas: a name with a comma in it broke the default
        self.assertEqual(",".join(eq.SCENES).split(","), list(eq.SCENES))


class Sizing(unittest.TestCase):
    def test_an_undecided_scene_gets_the_seeds_its_scatter_needs(self):
        # half-width 2 % at 20 seeds: 0.8 % needs (2 / 0.8)^2 = 6.25 times the seeds, within the cap
        self.assertEqual(eq.seeds_needed(20, 0.02, 0.01, 500), 125)
        self.assertEqual(eq.seeds_needed(20, 0.02, 0.01, 100), 100)
        self.assertEqual(eq.seeds_needed(20, 0.004, 0.01, 500), 20)   # already narrow enough: no more
        self.assertEqual(eq.seeds_needed(20, float("nan"), 0.01, 500), 20)

    def test_identical_runs_pass_without_a_test(self):
        self.assertEqual(eq.verdict({"identical": True, "equivalent": False, "instability_differs": False}), "identical")
        self.assertEqual(eq.verdict({"identical": False, "equivalent": False, "instability_differs": False}),
                         "NOT shown equivalent")

    def test_unstable_runs_are_counted_not_averaged(self):
        rng = np.random.default_rng(3)
        old, new = list(rng.normal(20.0, 0.5, 400)), list(rng.normal(20.0, 0.5, 400))
        old[5] = float("nan")  # a run the old engine stopped as unstable
        r = eq.compare(old, new, 0.01, 0.05)
        self.assertTrue(r["equivalent"])
        self.assertEqual(r["n"], 400)
        self.assertTrue(math.isfinite(r["old"]))
        # one unstable run in 400 against none: no difference; 30 against none: a difference, and no pass
        self.assertFalse(eq.instability_differs({"old": 1, "new": 0}, 400, 0.05))
        self.assertTrue(eq.instability_differs({"old": 30, "new": 0}, 400, 0.05))
        row = {"identical": False, "equivalent": True, "instability_differs": True}
        self.assertEqual(eq.verdict(row), "NOT equivalent (unstable runs)")
        self.assertFalse(eq.passes(row))
        self.assertTrue(eq.passes(dict(row, instability_differs=False)))
