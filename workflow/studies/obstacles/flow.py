"""Q against the obstacle's height and size, the exit's phi_c and v_c, the power calculation and claim C9.

Per run (summary.json): Q, the flowing-state rate flow_rate_flowing where the clog breaker is on
(measure.clog_break > 0; docs/outputs.md "Clogs"), else flow_rate, as the sweeps' aggregate takes it;
the clogs and exits in the window; the exit-line fields (fields.csv).
Per point (model, D/d, size, h; its seeds): Q mean, SD, SE = SD / sqrt(n); the ratio r = Q / Q0 to the
obstacle-free point of the same model and width (same seeds, independent runs) with its error by
propagation, se_r = r sqrt((se / Q)^2 + (se0 / Q0)^2); the one-sided Welch p of Q > Q0; the seeds' fields
averaged and fitted with Janda's profiles (pipeline.profiles.centre_fits: v_c, phi_c), their ratios to the
obstacle-free point's.
Power (per model and width, from the obstacle-free point as the pilot): sigma, the seeds' SD of Q0 with 3
seeds or more, else the RMS of the runs' block errors (a run's own estimate of its scatter); the seeds per
arm to detect a change delta Q0 with a one-sided test at alpha / m (m the family's size: Holm's first,
strictest step) and power `power`, in the normal approximation
    n = ceil(2 (z(1 - alpha/m) + z(power))^2 (sigma / (delta Q0))^2).
"""

import math
import os

import numpy as np
from scipy import stats

from pipeline.stats import holm, welch_p
from pipeline.profiles import centre_fits, read_profile

CRITERION_C9 = (
    "The family: every obstacle point (model, $D/d$, size, $h$) with at least 2 seeds there and at the "
    "obstacle-free point of its model and width. At each, a one-sided Welch test of $Q(h) > Q_0$ on the seeds' "
    "$Q$; Holm's correction over the whole family at $\\alpha = {alpha:g}$ (decided before the runs); $Q$ "
    "is the runs' flowing-state rate, and a point where a run clogged for good (the clog breaker did not "
    "restart the flow) counts as no raise ($p = 1$, and its bound as below the margin). "
    "Reproduced when some point's test rejects; not reproduced when none does and at every point the "
    "one-sided {level:g}\\,\\% upper bound of $Q/Q_0$ (its propagated error, Student $t$ with "
    "$\\min(n, n_0) - 1$ degrees of freedom) lies below $1 + \\delta$, $\\delta = {delta_pct:g}\\,\\%$ "
    "(a raise of $\\delta$ excluded everywhere); inconclusive otherwise. A model's verdict reads the same "
    "corrected tests on its own points"
)


def q_of(s, clog_break):
    """A run's Q and its block error: the flowing-state rate with the clog breaker on (clog_break > 0, s),
    else the plain one (workflow/scripts/aggregate.py's choice)."""
    if clog_break > 0 and s.get("flow_rate_flowing") is not None:
        return float(s["flow_rate_flowing"]), float(s.get("flow_rate_flowing_stderr") or math.nan)
    q = s.get("flow_rate")
    return (float(q) if q is not None else math.nan), float(s.get("flow_rate_stderr") or math.nan)


def read(points, summaries):
    """One row per run (the design's points and their summary.json, in the same order) and its profiles."""
    rows = []
    for p, path in zip(points, summaries):
        s, scene, prof = read_profile(path)
        q, q_err = q_of(s, float((scene.get("measure") or {}).get("clog_break") or 0))
        rows.append({"model": p["model"], "D_over_d": p["D_over_d"], "size": p["size"], "h": p["h"],
                     "seed": p["seed"], "status": s.get("status", "missing"), "Q": q, "Q_stderr": q_err,
                     "clogs": int(s.get("clogs_in_window") or 0), "exits": int(s.get("exits_in_window") or 0),
                     "wall_seconds": float(s.get("wall_seconds") or 0), "sim_time": float(s.get("sim_time") or 0),
                     "exit_width": float(scene["bunker"]["exit_width"]), "dir": os.path.dirname(path),
                     "_prof": prof})
    return rows


def ratio(q, se, q0, se0):
    """Q / Q0 and its propagated standard error (independent estimates)."""
    if not (q0 > 0 and math.isfinite(q)):
        return math.nan, math.nan
    r = q / q0
    return r, abs(r) * math.hypot(se / q if q else 0.0, se0 / q0)


def power_n(sigma, q0, delta, alpha, power, m=1):
    """Seeds per arm to detect a change delta q0 (one-sided, level alpha / m, power `power`); normal
    approximation. NaN without a positive sigma and q0."""
    if not (sigma > 0 and q0 > 0 and delta > 0):
        return math.nan
    z = stats.norm.ppf(1 - alpha / m) + stats.norm.ppf(power)
    return int(math.ceil(2 * (z * sigma / (delta * q0)) ** 2))


def key(r):
    return (r["model"], r["D_over_d"], r["size"], r["h"])


