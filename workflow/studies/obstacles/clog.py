"""Clogging with an obstacle, and claim C10: at the clogging width (the block's clogging.model at
clogging.D_over_d, the clog breaker on), per point:

    clogs, exits      summed over its stable seeds (summary.json: clogs_in_window, exits_in_window; a run
                      that clogged for good, status clogged, adds its last clog: `stuck` counts them)
    <s> = exits / clogs   the mean avalanche size (exits between clogs)
    rho               the clog rate per exit against the obstacle-free point's, (k / E) / (k0 / E0); given
                      K = k + k0 clogs, k ~ Binomial(K, pi) with pi = E rho / (E rho + E0), so the exact
                      (Clopper-Pearson) interval of pi gives rho's, and binomtest(k, K, E / (E + E0),
                      'less') the one-sided p of rho < 1
    R = 1 / rho       the reduction factor of clogging (Zuriguel et al., PRL 107, 278001 (2011): up to
                      about 100), its interval [1 / rho_hi, 1 / rho_lo]
and the lapse statistics of pipeline.clogging (its read_run and analyse: the median lapse, the tail
exponent alpha of the lapses' distribution, the bursts) per point.
"""

import math

from scipy import stats

from pipeline import clogging
from pipeline.stats import holm

ZURIGUEL = 100.0  # the reduction of the clogging probability Zuriguel et al. reported, "two orders of magnitude"
HALVING = 2.0     # not reproduced: a reduction by this factor excluded at every point

CRITERION_C10 = (
    "At the clogging width ($D/d = {D:g}$, {model}, clog breaker {clog_break:g}~s), for each obstacle point: the "
    "clog rate per exit against the obstacle-free point's, exact conditional binomial test of a lower rate "
    "(one-sided), Holm over the points at $\\alpha = {alpha:g}$. Reproduced when some point's test rejects; not "
    "reproduced when none does and every point's {level:g}\\,\\% interval of the reduction factor $R$ lies "
    "below {halving:g} (a halving of the clog rate excluded); inconclusive otherwise (too few clogs). "
    "Zuriguel's magnitude (about {zuriguel:g}) is compared apart: reached when the largest $R$'s interval "
    "lies above it, consistent when it contains it, smaller when it lies below"
)


def rate_ratio(k, E, k0, E0, level=0.95):
    """rho = (k/E) / (k0/E0), its exact interval (lo, hi) and the one-sided p of rho < 1; NaNs without
    clogs (K = 0) or exits."""
    K = k + k0
    if K == 0 or E <= 0 or E0 <= 0:
        return math.nan, math.nan, math.nan, math.nan
    rho = (k / E) / (k0 / E0) if k0 else math.inf
    t = stats.binomtest(k, K, E / (E + E0), alternative="less")
    ci = stats.binomtest(k, K).proportion_ci(confidence_level=level, method="exact")

    def to_rho(pi):
        return math.inf if pi >= 1 else pi / (1 - pi) * E0 / E

    return rho, to_rho(ci.low), to_rho(ci.high), float(t.pvalue)


def inv(x):
    return math.inf if x == 0 else (0.0 if math.isinf(x) else 1 / x)


def rows(points, model, D, level, tmin_factor, burst_factor, min_tail, paths):
    """The clogging width's points with their reduction factors and lapse statistics; paths: point key ->
    its runs' summary.json paths; min_tail: the config's clogging.min_tail (no exponent below it)."""
    at = [p for p in points if p["model"] == model and p["D_over_d"] == float(D)]
    base = next(p for p in at if p["size"] is None)
    out = []
    for p in at:
        rho, lo, hi, pv = rate_ratio(p["clogs"], p["exits"], base["clogs"], base["exits"], level)
        key = (p["model"], p["D_over_d"], p["size"], p["h"])
        runs = [clogging.read_run(s) for s in paths[key]]
        lapse, _ = clogging.analyse(runs[0]["set"], runs, tmin_factor, burst_factor, level, min_tail)
        out.append({"size": p["size"], "h": p["h"], "n": p["n"], "stuck": p["stuck"], "clogs": p["clogs"], "exits": p["exits"],
                    "s_mean": p["s_mean"], "rho": rho, "R": inv(rho), "R_lo": inv(hi), "R_hi": inv(lo),
                    "p": pv if p["size"] is not None else math.nan, "ratio": p["ratio"], "ratio_se": p["ratio_se"],
                    "median_lapse": lapse["median"], "alpha": lapse["alpha"], "alpha_lo": lapse["alpha_lo"],
                    "alpha_hi": lapse["alpha_hi"], "tail": lapse["verdict"], "reduced": None})
    return out


def judge_c10(crows, alpha):
    """Holm over the obstacle points with clogs to test; the verdict (CRITERION_C10) and Zuriguel's
    magnitude at the point of the largest R."""
    family = [r for r in crows if r["size"] is not None and math.isfinite(r["p"])]
    for r, rej in zip(family, holm([r["p"] for r in family], alpha)):
        r["reduced"] = bool(rej)
    if any(r["reduced"] for r in family):
        verdict = "reproduced"
    elif family and all(r["R_hi"] < HALVING for r in family):
        verdict = "not reproduced"
    else:
        verdict = "inconclusive"
    obs = [r for r in crows if r["size"] is not None and not math.isnan(r["R"])]
    top = max(obs, key=lambda r: (r["R_lo"], r["R"])) if obs else None
    if top is None:
        magnitude = "not measured"
    elif top["R_lo"] > ZURIGUEL:
        magnitude = "reaches"
    elif top["R_hi"] >= ZURIGUEL:
        magnitude = "is consistent with"
    else:
        magnitude = "falls short of"
    return {"verdict": verdict, "family": len(family), "top": top, "magnitude": magnitude}
