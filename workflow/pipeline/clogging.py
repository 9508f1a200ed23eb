"""Clogging statistics of sets of runs, shared by the studies: time lapses between exits, their tail exponent,
bursts, clogs (the social study's tables: workflow/studies/social/clogging.py; the obstacle study's clogging
width: workflow/studies/obstacles/clog.py).

    read_run(summary.json)     one run's lapses, its censored lapse, exit times, status
    analyse(name, runs, ...)   a set's lapse statistics (below) and its Kaplan-Meier CCDF
    ccdf_rows(name, res, km)   that CCDF thinned for a figure, with the fitted tail beside it

A *set* is the runs whose paths differ only in seed~<s> (its name: the run path between data/runs/
and /seed~). Unstable runs are counted and left out. Observables (Zuriguel et al., Sci. Rep. 4, 7324
(2014); Pastor et al., PRE 92, 062817 (2015)), from every run's exits.csv, times from the opening
of the exit (bunker.settle_time):

lapses   Delta t between consecutive exits. The time from a run's last exit to its end is a
         *censored* lapse (the next lapse is at least that long): the run stopped, either because
         nobody left for measure.clog_time s (status clogged) or at the end of its window. With the
         clog breaker on (clogs.csv), a lapse cut short by a break is censored at the break, and the
         time from the break to the next exit is not a lapse. An
         evacuation in which everyone left has no censored lapse; a run with no exit at all has none
         either (it is counted as clogged, with no lapse).
CCDF     P(Delta t >= x), the Kaplan-Meier estimate over the set's lapses with the censored ones
         (no scipy 1.10 routine takes censored data: scipy.stats.ecdf is 1.11), i.e. the
         complementary CDF of the lapses.
alpha    the tail exponent of p(Delta t) ~ Delta t^-alpha above Delta t_min = tmin_factor x the
         median lapse of the set: the maximum-likelihood estimate of the continuous power law
         (Clauset, Shalizi & Newman, SIAM Rev. 51, 661 (2009), Eq. 3.1) with right-censored lapses,
             alpha - 1 = n / sum_i ln(x_i / Delta t_min),
         n the uncensored lapses >= Delta t_min, the sum over those and the censored ones
         >= Delta t_min (a censored lapse enters only through the survival function (x/Delta t_min)^(1-alpha)).
         Without censoring, (alpha - 1) sum_i ln(x_i/Delta t_min) is Gamma(n, 1) distributed, so the
         interval at `level` is 1 + gamma.ppf((1 -+ level)/2, n) / sum (scipy.stats.gamma); with
         censoring the same formula with n the uncensored count (the asymptotic one, (alpha - 1)/sqrt(n),
         is its large-n limit). Fitted only with at least `min_tail` uncensored lapses in the tail (the
         config's clogging.min_tail, stated there with its reason: alpha - 1 has the relative standard
         error 1/sqrt(n)); with fewer, alpha and its interval are None: no exponent is printed, the
         tables show '--' and the figures the CCDF alone.
verdict  'clogged: alpha <= 2, the mean lapse diverges' when the interval lies at or below 2,
         'flowing: alpha > 2, finite mean lapse' when it lies above 2, otherwise 'undecided';
         'too few lapses' with fewer than min_tail uncensored lapses in the tail.
bursts   the exits between two lapses longer than burst_factor x the median lapse. A burst is
         complete when it begins at the opening of the exit or after such a long lapse, and ends
         before one (observed or censored, as a clog's); the last burst of a run that ended
         otherwise (window over, everyone out) is cut short and counted apart. Mean, sd and the sizes.
clogged  the fraction of runs that clog for good (status clogged: no exit for measure.clog_time s,
         the run stopped), with its Clopper-Pearson interval at `level` (scipy.stats.binomtest).
"""

import csv
import os
import re
import sys

import numpy as np
from scipy import stats

from pipeline.results import fnum, get, read_run_files

SET_RE = re.compile(r"data/runs/(?P<set>.+)/seed~(?P<seed>\d+)/summary\.json$")
CCDF_POINTS = 150  # at most this many points per set for the figure (log-spaced in rank from the tail)


