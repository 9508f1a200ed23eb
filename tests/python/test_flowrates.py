"""The study of the exit's profiles (workflow/studies/flowrates.py) on synthetic profiles and fits."""

import math
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "workflow"))
from pipeline import profiles  # noqa: E402
from studies import flowrates  # noqa: E402


class Profiles(unittest.TestCase):
    def test_janda_profiles_give_back_their_centre_values(self):
        R = 0.72
        x = np.linspace(-R - 0.3, R + 0.3, 81)
        u = np.clip(1 - (x / R) ** 2, 0, None)
        v, phi = 2.1 * np.sqrt(u), 0.8 * u ** (1 / 2.5)
        vc, v_rms, phic, inv_nu = profiles.centre_fits(x, v, phi, R)
        self.assertAlmostEqual(vc, 2.1, places=6)
        self.assertLess(v_rms, 1e-9)
        self.assertAlmostEqual(phic, 0.8, places=4)
        self.assertAlmostEqual(inv_nu, 1 / 2.5, places=4)

    def test_a_flat_velocity_profile_is_not_janda_s(self):
        R = 0.5
        x = np.linspace(-R, R, 41)
        vc, v_rms, _, _ = profiles.centre_fits(x, np.ones_like(x), np.full_like(x, 0.8), R)
        self.assertGreater(v_rms, 0.1)


class Series(unittest.TestCase):
    def test_saturation_is_fitted(self):
        xs = [3, 4, 5, 6, 8, 10, 12]
        ys = [0.82 * (1 - 0.4 * math.exp(-x / (2 * 1.3))) for x in xs]
        p, a1, a2, rms = flowrates.saturation(xs, ys)
        self.assertAlmostEqual(p, 0.82, places=4)
        self.assertAlmostEqual(a1, 0.4, places=3)
        self.assertAlmostEqual(a2, 1.3, places=3)
        self.assertLess(rms, 1e-6)
        self.assertTrue(all(math.isnan(z) for z in flowrates.saturation(xs[:3], ys[:3])))

    def test_loglog_exponent(self):
        xs = [3, 4, 6, 8, 12]
        b, se = flowrates.loglog(xs, [2 * x ** 0.7 for x in xs])
        self.assertAlmostEqual(b, 0.7, places=9)
        self.assertLess(se, 1e-9)
        self.assertTrue(math.isnan(flowrates.loglog(xs[:2], [1, 2])[0]))

    def test_carrier(self):
        self.assertEqual(flowrates.carrier(0.9, 0.02, 0.05, 0.02), "velocity")
        self.assertEqual(flowrates.carrier(0.5, 0.02, 0.4, 0.02), "density")
        self.assertEqual(flowrates.carrier(0.7, 0.05, 0.2, 0.05), "both")
        self.assertEqual(flowrates.carrier(0.3, 0.02, -0.1, 0.02), "no excess")
        self.assertEqual(flowrates.carrier(math.nan, 0.1, 0.2, 0.1), "undecided")

    def test_passes(self):
        self.assertTrue(flowrates.passes({"converged": True, "dof": 5, "chi2": 5.0}, 0.05))
        self.assertFalse(flowrates.passes({"converged": True, "dof": 5, "chi2": 30.0}, 0.05))
        self.assertIsNone(flowrates.passes({"converged": True, "dof": 0, "chi2": 0.0}, 0.05))
        self.assertIsNone(flowrates.passes(None, 0.05))

    def test_table1_split_multiplies_back(self):
        rows = [{"experiment": "table1", "value": "granular-1.1", "Q": 26.0, "phi_c": 0.8, "v_c": 2.0},
                {"experiment": "table1", "value": "granular-2.0", "Q": 24.0, "phi_c": 0.75, "v_c": 2.1}]
        s = flowrates.table1_split(rows)["granular"]
        self.assertAlmostEqual(s["phi_ratio"] * s["v_ratio"] * s["shape_ratio"], s["Q_ratio"], places=12)
        self.assertAlmostEqual(s["Q_ratio"], 26 / 24, places=12)


if __name__ == "__main__":
    unittest.main()
