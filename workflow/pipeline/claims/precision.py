"""Each claim's precision: the quantity that decides it, as reached on the data it is judged on, beside the
resolution its target asks for (config `precision:`, one entry a claim with its reason), and what reaching
the target would cost at this profile's size.

Reached (every quantity relative to the flow rate or time it is about, except the exponents and C6's shares):
    C1, C7  the largest half-width of a series' 95 % exponent interval (covariance, chi2-scaled) of the form
            whose verdict counts (exponents.judge_c1/c7's best form)
    C2      the far end of TOST's 90 % interval of the difference of the two mu != 0 series, |d| + half-width,
            over the mean Q, at the MAJORITY-th best width (the claim needs that share of the widths): TOST
            shows equivalence exactly where it lies inside the margin (claims.similar, the target)
    C3      the smallest poly - mono gap a one-sided test at ALPHA detects with power POWER,
            (z(1 - alpha) + z(power)) se / Q, at the MAJORITY-th best width
    C4      the smallest decrease between neighbouring v0 detected so at Holm's strictest level alpha / m, the
            largest over the m pairs (no decrease may hide anywhere)
    C5      the smallest difference a two-sided test at ALPHA detects with power POWER, over the published gap,
            the largest of the four orderings (1 = the gap would just show)
    C6      the smallest change of a band's share between two force times a two-sided test detects so (the
            seeds' SD at a time, sqrt(2 / n)), the smallest over the bands (one varying band suffices), the
            largest over the models (every model must show it)
    C8      the smallest rise of Helbing's T_k from its minimum to the largest v0 a one-sided test detects so
            (the paper's model's variants are judged by their own tests; their sizes are in their section)
Where the seeds per point are known (C5, C6, C8) the quantiles are Student t's with their degrees of freedom,
else normal ones (C3, C4: optimistic by a few points of power at few seeds).
Cost: at a fixed window, a standard error falls as 1/sqrt(seeds), so reaching the target needs
(reached / needed)^2 times this profile's seeds and core-hours of the claim's experiment. C2's difference
does not shrink with the seeds, only its interval does: at the observed |d| a width is shown equivalent at
(hw / (margin - |d|))^2 times the seeds, or different beyond the margin at (hw' / (|d| - margin))^2, and the
claim is decided by whichever of the two needs fewer (c2; difference-bound when neither can). Two more exceptions:
an exponent interval of a form chi2 rejects is widened by chi2/dof, which grows as the errors shrink, so it is
bound by the form's misfit and more runs do not narrow it (reported as misfit-bound, with no cost); and a quantity with no estimate (one seed) has no cost.
"""

import math

import numpy as np
from scipy import stats

from pipeline.tex import num


def z(p):
    return float(stats.norm.ppf(p))


def detectable(se, alpha, power, sides=1, dof=None):
    """The smallest true difference a test at `alpha` (one- or two-sided) detects with `power`, for a
    difference with standard error se: (q(1 - alpha/sides) + q(power)) se with q the normal quantile, or
    Student t's with `dof` degrees of freedom (the usual approximation of the t test's power; the normal one
    is optimistic by a few points of power at 10 seeds a side, more at fewer)."""
    q = (lambda p: float(stats.t.ppf(p, dof))) if dof else z
    return (q(1 - alpha / sides) + q(power)) * se


def at_share(values, share):
    """The value reached at `share` of the points (sorted best = smallest first): the claim holds at that
    share of them, so its precision is the worst among the best `share`."""
    v = sorted(x for x in values if math.isfinite(x))
    if not v:
        return math.nan
    return v[max(0, math.ceil(share * len(v)) - 1)]


def exponents(series_forms, form, alpha):
    """(largest half-width over the series' fits of `form`, whether that series' chi2 rejects the form at
    alpha: then its chi2-scaled interval is bound by the misfit and more runs do not narrow it)."""
    worst, rejected = math.nan, False
    for forms in series_forms:
        fit = forms.get(form) or {}
        ci = fit.get("beta_ci_cov")
        if not (fit.get("converged") and ci):
            return math.inf, False
        hw = (ci[1] - ci[0]) / 2
        if not hw <= worst:
            worst = hw
            rejected = bool(fit.get("dof")) and float(stats.chi2.sf(fit["chi2"], fit["dof"])) < alpha
    return worst, rejected


def welch_se(a, b):
    """(standard error of mean(a) - mean(b), Welch's degrees of freedom)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    va, vb = a.var(ddof=1) / len(a), b.var(ddof=1) / len(b)
    dof = (va + vb) ** 2 / (va ** 2 / (len(a) - 1) + vb ** 2 / (len(b) - 1)) if va + vb > 0 else len(a) + len(b) - 2
    return math.sqrt(va + vb), dof


def tost_halfwidth(a, b, alpha):
    """Half-width of TOST's (1 - 2 alpha) interval of mean(a) - mean(b) (Welch), over their mean."""
    if len(a) < 2 or len(b) < 2:
        return math.nan
    se, dof = welch_se(a, b)
    return float(stats.t.ppf(1 - alpha, dof)) * se / (0.5 * (np.mean(a) + np.mean(b)))


