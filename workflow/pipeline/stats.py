"""The statistics every verdict uses, on scipy: one home for the intervals and tests (Student t
intervals, Welch's test, TOST equivalence, Holm's correction) and for the mean over seeds."""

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


def seed_mean(q, se):
    """The mean flow rate of runs that differ only in their seed, and its error as every aggregate takes
    it: the larger of the seeds' standard error (sd / sqrt(n), from two runs) and the runs' own block
    errors combined (sqrt(sum se_i^2) / n; a missing se_i counts 0). Returns (mean, err, se_seeds,
    se_within), NaN where undefined (no runs; se_seeds under two runs)."""
    q = np.asarray(q, dtype=float)
    n = len(q)
    if not n:
        return (float("nan"),) * 4
    se_seeds = float(q.std(ddof=1) / math.sqrt(n)) if n >= 2 else float("nan")
    se_within = math.sqrt(sum(float(s or 0) ** 2 for s in se)) / n
    err = max(se_seeds, se_within) if math.isfinite(se_seeds) else se_within
    return float(q.mean()), err, se_seeds, se_within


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
