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

    def test_p_values_by_their_size(self):
        self.assertEqual(tex.p_value(0.51), "0.51")
        self.assertEqual(tex.p_value(0.0342), "0.034")
        self.assertEqual(tex.p_value(1.0), "1.0")
        self.assertEqual(tex.p_value(0.0012), "0.0012")
        self.assertEqual(tex.p_value(3.14e-5), r"\ensuremath{3.1\times10^{-5}}")
        self.assertEqual(tex.p_value(2.0e-10), r"\ensuremath{2.0\times10^{-10}}")
        self.assertEqual(tex.p_value(None), "--")
        self.assertEqual(tex.p_value(float("nan")), "--")

    def test_p_values_below_the_floor_are_a_bound(self):
        self.assertEqual(tex.P_FLOOR, 1e-10)
        for p in (9.9e-11, 3.1e-86, 1e-300, 0.0):  # chi2.sf of a huge chi2 underflows to 0
            self.assertEqual(tex.p_value(p), r"\ensuremath{<10^{-10}}")

    def test_a_p_value_in_a_sentence_says_equal_or_below(self):
        self.assertEqual(tex.p_is(0.0342), r"\ensuremath{p = 0.034}")
        self.assertEqual(tex.p_is(3.14e-5), r"\ensuremath{p = \ensuremath{3.1\times10^{-5}}}")
        self.assertEqual(tex.p_is(1e-90), r"\ensuremath{p < 10^{-10}}")
        self.assertEqual(tex.p_is(None), r"\ensuremath{p} = --")

    def test_no_p_value_is_a_long_decimal(self):
        for k in range(0, 400):
            text = tex.p_value(10.0 ** (-k / 4))
            self.assertLess(len(text), 32, text)
            self.assertNotIn("0.000", text)

    def test_macro(self):
        self.assertEqual(tex.macro("HbN", 200), r"\newcommand{\HbN}{200}")


if __name__ == "__main__":
    unittest.main()
