"""bench/equivalence.py's comparison: TOST shows equivalence within the margin, and refuses it for a shift
beyond the margin or for too few seeds."""

import importlib.util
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