def read_run(path):
    """The run's lapses (uncensored), its censored lapse (or None), exit times and status."""
    m = SET_RE.search(path.replace(os.sep, "/"))
    if not m:
        sys.exit(f"clogging: {path} is not data/runs/.../seed~S/summary.json")
    s, scene, times, opened = read_run_files(path)
    times = np.asarray(times)
    status = s.get("status", "missing")
    end = float(s["sim_time"]) - opened
    everyone_left = s.get("evacuation_time") is not None
    censored = None
    if len(times) and not everyone_left and end > times[-1]:
        censored = end - times[-1]
    lapses = np.diff(times)
    # The clog breaker (measure.clog_break, clogs.csv): a lapse that a break cut short is censored at the
    # break (it would have lasted at least that long); the time from the break to the next exit is the
    # breaker's, not the flow's, and is dropped.
    broken = np.array([])
    clogs_csv = os.path.join(os.path.dirname(path), "clogs.csv")
    if os.path.exists(clogs_csv) and len(times):
        with open(clogs_csv, newline="") as fh:
            cuts = np.array(sorted(float(row["break"]) - opened for row in csv.DictReader(fh)))
        if len(cuts):
            first = np.searchsorted(cuts, times, side="right")  # the first break after each exit
            after = cuts[np.minimum(first, len(cuts) - 1)]
            cut = (first[:-1] < len(cuts)) & (after[:-1] <= times[1:])  # a break before the next exit
            broken = after[:-1][cut] - times[:-1][cut]
            lapses = lapses[~cut]
            if censored is not None and first[-1] < len(cuts):  # the last lapse ended at a break
                censored = after[-1] - times[-1]
    return {"set": m["set"], "seed": int(m["seed"]), "status": status, "times": times,
            "lapses": lapses, "censored": censored, "broken": broken, "everyone_left": everyone_left,
            "clog_time": float(get(scene, "measure.clog_time", float("nan")))}


def power_law_mle(x, c, tmin, level, min_tail=1):
    """alpha and its interval for uncensored lapses x and censored lapses c (both arrays), above tmin; None
    (not fitted) with fewer than min_tail uncensored lapses there."""
    xt, ct = x[x >= tmin], c[c >= tmin]
    n = len(xt)
    total = float(np.sum(np.log(xt / tmin)) + np.sum(np.log(ct / tmin)))
    if n == 0 or n < min_tail or total <= 0:
        return {"n_tail": n, "n_tail_censored": len(ct), "alpha": None, "alpha_lo": None, "alpha_hi": None}
    lo_q, hi_q = (1 - level) / 2, (1 + level) / 2
    return {"n_tail": n, "n_tail_censored": len(ct), "alpha": 1 + n / total,
            "alpha_lo": 1 + stats.gamma.ppf(lo_q, n) / total, "alpha_hi": 1 + stats.gamma.ppf(hi_q, n) / total}


def verdict(fit):
    if fit["alpha"] is None:  # not fitted: fewer than min_tail lapses in the tail
        return "too few lapses"
    if fit["alpha_hi"] <= 2:
        return "clogged"
    if fit["alpha_lo"] > 2:
        return "flowing"
    return "undecided"


def kaplan_meier(x, c):
    """(values, P(Delta t >= value)) at the uncensored values, the product-limit estimate."""
    vals = np.concatenate([x, c])
    event = np.concatenate([np.ones(len(x), bool), np.zeros(len(c), bool)])
    # at equal values events come first: a lapse censored at x was at risk at x
    order = np.lexsort((~event, vals))
    vals, event = vals[order], event[order]
    at_risk = len(vals) - np.arange(len(vals))
    # S(x-) = P(Delta t >= x): the survival just before each event
    factors = np.where(event, 1 - 1 / at_risk, 1.0)
    surv_after = np.cumprod(factors)
    surv_before = np.concatenate([[1.0], surv_after[:-1]])
    return vals[event], surv_before[event]