def c2(runs, values, alpha, majority, margin):
    """(reached: the MAJORITY-th best |d| + half-width over Q; factor: the smallest factor on the seeds that
    decides the claim either way at the observed differences d: equivalence at MAJORITY of the widths, each
    needing (hw / (margin - |d|))^2, or a difference beyond the margin (pipeline.stats.tost's Bonferroni-
    corrected side, alpha / 2) at so many widths that the majority cannot be reached, each needing
    (hw' / (|d| - margin))^2)."""
    a, b = (runs.get(v, {}) for v in values[:2]) if len(values) >= 2 else ({}, {})
    ends, eq, diff = [], [], []
    for x in sorted(set(a) & set(b)):
        if len(a[x]) < 2 or len(b[x]) < 2:
            continue
        q = 0.5 * (a[x].mean() + b[x].mean())
        se, dof = welch_se(a[x], b[x])
        d = abs(a[x].mean() - b[x].mean()) / q
        hw, hw_diff = (float(stats.t.ppf(1 - p, dof)) * se / q for p in (alpha, alpha / 2))
        ends.append(d + hw)
        eq.append((hw / (margin - d)) ** 2 if d < margin else math.inf)
        diff.append((hw_diff / (d - margin)) ** 2 if d > margin else math.inf)
    if not ends:
        return math.nan, math.nan
    n = len(ends)
    need_eq, need_diff = math.ceil(majority * n), n - math.ceil(majority * n) + 1
    k_eq = sorted(eq)[need_eq - 1]
    k_diff = sorted(diff)[need_diff - 1] if need_diff <= n else math.inf
    return at_share(ends, majority), min(k_eq, k_diff)


def c3(means, alpha, power, majority):
    po, mo = means.get("poly", {}), means.get("mono", {})
    return at_share([detectable(math.hypot(po[x][1], mo[x][1]), alpha, power) / (0.5 * (po[x][0] + mo[x][0]))
                     for x in sorted(set(po) & set(mo))], majority)


def c4(means, alpha, power):
    vs = sorted((v for v in means if math.isfinite(num(v))), key=num)
    pairs = [(means[lo][x], means[hi][x]) for lo, hi in zip(vs, vs[1:]) for x in sorted(set(means[lo]) & set(means[hi]))]
    m = len(pairs)
    return max((detectable(math.hypot(a[1], b[1]), alpha / m, power) / (0.5 * (a[0] + b[0])) for a, b in pairs),
               default=math.nan)


def c5(t1, pub_t1, alpha, power):
    """t1: (model, aspect) -> (Q, err, n), as orderings.judge_c5 reads it."""
    aspects = sorted({k[1] for k in t1})
    if len(aspects) != 2 or len(t1) != 4:
        return math.nan
    out = []
    a1, a2 = aspects
    for (mx, ax), (my, ay) in ((("granular", a1), ("granular", a2)), (("pedestrian", a1), ("pedestrian", a2)),
                               (("granular", a1), ("pedestrian", a1)), (("granular", a2), ("pedestrian", a2))):
        (qx, ex, nx), (qy, ey, ny) = t1[(mx, ax)], t1[(my, ay)]
        px, py = (float(pub_t1[m][f"aspect_{a:.1f}"]) for m, a in ((mx, ax), (my, ay)))
        gap = abs(px - py) / (0.5 * (px + py)) * 0.5 * (qx + qy)
        d = detectable(math.hypot(ex, ey), alpha, power, sides=2, dof=max(1, nx + ny - 2))
        out.append(d / gap if gap > 0 else math.inf)
    return max(out)


def c6(rows, alpha, power):
    bands = [c for c in rows[0] if c.startswith("frac_")] if rows else []
    worst = -math.inf
    for v in sorted({r["variant"] for r in rows}):
        rs = [r for r in rows if r["variant"] == v]
        best = math.nan
        for c in bands:
            by_t = {}
            for r in rs:
                if math.isfinite(num(r[c])):
                    by_t.setdefault(r["K"], []).append(num(r[c]))
            sds = [np.std(g, ddof=1) for g in by_t.values() if len(g) >= 2]
            n = min((len(g) for g in by_t.values()), default=0)
            if sds and n >= 2:
                d = detectable(float(np.sqrt(np.mean(np.square(sds)))) * math.sqrt(2 / n), alpha, power, sides=2,
                               dof=2 * n - 2)
                best = d if not best <= d else best
        if math.isnan(best):
            return math.nan   # a model without an estimate: every model must show the variation
        worst = max(worst, best)
    return worst if rows else math.nan


def c8(helbing_rows, tk, alpha, power):
    """Helbing's room: data/helbing.csv's rows, the verdict's T_k block (v0_min, v0_largest)."""
    by = {num(r["v0"]): r for r in helbing_rows}
    lo, hi = by.get(float(tk["v0_min"])), by.get(float(tk["v0_largest"]))
    if lo is None or hi is None or lo is hi:
        ends = sorted(by)
        lo, hi = (by[ends[0]], by[ends[-1]]) if len(ends) >= 2 else (None, None)
    if lo is None:
        return math.nan
    n1, n2 = num(lo["n_Tk"]), num(hi["n_Tk"])
    se = math.hypot(num(lo["Tk_sd"]) / math.sqrt(n1), num(hi["Tk_sd"]) / math.sqrt(n2))
    return detectable(se, alpha, power, dof=max(1, int(n1 + n2 - 2))) / num(lo["Tk_mean"])


def cost(reached, needed, seeds, core_hours, misfit=False, factor=None):
    """(factor on seeds and core-hours, (reached / needed)^2 unless the claim gives its own, seeds needed,
    core-hours needed, status): status 'reached', 'needs more runs', 'misfit-bound', 'difference-bound' (C2:
    a difference beyond the margin at too many widths, which no number of seeds brings inside) or
    'no estimate'."""
    if not math.isfinite(reached):
        return math.nan, None, math.nan, "no estimate"
    k = (reached / needed) ** 2 if factor is None else factor
    if reached <= needed:
        return k, seeds, core_hours, "reached"
    if misfit:
        return math.nan, None, math.nan, "misfit-bound"
    if not math.isfinite(k):
        return math.nan, None, math.nan, "difference-bound"
    return k, math.ceil(seeds * k), core_hours * k, "needs more runs"
