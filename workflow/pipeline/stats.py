"""The statistics every verdict uses, on scipy: one home for the intervals and tests (Student t
intervals, Welch's test, TOST equivalence, Holm's correction)."""

import math

import numpy as np
from scipy import stats

LEVEL = 0.95  # two-sided level of the Student-t intervals of a mean


def t_summary(xs, level=LEVEL):
    """n, mean, sd, the Student-t interval of the mean (lo, hi) at `level`, min, max of xs (None where
    undefined: sd and the interval need two values)."""
    n = len(xs)
    if n == 0:
        return {"n": 0, "mean": None, "sd": None, "lo": None, "hi": None, "min": None, "max": None}
    mean = sum(xs) / n
    sd = math.sqrt(sum((x - mean) ** 2 for x in xs) / (n - 1)) if n >= 2 else None
    half = stats.t.ppf(0.5 + level / 2, n - 1) * sd / math.sqrt(n) if n >= 2 else None
    return {"n": n, "mean": mean, "sd": sd, "lo": mean - half if half is not None else None,
            "hi": mean + half if half is not None else None, "min": min(xs), "max": max(xs)}


def welch(a, b, alternative="two-sided"):
    """Welch's t-test of the means of a and b (scipy.stats.ttest_ind, equal_var=False): (t, p)."""
    r = stats.ttest_ind(a, b, equal_var=False, alternative=alternative)
    return float(r.statistic), float(r.pvalue)


def welch_p(a, b, alternative, shift=0.0):
    """p of the Welch test of mean(a) - mean(b) against `shift` (alternative 'less'/'greater'); NaN with
    fewer than 2 values in a or b, 1 (no evidence) when p is undefined (no spread)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if len(a) < 2 or len(b) < 2:
        return float("nan")
    p = welch(a - shift, b, alternative)[1]
    return p if math.isfinite(p) else 1.0


def tost(a, b, margin):
    """(p of equivalence |mean(a) - mean(b)| < margin, p of a difference beyond the margin):
    two one-sided Welch tests each (TOST; the second is Bonferroni-corrected over its two sides)."""
    p_eq = max(welch_p(a, b, "greater", -margin), welch_p(a, b, "less", margin))
    p_diff = min(1.0, 2 * min(welch_p(a, b, "greater", margin), welch_p(a, b, "less", -margin)))
    return p_eq, p_diff


def holm(pvalues, alpha):
    """Holm's step-down rejections (family-wise error <= alpha) of a list of p values."""
    p = np.asarray(pvalues, dtype=float)
    reject = np.zeros(len(p), dtype=bool)
    for rank, i in enumerate(np.argsort(p)):
        if not p[i] <= alpha / (len(p) - rank):
            break
        reject[i] = True
    return reject
