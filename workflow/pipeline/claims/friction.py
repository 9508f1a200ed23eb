"""C2: the series of mu != 0 are similar, mu = 0 flows faster (data/<friction>.csv and _runs.csv).

"Similar": an equivalence test, TOST with two one-sided Welch tests on the seeds' flow rates, margin
SIMILAR x the mean flow rate, level ALPHA; holds when equivalence is shown at >= MAJORITY of the
widths, fails when a difference beyond the margin is shown at so many widths that the majority cannot
be reached, inconclusive otherwise. "Faster": mu = 0 above each mu != 0 by more than SIGMAS combined
standard errors sqrt(err1^2 + err2^2) (Q_err), at >= MAJORITY of the widths both series share."""

import math

from pipeline.claims.common import FAILS, HOLDS, INCONCLUSIVE, NOT_TESTED, combine, compare
from pipeline.stats import tost
from pipeline.tex import f, num


def judge_c2(means, runs, sigmas, majority, similar, alpha):
    """mu != 0 similar (TOST), mu = 0 significantly higher."""
    zero = [v for v in means if num(v) == 0]
    nonzero = [v for v in means if num(v) != 0 and math.isfinite(num(v))]
    parts, ev, short = [], [], []
    if len(nonzero) >= 2:
        for i in range(len(nonzero)):
            for j in range(i + 1, len(nonzero)):
                a, b = runs.get(nonzero[i], {}), runs.get(nonzero[j], {})
                common = sorted(set(a) & set(b))
                eq = diff = 0
                for x in common:
                    margin = similar * 0.5 * (a[x].mean() + b[x].mean())
                    p_eq, p_diff = tost(a[x], b[x], margin)
                    eq += p_eq < alpha
                    diff += p_diff < alpha
                n = len(common)
                parts.append(NOT_TESTED if not n else HOLDS if eq >= majority * n
                             else FAILS if n - diff < majority * n else INCONCLUSIVE)
                short.append(f"$\\mu={nonzero[i]}$ vs {nonzero[j]} equivalent at {eq} of {n} widths, different at {diff}")
                ev.append(f"$\\mu={nonzero[i]}$ vs {nonzero[j]}: equivalent within $\\pm${f(similar * 100, 2)}\\% "
                          f"(TOST, $p<{f(alpha, 2)}$) at {eq} of {n} widths, different beyond it at {diff} ({parts[-1]})")
    else:
        parts.append(NOT_TESTED)
        ev.append("similarity of $\\mu\\neq0$ series not testable (fewer than two such values)")
    if zero and nonzero:
        for v in nonzero:
            common, higher, lower = compare(means[zero[0]], means[v], sigmas)
            parts.append(HOLDS if common and higher / len(common) >= majority else FAILS if common else NOT_TESTED)
            ev.append(f"$\\mu=0$ above $\\mu={v}$ at {higher} of {len(common)} widths")
            short.append(ev[-1])
    return {
        "verdict": combine(parts),
        "reason": "; ".join(short) or "no series",
        "criterion": f"$\\mu\\neq0$ series equivalent within $\\pm{f(similar * 100, 2)}$\\% of the flow rate (TOST of "
                     f"two one-sided Welch tests on the seeds, $p<{f(alpha, 2)}$) and $\\mu=0$ significantly higher "
                     f"({f(sigmas, 2)} combined standard errors), each at $\\geq{f(majority * 100, 2)}$\\% of the widths",
        "evidence": "; ".join(ev),
    }
