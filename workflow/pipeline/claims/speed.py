"""C4: a larger desired speed v0 gives a larger flow rate, with no significant decrease
(data/<speed>.csv and _runs.csv): the largest v0 above the smallest by more than SIGMAS combined
standard errors at >= MAJORITY of the widths; one-sided Welch tests of every neighbouring pair of v0 at
every width, Holm's step-down correction over all of them at level ALPHA (family-wise error ALPHA,
whatever the number of tests)."""

import math

from scipy import stats

from pipeline.claims.common import FAILS, HOLDS, combine, compare
from pipeline.stats import holm, welch_p
from pipeline.tex import f, num, p_is


def speed_drops(runs, means, alpha):
    """Holm-corrected one-sided Welch tests of a decrease between neighbouring v0 at every width:
    (number of tests, number rejected, smallest p)."""
    vs = sorted((v for v in means if math.isfinite(num(v))), key=num)
    pvals = []
    for lo, hi in zip(vs, vs[1:]):
        for x in sorted(set(means[lo]) & set(means[hi])):
            a, b = runs.get(hi, {}).get(x, []), runs.get(lo, {}).get(x, [])
            p = welch_p(a, b, "less")
            if not math.isfinite(p):  # one seed: a z test on the error bars
                (qa, ea), (qb, eb) = means[hi][x], means[lo][x]
                s = math.hypot(ea, eb)
                p = float(stats.norm.cdf((qa - qb) / s)) if s > 0 else 1.0
            pvals.append(p)
    return len(pvals), int(holm(pvals, alpha).sum()), (min(pvals) if pvals else None)


def judge_c4(means, runs, sigmas, majority, alpha):
    vs = sorted((v for v in means if math.isfinite(num(v))), key=num)
    parts, ev = [], []
    if len(vs) >= 2:
        common, higher, lower = compare(means[vs[-1]], means[vs[0]], sigmas)
        parts.append(HOLDS if common and higher / len(common) >= majority else FAILS)
        ev.append(f"$v_0={vs[-1]}$ above $v_0={vs[0]}$ at {higher} of {len(common)} widths")
        m, rejected, pmin = speed_drops(runs, means, alpha)
        parts.append(HOLDS if rejected == 0 else FAILS)
        ev.append(f"significant decreases between neighbouring $v_0$ (one-sided Welch, Holm over {m} tests at "
                  f"{f(alpha, 2)}): {rejected}" + (f", smallest {p_is(pmin)}" if pmin is not None else ""))
    return {
        "verdict": combine(parts),
        "reason": (f"$v_0={vs[-1]}$ above $v_0={vs[0]}$ at {higher} of {len(common)} widths; {rejected} of {m} "
                   f"neighbouring pairs decrease significantly") if len(vs) >= 2 else "fewer than two speeds",
        "criterion": f"largest $v_0$ significantly above smallest at $\\geq{f(majority * 100, 2)}$\\% of the widths, "
                     f"and no decrease between neighbouring $v_0$ significant after Holm's correction over all "
                     f"pairs and widths (family-wise level {f(alpha, 2)})",
        "evidence": "; ".join(ev),
    }
