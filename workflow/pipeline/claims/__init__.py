"""The paper's claims C1-C8 (config/published.yaml) judged on the data, one module a claim, by criteria
stated in each module's docstring, in the claims table (paper/generated/claims.tex) and in
data/claims.json; workflow/scripts/claims.py is the entry the rule `claims` runs.

Each claim is split into parts; each part *holds*, *fails*, is *inconclusive* (the data cannot
decide: an interval too wide, an equivalence neither shown nor refuted, a failed fit) or
*untestable at this precision* (the confidence interval of a difference is wider than the gap it
is asked to order), or *not tested* (no data). A claim is *reproduced* when every part holds,
*partly* when some hold and some fail, *not reproduced* when some fail and none holds,
*untestable* / *inconclusive* when none fails and some cannot be decided (untestable if any part
is), *not tested* when no part has data (common.combine). A difference is significant when it exceeds
SIGMAS combined standard errors sqrt(err1^2 + err2^2) (Q_err of data/<exp>.csv), and a property of a
series holds when it holds at a fraction MAJORITY of the widths; the tests run at level ALPHA.

    common            the outcomes and verdicts, combine, best; the readers of means, seeds and fits
    exponents         C1 granular exponents, C7 the pedestrian exponent (data/<exp>_fit.json)
    friction          C2 mu != 0 similar, mu = 0 faster
    polydispersity    C3 poly faster than mono, the more so the wider the exit
    speed             C4 a larger v0 flows faster, no significant decrease
    orderings         C5 the orderings of Table 1
    force_network     C6 non-democratic forces that change with time
    faster_is_slower  C8 faster is slower with a social repulsion
    precision         every claim's precision reached and needed (config `precision:`), and its cost
    report            data/claims.json, paper/generated/claims.tex and claims_vars.tex
The tests themselves (Welch, TOST, Holm) are pipeline.stats's.
"""

import json
import math
import os

from pipeline.claims import exponents, faster_is_slower, force_network, friction, orderings, polydispersity, precision, speed
from pipeline.claims.common import load_fits, seed_values, series
from pipeline.tex import num, read_csv


def size_of(paths):
    """(seeds per point, core-hours) of the experiments whose means files (data/<exp>.csv) are `paths`:
    the largest n_runs of a point, and the runs' wall_seconds summed."""
    rows = [r for p in paths for r in read_csv(p)]
    seeds = max((int(num(r["n_runs"])) for r in rows if math.isfinite(num(r.get("n_runs", "nan")))), default=0)
    return seeds, sum(num(r["wall_seconds"]) for r in rows if math.isfinite(num(r["wall_seconds"]))) / 3600


def judge(a, pub):
    """{claim: {"verdict", "criterion", "evidence", ...}} of C1-C8; a: the inputs' paths and the
    thresholds, named as the entry's arguments (workflow/scripts/claims.py); pub: published.yaml."""
    S, M = a.sigmas, a.majority
    P = a.precision
    close = float(P["close_rms"])
    results = {}
    fits = load_fits(a.fits)
    gran = [x for x in fits if x[2] == "granular"]
    ped = [x for x in fits if x[0] == a.pedestrian]
    pb = pub["power_law"]["pedestrian_beta"]
    tell = (exponents.BEVERLOO_BETA, float(pb["value"]))
    lo, hi = pub["power_law"]["granular_beta_range"]
    results["C1"] = exponents.judge_c1(gran, lo, hi, a.max_interval, a.alpha, tell, close)
    results["C2"] = friction.judge_c2(series(read_csv(a.friction)), seed_values(read_csv(a.friction_runs)),
                                      S, M, a.similar, a.alpha)
    results["C3"] = polydispersity.judge_c3(series(read_csv(a.poly)), S, M)
    results["C4"] = speed.judge_c4(series(read_csv(a.speed)), seed_values(read_csv(a.speed_runs)), S, M, a.alpha)
    t1 = {(r["model"], round(num(r["aspect_ratio"]), 3)): (num(r["Q_mean"]), num(r["Q_err"]), int(num(r["n_ok"])))
          for r in read_csv(a.table1)}
    results["C5"] = orderings.judge_c5(t1, pub["table1"], S)
    results["C6"] = force_network.judge_c6(read_csv(a.forces), a.alpha)
    results["C7"] = exponents.judge_c7(ped, gran, pb["value"] - pb["err"], pb["value"] + pb["err"], a.max_interval,
                                       a.alpha, tell, close)
    results["C8"] = faster_is_slower.judge_c8(a.helbing_verdict, a.social_verdict)

    # precision reached against needed, and the cost of reaching it (pipeline.claims.precision)
    power, alpha = float(P["power"]), a.alpha
    means_of = {os.path.basename(p)[: -len("_fit.json")]: os.path.join(os.path.dirname(p), os.path.basename(p)[: -len("_fit.json")] + ".csv")
                for p in a.fits}
    reached, sources, misfit = {}, {}, {}
    for c, group in (("C1", gran), ("C7", ped)):
        form = exponents.best_form(results[c]["per_form"])
        reached[c], misfit[c] = precision.exponents([forms for _, _, _, forms in group], form, alpha)
        sources[c] = sorted({means_of[e] for e, _, _, _ in group})
    friction_means = series(read_csv(a.friction))
    nonzero = sorted((v for v in friction_means if num(v) != 0 and math.isfinite(num(v))), key=num)
    if not math.isclose(float(P["C2"]["needed"]), a.similar):
        raise ValueError(f"config precision.C2.needed = {P['C2']['needed']} must equal claims.similar = {a.similar} "
                         "(C2's target is TOST's margin)")
    reached["C2"], factor = precision.c2(seed_values(read_csv(a.friction_runs)), nonzero, alpha, M, a.similar)
    reached["C3"] = precision.c3(series(read_csv(a.poly)), alpha, power, M)
    reached["C4"] = precision.c4(series(read_csv(a.speed)), alpha, power)
    reached["C5"] = precision.c5(t1, pub["table1"], alpha, power)
    reached["C6"] = precision.c6(read_csv(a.forces), alpha, power)
    with open(a.helbing_verdict) as fh:
        tk = json.load(fh)["measures"]["T_k"]
    reached["C8"] = precision.c8(read_csv(a.helbing_means), tk, alpha, power)
    sources.update({"C2": [a.friction], "C3": [a.poly], "C4": [a.speed], "C5": [a.table1], "C6": [a.table1],
                    "C8": [a.helbing_means]})
    for c, r in results.items():
        seeds, hours = size_of(sources[c])
        needed = float(P[c]["needed"])
        k, n, h, status = precision.cost(reached[c], needed, seeds, hours, misfit.get(c, False),
                                         factor if c == "C2" else None)
        r["precision"] = {"what": P[c]["what"], "why": P[c]["why"], "reached": float(reached[c]), "needed": needed,
                          "seeds": seeds, "core_hours": float(hours), "factor": float(k), "seeds_needed": n,
                          "core_hours_needed": float(h), "status": status,
                          "affordable": bool(status == "reached" or (status == "needs more runs"
                                                                      and h <= float(P["budget_core_hours"])))}
    return results
