"""workflow/pipeline/tex.py: numbers for the paper's text and tables."""

import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "workflow"))
from pipeline import tex  # noqa: E402


class Numbers(unittest.TestCase):
    def test_significant_digits(self):
        self.assertEqual(tex.f(24.6137), "24.6")
        self.assertEqual(tex.f(0.000323), "0.000323")
        self.assertEqual(tex.f(0.0123, 2), "0.012")
        self.assertEqual(tex.f(1234.5), "1234")
        self.assertEqual(tex.f(float("nan")), "--")
        self.assertEqual(tex.f(None), "--")
        self.assertEqual(tex.f(0.0), "0")

    def test_a_tiny_p_value_is_a_power_of_ten_not_a_hundred_decimals(self):
        self.assertEqual(tex.f(3.14e-86, 2), r"\ensuremath{3.1\times10^{-86}}")
        self.assertEqual(tex.f(-4.54e-5, 2), r"\ensuremath{-4.5\times10^{-5}}")
        self.assertEqual(tex.f(9.96e-6, 2), r"\ensuremath{1.0\times10^{-5}}")
        self.assertLess(max(len(tex.f(10.0 ** -k, 2)) for k in range(0, 300)), 40)

    def test_macro(self):
        self.assertEqual(tex.macro("HbN", 200), r"\newcommand{\HbN}{200}")


if __name__ == "__main__":
    unittest.main()