def bursts(run, threshold):
    """(complete burst sizes, cut-short burst sizes) of one run."""
    t = run["times"]
    if len(t) == 0:
        return [], []
    breaks = np.flatnonzero(np.diff(t) > threshold)  # a long lapse after exit i
    edges = np.concatenate([[0], breaks + 1, [len(t)]])
    sizes = list(np.diff(edges).astype(int))
    # the first burst begins at the opening of the exit: complete at its start. The last one is
    # complete only when a long (censored) lapse ends it, as a clog does.
    last_complete = run["censored"] is not None and run["censored"] > threshold
    return (sizes, []) if last_complete else (sizes[:-1], sizes[-1:])


def analyse(name, runs, tmin_factor, burst_factor, level, min_tail):
    """A set's statistics (the module's docstring) and its Kaplan-Meier CCDF (values, P(Delta t >= value)),
    None without lapses; min_tail: the config's clogging.min_tail."""
    stable = [r for r in runs if r["status"] != "unstable"]
    x = np.concatenate([r["lapses"] for r in stable]) if stable else np.array([])
    c = np.array([r["censored"] for r in stable if r["censored"] is not None] +
                 [v for r in stable for v in r.get("broken", [])])
    n_clogged = sum(r["status"] == "clogged" for r in stable)
    out = {"set": name, "family": name.split("/")[0] if not name.startswith("social/")
           else "/".join(name.split("/")[:2]),
           "n_runs": len(runs), "n_unstable": len(runs) - len(stable), "n_clogged": n_clogged,
           "frac_clogged": n_clogged / len(stable) if stable else None, "clogged_lo": None, "clogged_hi": None,
           "n_exits": int(sum(len(r["times"]) for r in stable)), "n_lapses": len(x), "n_censored": len(c),
           "median": float(np.median(x)) if len(x) else None, "max_lapse": float(np.max(x)) if len(x) else None,
           "max_censored": float(np.max(c)) if len(c) else None}
    if stable:
        ci = stats.binomtest(n_clogged, len(stable)).proportion_ci(confidence_level=level, method="exact")
        out["clogged_lo"], out["clogged_hi"] = float(ci.low), float(ci.high)
    if not len(x):
        out.update({"tmin": None, "burst_threshold": None, "n_tail": 0, "n_tail_censored": 0, "alpha": None,
                    "alpha_lo": None, "alpha_hi": None, "S_tmin": None, "verdict": "too few lapses",
                    "n_bursts": 0, "burst_mean": None, "burst_sd": None, "n_bursts_cut": 0, "burst_sizes": []})
        return out, None
    tmin = tmin_factor * out["median"]
    fit = power_law_mle(x, c, tmin, level, min_tail)
    vals, surv = kaplan_meier(x, c)
    s_tmin = float(surv[vals >= tmin][0]) if np.any(vals >= tmin) else None
    threshold = burst_factor * out["median"]
    complete, cut = [], []
    for r in stable:
        a, b = bursts(r, threshold)
        complete += a
        cut += b
    out.update({"tmin": tmin, "burst_threshold": threshold, **fit, "S_tmin": s_tmin, "verdict": verdict(fit),
                "n_bursts": len(complete), "burst_mean": float(np.mean(complete)) if complete else None,
                "burst_sd": float(np.std(complete, ddof=1)) if len(complete) >= 2 else None,
                "n_bursts_cut": len(cut), "burst_sizes": [int(v) for v in complete]})
    return out, (vals, surv)


def ccdf_rows(name, res, km):
    """The CCDF, thinned to about CCDF_POINTS points, with the fitted tail beside it."""
    vals, surv = km
    # every point of the tail, fewer of the bulk: ranks log-spaced from the largest lapse down
    keep = np.unique(len(vals) - np.geomspace(1, len(vals), CCDF_POINTS).astype(int))
    rows = []
    for i in keep:
        v = float(vals[i])
        fit = None
        if res["alpha"] is not None and res["S_tmin"] is not None and v >= res["tmin"]:
            fit = res["S_tmin"] * (v / res["tmin"]) ** (1 - res["alpha"])
        rows.append([name, fnum(v), fnum(float(surv[i])), fnum(fit)])
    return rows
