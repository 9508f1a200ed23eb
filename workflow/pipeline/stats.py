"""The statistics every verdict uses, on scipy: one home for the intervals and tests."""

import math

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
