"""The design step (issue 30, item 2): from a pilot's runs, each experiment's variance per seed and per second of
window, its cost, and the seeds and window that reach its claims' precision targets; stdlib + numpy.

Model of a run's flow rate (relative to its point's mean, so that points of different Q pool):

    Var(Q_run / Q) = s_b^2 + s_T^2 / T

s_T^2 / T is the scatter a finite window T leaves (a stationary flow: what the run's own block error
Q_stderr estimates, so s_T^2 = mean over runs of (Q_stderr / Q)^2 T); s_b^2 is what seeds add beyond it (the
initial packing, a clog): the pooled variance between a point's seeds less the mean within-run part, floored
at 0. The mean over n seeds of one point then has Var = (s_b^2 + s_T^2 / T) / n.

Cost of a run, in core-seconds: c0 + c1 T, c1 = wall_seconds / sim_time (the engine's cost per simulated
second, the pilot's median), c0 = c1 (sim_time - T) (the settle and the transient before the window).

Allocation, for a target relative standard error e of a point's mean: the window minimising n (c0 + c1 T) under
(s_b^2 + s_T^2 / T) / n <= e^2 is T* = sqrt(c0 s_T^2 / (c1 s_b^2)) (the classical two-stage optimum; any T when
s_b = 0 makes longer windows cheaper, so T* = the cap), kept within [the pilot's window, max_window]; then
n = max(min_seeds, ceil((s_b^2 + s_T^2 / T) / e^2)).
"""

import math

import numpy as np


def estimate(runs):
    """{s_b2, s_T2, c0, c1, T, n, points, se_rel} of one experiment from its pilot runs: dicts with point
    (any hashable), Q, Q_stderr, T (window, s), wall_seconds, sim_time. se_rel: the pilot's mean relative
    standard error of a point's mean over its seeds."""
    by = {}
    for r in runs:
        if all(math.isfinite(r[k]) for k in ("Q", "Q_stderr", "T")) and r["Q"] > 0:
            by.setdefault(r["point"], []).append(r)
    within, between, dof, se = [], 0.0, 0, []
    for rs in by.values():
        q = np.array([r["Q"] for r in rs])
        within += [(r["Q_stderr"] / r["Q"]) ** 2 * r["T"] for r in rs]
        if len(rs) >= 2:
            between += float(np.sum((q / q.mean() - 1) ** 2))
            dof += len(rs) - 1
            se.append(float(np.std(q / q.mean(), ddof=1)) / math.sqrt(len(rs)))
    T = float(np.median([r["T"] for rs in by.values() for r in rs])) if by else math.nan
    s_T2 = float(np.mean(within)) if within else math.nan
    pooled = between / dof if dof else math.nan
    s_b2 = max(0.0, pooled - s_T2 / T) if math.isfinite(pooled) else math.nan
    c1 = float(np.median([r["wall_seconds"] / r["sim_time"] for rs in by.values() for r in rs if r["sim_time"] > 0]))
    c0 = c1 * max(0.0, float(np.median([r["sim_time"] - r["T"] for rs in by.values() for r in rs])))
    return {"s_b2": s_b2, "s_T2": s_T2, "c0": c0, "c1": c1, "T": T, "points": len(by),
            "n": max((len(rs) for rs in by.values()), default=0), "se_rel": float(np.mean(se)) if se else math.nan}


def allocate(est, target_se, min_seeds=3, max_window=math.inf):
    """(n, T, core-hours of the whole experiment) reaching `target_se` (relative SE of a point's mean)."""
    s_b2, s_T2, c0, c1 = est["s_b2"], est["s_T2"], est["c0"], est["c1"]
    lo = est["T"]
    if s_b2 > 0 and c1 > 0:
        T = math.sqrt(c0 * s_T2 / (c1 * s_b2))
    else:
        T = max_window if math.isfinite(max_window) else lo
    T = min(max(T, lo), max(lo, max_window))
    n = max(min_seeds, math.ceil((s_b2 + s_T2 / T) / target_se ** 2))
    return n, T, est["points"] * n * (c0 + c1 * T) / 3600


def seeds_only(n_pilot, factor, min_seeds=3):
    """Seeds for a quantity that only seeds shrink (an evacuation time, a share over force times): the pilot's
    times (reached / needed)^2."""
    return max(min_seeds, math.ceil(n_pilot * factor))


def seeds_for_effect(a, b, alpha, power, min_seeds=3, cap=10000):
    """Seeds a side for a one-sided Welch test at alpha to find the pilot's observed difference mean(a) - mean(b)
    with `power` (Student t quantiles with 2n - 2 degrees of freedom, iterated): what a profile needs to reach
    the pilot's verdict on that difference. None when the pilot shows no difference of that sign."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    d = a.mean() - b.mean()
    if not d > 0 or len(a) < 2 or len(b) < 2:
        return None
    from scipy import stats
    var = 0.5 * (a.var(ddof=1) + b.var(ddof=1))
    n = min_seeds
    while n < cap:
        q = float(stats.t.ppf(1 - alpha, 2 * n - 2)) + float(stats.t.ppf(power, 2 * n - 2))
        if 2 * q * q * var / d ** 2 <= n:
            return n
        n += 1
    return cap


def seeds_for_rate_ratio(clogs_per_seed, ratio, alpha, power, min_seeds=3):
    """Seeds a point for a one-sided test of a lower clog rate per exit to find a true ratio `ratio` (< 1) of
    the obstacle-free rate with `power`, at level alpha (Holm's strictest: the family's alpha / m): in the
    normal approximation of ln(rate ratio), var = 1 / k + 1 / k0 with k0 = n c and k = n c ratio clogs
    (c = the obstacle-free point's clogs per seed), so n = (z(1 - alpha) + z(power))^2 (1 + 1 / ratio) /
    (c ln(ratio)^2). None without clogs to estimate c."""
    from scipy import stats
    if not clogs_per_seed > 0 or not 0 < ratio < 1:
        return None
    q = float(stats.norm.ppf(1 - alpha)) + float(stats.norm.ppf(power))
    return max(min_seeds, math.ceil(q * q * (1 + 1 / ratio) / (clogs_per_seed * math.log(ratio) ** 2)))


def fund(seeds, needs, cost, budget):
    """Seeds per model (several widths sharing a model's seeds) within a budget: `seeds` the present seeds a
    model, `needs` [(model, width, seeds needed)], cost(model, n) in core-hours. Each need raises its model's
    seeds to what it asks for, cheapest increment first, while the total cost stays within the budget.
    Returns (seeds a model, the needs funded, the needs left out with the core-hours each alone would cost)."""
    n = dict(seeds)
    total = lambda s: sum(cost(m, k) for m, k in s.items())
    funded, left = [], []
    for m, w, k in sorted(needs, key=lambda x: cost(x[0], max(n[x[0]], x[2])) - cost(x[0], n[x[0]])):
        trial = {**n, m: max(n[m], k)}
        if total(trial) <= budget:
            n = trial
            funded.append((m, w, k))
        else:
            left.append((m, w, k, total(trial)))
    return n, funded, left


def source_text(design):
    """Where a profile's seeds and windows come from, for the paper (config `design:`, tools/design.py's record)."""
    from pipeline.tex import esc, f
    if not design:
        return "chosen by hand (the profile names no design overlay)"
    p = design.get("pilot", {})
    return (f"sized by the design step (tools/design.py) from the pilot {esc(str(p.get('profile', '?')))} profile at "
            f"{esc(str(p.get('commit', '?')))}, within {f(float(design.get('budget_core_hours', math.nan)), 2)} "
            f"core-hours per claim")
