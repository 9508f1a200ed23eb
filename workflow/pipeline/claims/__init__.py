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
    report            data/claims.json, paper/generated/claims.tex and claims_vars.tex
The tests themselves (Welch, TOST, Holm) are pipeline.stats's.
"""

from pipeline.claims import exponents, faster_is_slower, force_network, friction, orderings, polydispersity, speed
from pipeline.claims.common import load_fits, seed_values, series
from pipeline.tex import num, read_csv


def judge(a, pub):
    """{claim: {"verdict", "criterion", "evidence", ...}} of C1-C8; a: the inputs' paths and the
    thresholds, named as the entry's arguments (workflow/scripts/claims.py); pub: published.yaml."""
    S, M = a.sigmas, a.majority
    results = {}
    fits = load_fits(a.fits)
    gran = [x for x in fits if x[2] == "granular"]
    ped = [x for x in fits if x[0] == a.pedestrian]
    pb = pub["power_law"]["pedestrian_beta"]
    tell = (exponents.BEVERLOO_BETA, float(pb["value"]))
    lo, hi = pub["power_law"]["granular_beta_range"]
    results["C1"] = exponents.judge_c1(gran, lo, hi, a.max_interval, a.alpha, tell)
    results["C2"] = friction.judge_c2(series(read_csv(a.friction)), seed_values(read_csv(a.friction_runs)),
                                      S, M, a.similar, a.alpha)
    results["C3"] = polydispersity.judge_c3(series(read_csv(a.poly)), S, M)
    results["C4"] = speed.judge_c4(series(read_csv(a.speed)), seed_values(read_csv(a.speed_runs)), S, M, a.alpha)
    t1 = {(r["model"], round(num(r["aspect_ratio"]), 3)): (num(r["Q_mean"]), num(r["Q_err"]), int(num(r["n_ok"])))
          for r in read_csv(a.table1)}
    results["C5"] = orderings.judge_c5(t1, pub["table1"], S)
    results["C6"] = force_network.judge_c6(read_csv(a.forces), a.alpha)
    results["C7"] = exponents.judge_c7(ped, gran, pb["value"] - pb["err"], pb["value"] + pb["err"], a.max_interval,
                                       a.alpha, tell)
    results["C8"] = faster_is_slower.judge_c8(a.helbing_verdict, a.social_verdict)
    return results
