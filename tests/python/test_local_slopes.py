"""workflow/scripts/local_slopes.py: the local slope of a power law is its exponent, Beverloo's falls towards beta,
and the interval's width follows the means' errors."""

import math
import os
import sys
import unittest

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(ROOT, "workflow", "scripts"))
sys.path.insert(0, os.path.join(ROOT, "workflow"))
import local_slopes as ls  # noqa: E402


class Slopes(unittest.TestCase):
    def test_a_power_law_has_its_exponent_everywhere(self):
        pts = [(x, 2.0 * x ** 1.5, 0.01 * 2.0 * x ** 1.5, 5) for x in (4, 6, 8, 10)]
        s = ls.slopes(pts)
        self.assertEqual(len(s), 3)
        for x, sl, se, lo, hi in s:
            self.assertAlmostEqual(sl, 1.5, places=12)
            self.assertLess(lo, 1.5)
            self.assertGreater(hi, 1.5)
        self.assertAlmostEqual(s[0][0], math.sqrt(24))
        self.assertAlmostEqual(s[0][2], math.hypot(0.01, 0.01) / math.log(6 / 4))

    def test_beverloo_falls_towards_beta(self):
        fit = {"converged": True, "beta": 1.5, "k": 1.0}
        self.assertAlmostEqual(ls.form_slope(fit, 4.0), 2.0)
        self.assertLess(ls.form_slope(fit, 40.0), ls.form_slope(fit, 4.0))
        self.assertTrue(math.isnan(ls.form_slope({"converged": False}, 4.0)))
        pts = [(x, (x - 1.0) ** 1.5, 1e-6, 5) for x in (3, 6, 12)]
        s = ls.slopes(pts)
        self.assertGreater(s[0][1], s[1][1])
        self.assertGreater(s[1][1], 1.5)


if __name__ == "__main__":
    unittest.main()
