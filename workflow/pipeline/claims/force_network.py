"""C6: the contact forces are non-democratic and change with time (data/forces.csv).

"Non-democratic": the top 10 % of the relative loads (f_sum over a smooth load field fitted to the
position, workflow/scripts/forces.py) carry >= 2 equal shares (TOP10_SHARE), by the one-sided Student t
bound over seeds (each seed's mean over force times): a load that only grows with depth is democratic.
"Changes with time": a one-way ANOVA (scipy f_oneway) of each band's fraction over the force times, the
seeds as replicates (between-time vs between-seed variance), Holm over the bands."""

import math

import numpy as np
from scipy import stats

from pipeline.claims.common import FAILS, HOLDS, INCONCLUSIVE, NOT_TESTED, combine
from pipeline.stats import holm
from pipeline.tex import esc, f, num, p_is

TOP10_SHARE = 0.2  # the 10 % most loaded carry at least twice an equal share (2 x 10 %)


def judge_c6(rows, alpha):
    """rows: data/forces.csv. Per variant: relative top-10 share >= TOP10_SHARE (t bound over
    seeds) and some band fraction varying over the force times beyond the seeds' scatter (ANOVA)."""
    band_cols = [c for c in rows[0] if c.startswith("frac_")] if rows else []
    parts, ev, tally = [], [], {"nondemo": 0, "varies": 0, "models": 0}
    by_var = {}
    for r in rows:
        by_var.setdefault(r["variant"], []).append(r)
    for v, rs in by_var.items():
        seeds = sorted({r["seed"] for r in rs})
        per_seed = [np.nanmean([num(r["top10_share_relative"]) for r in rs if r["seed"] == s]) for s in seeds]
        per_seed = np.array([x for x in per_seed if math.isfinite(x)])
        if len(per_seed) >= 2:
            m, sem = per_seed.mean(), per_seed.std(ddof=1) / math.sqrt(len(per_seed))
            q = stats.t.ppf(1 - alpha, len(per_seed) - 1)
            lo_b, hi_b = m - q * sem, m + q * sem
            nondemo = HOLDS if lo_b >= TOP10_SHARE else FAILS if hi_b < TOP10_SHARE else INCONCLUSIVE
        else:
            m, lo_b, hi_b, nondemo = (per_seed.mean() if len(per_seed) else float("nan")), float("nan"), float("nan"), INCONCLUSIVE
        raw = np.nanmean([num(r["top10_share"]) for r in rs])
        pvals = []
        for c in band_cols:
            groups = {}
            for r in rs:
                if math.isfinite(num(r[c])):
                    groups.setdefault(r["K"], []).append(num(r[c]))
            groups = [g for g in groups.values() if g]
            within = sum(len(g) - 1 for g in groups)
            if len(groups) >= 2 and within > 0 and np.var(np.concatenate(groups)) > 0:
                with np.errstate(all="ignore"):
                    p = stats.f_oneway(*groups).pvalue
                pvals.append(float(p) if math.isfinite(p) else 1.0)
        if pvals:
            nvary = int(holm(pvals, alpha).sum())
            varies = HOLDS if nvary else FAILS
        else:
            nvary, varies = 0, NOT_TESTED
        parts += [nondemo, varies]
        tally["models"] += 1
        tally["nondemo"] += nondemo == HOLDS
        tally["varies"] += varies == HOLDS
        ev.append(f"{esc(v)}: top 10\\% carry {f(raw * 100, 2)}\\% ({f(m * 100, 2)}\\% relative, bounds over "
                  f"{len(per_seed)} seeds {f(lo_b * 100, 2)}--{f(hi_b * 100, 2)}\\%, {nondemo}); bands varying "
                  f"{nvary} of {len(pvals)} ("
                  + (f"smallest {p_is(min(pvals))}" if pvals else "none testable") + f", {varies})")
    return {
        "verdict": combine(parts),
        "reason": (f"non-democratic in {tally['nondemo']} of {tally['models']} models, varying with time in "
                   f"{tally['varies']} of {tally['models']}"),
        "criterion": f"in every model of the original Table 1 the 10\\% largest relative loads (summed contact force "
                     f"over a quadratic fit of it to the particle's position, so that a load growing only with depth "
                     f"is democratic) carry $\\geq{f(TOP10_SHARE * 100, 2)}$\\% of the relative load (twice an equal "
                     f"share; one-sided Student $t$ bound over seeds), and the fraction of particles in some force band "
                     f"varies between force times more than between seeds (one-way ANOVA over times, seeds as "
                     f"replicates, Holm over the bands, level {f(alpha, 2)})",
        "evidence": "; ".join(ev),
    }
