"""What the judgement of every claim shares: the outcomes of a part, a claim's verdict from its parts
(combine, the module docstring of pipeline.claims), and the readers of the data the claims are judged
on: the means of data/<exp>.csv, the seeds of data/<exp>_runs.csv, the fits of data/<exp>_fit.json."""

import json
import math
import os

import numpy as np

from pipeline.tex import num, read_csv

HOLDS, FAILS, INCONCLUSIVE, UNTESTABLE, NOT_TESTED = "holds", "fails", "inconclusive", "untestable", "not tested"
VERDICTS = ("reproduced", "partly", "not reproduced", "inconclusive", "untestable", "not tested")
# best first: with two fitted forms the better verdict counts
RANK = ("reproduced", "partly", "inconclusive", "untestable", "not reproduced", "not tested")


def combine(parts):
    """A claim's verdict from its parts' outcomes (the module docstring of pipeline.claims)."""
    parts = list(parts)
    if not parts or all(p == NOT_TESTED for p in parts):
        return "not tested"
    if all(p == HOLDS for p in parts):
        return "reproduced"
    if FAILS in parts:
        return "partly" if HOLDS in parts else "not reproduced"
    return "untestable" if UNTESTABLE in parts else "inconclusive"


def best(verdicts):
    return min(verdicts, key=RANK.index) if verdicts else "not tested"


def series(rows):
    """value -> {D_over_d: (Q, err)} of the points with a flow rate."""
    out = {}
    for r in rows:
        q, e = num(r["Q_mean"]), num(r["Q_err"])
        if math.isfinite(q):
            out.setdefault(r["value"], {})[round(num(r["D_over_d"]), 6)] = (q, e if math.isfinite(e) else 0.0)
    return out


def seed_values(rows):
    """value -> {D_over_d: array of the flow rates of the runs with status ok} (data/<exp>_runs.csv): the
    column Q (the flowing-state rate where the clog breaker is on, aggregate.py), else flow_rate."""
    out = {}
    for r in rows:
        q = num(r["Q"]) if r.get("Q") not in (None, "") else num(r["flow_rate"])
        if r.get("status") == "ok" and math.isfinite(q):
            out.setdefault(r["value"], {}).setdefault(round(num(r["D_over_d"]), 6), []).append(q)
    return {v: {x: np.array(q) for x, q in d.items()} for v, d in out.items()}


def compare(a, b, sigmas):
    """(the points a and b share, the number where a > b significantly, where b > a significantly):
    by more than `sigmas` combined standard errors."""
    common = sorted(set(a) & set(b))
    higher = sum(a[x][0] - b[x][0] > sigmas * math.hypot(a[x][1], b[x][1]) for x in common)
    lower = sum(b[x][0] - a[x][0] > sigmas * math.hypot(a[x][1], b[x][1]) for x in common)
    return common, higher, lower


def form_value(fit, x):
    """A fitted form at x = D/d (analysis/src/fit.cpp): C (x - k)^beta (power: k = 0; beverloo, beverloo_fixed),
    or Janda's C (1 - a1 exp(-x / (2 a2))) x^beta (beta fixed)."""
    if fit["model"] == "janda":
        return fit["C"] * (1 - fit["a1"] * math.exp(-x / (2 * fit["a2"]))) * x ** fit["beta"]
    z = x - (fit.get("k") or 0.0)
    return fit["C"] * z ** fit["beta"] if z > 0 else math.nan


def rms_relative(fit, points):
    """The relative rms residual sqrt(mean(((Q - form) / form)^2)) of a converged fit over the series'
    means [(D/d, Q)]: how large its misfit is in practice (NaN without a fit)."""
    if not fit.get("converged") or not points:
        return math.nan
    r = [(q - form_value(fit, x)) / form_value(fit, x) for x, q in points]
    return float(math.sqrt(np.mean(np.square(r)))) if all(math.isfinite(v) for v in r) else math.nan


def load_fits(paths):
    """[(experiment, group, model, {"power": fit, "beverloo": fit, "beverloo_fixed": fit, "janda": fit})] of
    every fitted series, failed fits included (they count); each fit gains rms_rel (rms_relative over the
    series' means in data/<exp>.csv)."""
    out = []
    for p in paths:
        exp = os.path.basename(p)[: -len("_fit.json")]
        with open(p) as fh:
            fits = json.load(fh)["fits"]
        means = read_csv(os.path.join(os.path.dirname(p), f"{exp}.csv"))
        model_of = {r["value"]: r["model"] for r in means}
        points = {}
        for r in means:
            if math.isfinite(num(r.get("Q_mean", "nan"))):
                points.setdefault(r["value"], []).append((num(r["D_over_d"]), num(r["Q_mean"])))
        groups = {}
        for fit in fits:
            fit["rms_rel"] = rms_relative(fit, points.get(fit["group"], []))
            groups.setdefault(fit["group"], {})[fit["model"]] = fit
        for g, forms in groups.items():
            out.append((exp, g, model_of.get(g, ""), forms))
    return out