def summarise(rows):
    """One row per point (config order), the obstacle-free point's statistics beside each."""
    groups = {}
    for r in rows:
        groups.setdefault(key(r), []).append(r)
    out = []
    for (model, D, size, h), rs in groups.items():
        ok = [r for r in rs if r["status"] == "ok" and math.isfinite(r["Q"])]
        q = np.array([r["Q"] for r in ok])
        n = len(q)
        sd = float(np.std(q, ddof=1)) if n >= 2 else math.nan
        block = float(np.sqrt(np.mean([r["Q_stderr"] ** 2 for r in ok]))) if ok else math.nan
        prof = [r["_prof"] for r in ok]
        vc = phic = math.nan
        if prof:
            x = prof[0]["x"]
            v = -np.mean([p["vy"] for p in prof], axis=0)
            phi = np.mean([p["phi"] for p in prof], axis=0)
            vc, _, phic, _ = centre_fits(x, v, phi, ok[0]["exit_width"] / 2)
        # clogging counts every stable run; a run that clogged for good (the breaker did not restart it:
        # status clogged) adds its last clog
        stable = [r for r in rs if r["status"] in ("ok", "clogged")]
        stuck = sum(r["status"] == "clogged" for r in rs)
        clogs, exits = sum(r["clogs"] for r in stable) + stuck, sum(r["exits"] for r in stable)
        out.append({"model": model, "D_over_d": D, "size": size, "h": h, "runs": len(rs), "n": n, "stuck": stuck,
                    "Q_mean": float(np.mean(q)) if n else math.nan, "Q_sd": sd,
                    "Q_se": sd / math.sqrt(n) if n >= 2 else math.nan, "Q_block": block,
                    "phi_c": phic, "v_c": vc, "clogs": clogs, "exits": exits,
                    "s_mean": exits / clogs if clogs else math.nan,
                    "wall_seconds": sum(r["wall_seconds"] for r in rs), "_q": q})
    base = {(p["model"], p["D_over_d"]): p for p in out if p["size"] is None}
    for p in out:
        b = base[(p["model"], p["D_over_d"])]
        p["Q0"], p["n0"] = b["Q_mean"], b["n"]
        p["ratio"], p["ratio_se"] = ratio(p["Q_mean"], p["Q_se"], b["Q_mean"], b["Q_se"])
        p["phi_ratio"] = p["phi_c"] / b["phi_c"] if b["phi_c"] > 0 else math.nan
        p["v_ratio"] = p["v_c"] / b["v_c"] if b["v_c"] > 0 else math.nan
        p["p"] = welch_p(p["_q"], b["_q"], "greater") if p["size"] is not None else math.nan
        p["raised"] = None
    return out


def power_rows(points, delta, alpha, power, m, seeds):
    """Per model and width: the pilot's sigma (seeds' SD with >= 3 seeds, else the block errors' RMS) and
    the seeds per arm the design would need."""
    out = []
    for p in points:
        if p["size"] is not None:
            continue
        use_seeds = p["n"] >= 3 and math.isfinite(p["Q_sd"])
        sigma = p["Q_sd"] if use_seeds else p["Q_block"]
        out.append({"model": p["model"], "D_over_d": p["D_over_d"], "Q0": p["Q_mean"], "n0": p["n"],
                    "sd_seeds": p["Q_sd"], "sd_block": p["Q_block"], "pilot": "seeds" if use_seeds else "block",
                    "sigma_rel": sigma / p["Q_mean"] if p["Q_mean"] > 0 else math.nan,
                    "n_needed": power_n(sigma, p["Q_mean"], delta, alpha, power, m),
                    "seeds": seeds[p["model"]]})
    return out


def judge_c9(points, alpha, delta, level=0.95):
    """Holm over the family, then the verdict of every model and overall (CRITERION_C9). Sets each
    point's `raised` (True, False, None: not in the family) and `upper` (the ratio's upper bound)."""
    for p in points:  # a point where a run clogged for good is no raise: p = 1, its bound below any margin
        if p["size"] is not None and p.get("stuck", 0) > 0:
            p["p"], p["upper"] = 1.0, -math.inf
        elif p["size"] is not None and p["n"] >= 2 and p["n0"] >= 2 and math.isfinite(p["ratio_se"]):
            p["upper"] = p["ratio"] + stats.t.ppf(level, min(p["n"], p["n0"]) - 1) * p["ratio_se"]
        else:
            p["upper"] = math.nan
    family = [p for p in points if p["size"] is not None and p["n0"] >= 2 and math.isfinite(p["p"])
              and (p["n"] >= 2 or p.get("stuck", 0) > 0)]
    for p, rej in zip(family, holm([p["p"] for p in family], alpha)):
        p["raised"] = bool(rej)

    def verdict(ps):
        fam = [p for p in ps if p["raised"] is not None]
        if not fam:
            return "inconclusive"
        if any(p["raised"] for p in fam):
            return "reproduced"
        return "not reproduced" if all(p["upper"] < 1 + delta for p in fam) else "inconclusive"

    models = list(dict.fromkeys(p["model"] for p in points))
    return {"verdict": verdict(points), "family": len(family),
            "models": {m: verdict([p for p in points if p["model"] == m]) for m in models}}


def log(x):
    return math.log(x) if x > 0 else math.nan


def peaks(points):
    """Per series (model, D/d, size): the height of the largest mean Q, its ratio and test, and which of
    phi_c and v_c moved more there (the larger |ln ratio|)."""
    out = []
    series = {}
    for p in points:
        if p["size"] is not None and math.isfinite(p["Q_mean"]):
            series.setdefault((p["model"], p["D_over_d"], p["size"]), []).append(p)
    for (model, D, size), ps in series.items():
        top = max(ps, key=lambda p: p["Q_mean"])
        lp, lv = log(top["phi_ratio"]), log(top["v_ratio"])
        carrier = "--" if not (math.isfinite(lp) and math.isfinite(lv)) else ("density" if abs(lp) > abs(lv)
                                                                              else "velocity")
        out.append({"model": model, "D_over_d": D, "size": size, "h_peak": top["h"], "Q0": top["Q0"],
                    "Q_peak": top["Q_mean"], "ratio": top["ratio"], "ratio_se": top["ratio_se"], "p": top["p"],
                    "raised": top["raised"], "phi_ratio": top["phi_ratio"], "v_ratio": top["v_ratio"],
                    "carrier": carrier, "interior": top["h"] not in (min(q["h"] for q in ps),
                                                                     max(q["h"] for q in ps))})
    return out
