#!/usr/bin/env python3
"""Each flow-rate experiment's steps per t_c from the measured work-precision (issue 14).

timestep_choice.py --plan JSON --stability S.csv --out data/timestep_choice.json
    --study SUMMARY... --floor SUMMARY...

The study (workflow/rules/numerics.smk, config numerics.timestep) runs one scene per model at the
narrowest and widest exit of the experiments it stands for, at every candidate steps per t_c and at a
finer reference (which a profile that extrapolates may leave out: then only the fit can establish a
step), several seeds each. Per model and width and step:
  - Q_s, the mean flow rate over the runs with status ok;
  - its error e_s = max(s_pool / sqrt(n_s), sqrt(sum se_i^2) / n_s): s_pool is the seed scatter pooled
    over the steps (the sd of the runs around their step's mean, sum (n_s - 1) degrees of freedom), se_i
    the runs' block errors, as aggregate.py's Q_err takes the larger of seed scatter and block error;
  - the relative bias r_s = (Q_s - Q_ref) / Qbar with error sqrt(e_s^2 + e_ref^2) / Qbar, Qbar the mean
    of the steps' Q_s (more stable than Q_ref alone where narrow exits jam now and then);
  - rho, one run's relative error at the study's window: max(s_pool, rms se_i) / Qbar.

The experiment's own statistical error is predicted from rho (not taken from its runs, which need the
choice first): a relative error of the mean of n seeds of window W at width D is
sigma(D) = rho(D) sqrt(W_study / W) / sqrt(n), rho interpolated in ln D between the study's widths.
  - a fitted sweep (its result is the exponent beta of Q ~ D^beta): a bias that is the same fraction at
    every width does not move beta, so the check is on Delta beta_s = (r_s(D_max) - r_s(D_min)) /
    ln(D_max / D_min), with error sqrt(err_max^2 + err_min^2) / ln(D_max / D_min), against the
    exponent's predicted error sigma_beta = 1 / sqrt(sum_i (x_i - xbar)^2 / sigma_i^2), x = ln D, of the
    weighted least squares of ln Q on ln D at the experiment's widths;
  - an experiment that reports Q (Table 1, one width): the check is on r_s at each study width against
    sigma at that width.

Extrapolation (numerics.timestep.extrapolate, Richardson-style; issue 29): at one width the flow rate
is fitted as Q_s = a + b h_s^p over every step with runs (h = 1/steps per t_c: the candidates, the
reference and the coarse `ladder` steps, where the bias is large enough to resolve and the runs are
cheap; a step with an unstable run is left out), by weighted least squares with weights 1/e_s^2, p the
integrator's order (`order`: Verlet with damping is first order, the numerics study's Table of orders).
The bias at a candidate is then r_s = b h_s^p / Qbar with error h_s^p sd(b) / Qbar: the whole study
measures b, and a fine step's bias is the coarse one's scaled down, so its error shrinks with it. The fit
is used only where it describes the data: chi^2 of the fit has p-value >= 0.01, and the order fitted
freely (a + b h^q, scipy's curve_fit) agrees with p within 2 sd wherever b is resolved (|b| >= 2 sd(b)).
Elsewhere the width keeps the direct biases above, and the JSON says which (`fit.used`).

Equivalence rule: a step s passes when |statistic| + 2 error <= fraction x (the experiment's predicted
statistical error), for every check. The chosen step is the coarsest candidate s for which s and every
finer candidate up to the default pass, and which is not below the floor. The bound B(s) = max over
those steps and checks of (|statistic| + 2 error) / sigma is what the study can guarantee, in units
of the experiment's statistical error. When the default itself fails the default is kept ("not
established"), with the window per step and width that a study would need for 2 error <= tolerance.
A noisier study has larger errors and so accepts no coarser step: the tolerance depends on rho, an
intensive property of the scene (relative error x sqrt(window)), not on the study's size.

Floor: the coarsest step that is stable in dense packings: safety / (the smallest Verlet stable
dt / t_c of the settling boxes of data/numerics_stability.csv, interpolated at the scene's damping
ratio, from the restitution of its runs), and the coarsest candidate at which every floor case (the
dense-overlap extreme scenes) and every finer candidate ran without going unstable.
"""

import argparse
import csv
import json
import math
import os
import re
import sys

import numpy as np
from scipy import optimize, stats

# No import from workflow/pipeline: the choice is an input of every auto simulation, so a script that
# imported the library would rerun them all at any edit of it (pipeline.deps lists a script's imports).


def num(s):
    """float of a CSV field, NaN when empty."""
    try:
        return float(s)
    except (TypeError, ValueError):
        return float("nan")


def read_csv(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def load(path):
    with open(path) as fh:
        return json.load(fh)


def write_json(path, obj):
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    with open(path + ".tmp", "w") as fh:
        json.dump(obj, fh, indent=1, sort_keys=True)
        fh.write("\n")
    os.replace(path + ".tmp", path)


def finite(x):
    return x is not None and isinstance(x, (int, float)) and math.isfinite(x)


def clean(x):
    """NaN and inf as null in the JSON."""
    if isinstance(x, dict):
        return {k: clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [clean(v) for v in x]
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, np.floating):
        return clean(float(x))
    return x


# -- statistics of one model at one width ------------------------------------------------------------

def width_stats(runs, reference):
    """runs: {spt: [summary dicts]} of one model at one width. Returns
    {"steps": {spt: {...}}, "s_pool", "dof", "rho", "q_ref"}."""
    ok = {s: [r for r in rs if r.get("status") == "ok"] for s, rs in runs.items()}
    dev, dof = [], 0
    for rs in ok.values():
        if len(rs) >= 2:
            q = np.array([r["flow_rate"] for r in rs], dtype=float)
            dev.extend(q - q.mean())
            dof += len(rs) - 1
    s_pool = math.sqrt(float(np.sum(np.square(dev))) / dof) if dof else float("nan")
    se_all = [r["flow_rate_stderr"] for rs in ok.values() for r in rs]
    rms_se = math.sqrt(float(np.mean(np.square(se_all)))) if se_all else float("nan")
    steps = {}
    for s, rs in ok.items():
        n = len(rs)
        if not n:
            steps[s] = {"n": 0, "n_runs": len(runs[s]), "q": float("nan"), "err": float("nan"),
                        "unstable": sum(r.get("status") == "unstable" for r in runs[s])}
            continue
        q = float(np.mean([r["flow_rate"] for r in rs]))
        within = math.sqrt(sum(r["flow_rate_stderr"] ** 2 for r in rs)) / n
        err = float(np.nanmax([s_pool / math.sqrt(n), within]))
        steps[s] = {"n": n, "n_runs": len(runs[s]), "q": q, "err": err,
                    "unstable": sum(r.get("status") == "unstable" for r in runs[s]),
                    "wall_per_sim_s": float(np.mean([r["wall_seconds"] / r["sim_time"] for r in rs]))}
    ref = steps.get(reference, {})
    q_ref, e_ref = ref.get("q", float("nan")), ref.get("err", float("nan"))
    # Relative to the mean over the steps, not to Q_ref: at a narrow exit the flow is intermittent
    # and three short reference runs may nearly all jam (Q_ref near 0); the bias is still Q_s - Q_ref.
    means = [st["q"] for st in steps.values() if st["n"]]
    q_norm = float(np.mean(means)) if means else float("nan")
    ok_norm = finite(q_norm) and q_norm > 0
    for s, st in steps.items():
        if not ok_norm:
            st["rel_bias"] = st["rel_bias_err"] = float("nan")
        elif s == reference:
            st["rel_bias"], st["rel_bias_err"] = 0.0, e_ref / q_norm
        else:
            st["rel_bias"] = (st["q"] - q_ref) / q_norm
            st["rel_bias_err"] = math.hypot(st["err"], e_ref) / q_norm
    rho = float(np.nanmax([s_pool, rms_se])) / q_norm if ok_norm else float("nan")
    for st in steps.values():  # the biases the checks use: the direct ones, unless the fit replaces them
        st["bias"], st["bias_err"] = st["rel_bias"], st["rel_bias_err"]
    return {"steps": steps, "s_pool": s_pool, "dof": dof, "rho": rho, "q_ref": q_ref, "q_norm": q_norm}


# -- extrapolation: Q_s = a + b h^p over every step ---------------------------------------------------

def fit_steps(width, order):
    """The fit of one width's flow rates (width_stats' result) on h = 1/steps per t_c: weighted least
    squares of Q = a + b h^order, its chi^2, and the order fitted freely. Replaces each step's bias by
    the fitted one (b h^order / Qbar) when the fit is used (see the module's docstring)."""
    pts = sorted((1.0 / s, st["q"], st["err"]) for s, st in width["steps"].items()
                 if st["n"] and not st["unstable"] and finite(st["err"]) and st["err"] > 0)
    out = {"order": order, "steps": len(pts), "used": False}
    q_norm = width["q_norm"]
    if len(pts) < 3:
        return {**out, "reason": "steps", "why": "fewer than 3 steps with runs"}
    if not (finite(q_norm) and q_norm > 0):
        return {**out, "reason": "no flow", "why": "no flow"}
    h, y, e = (np.array(c, dtype=float) for c in zip(*pts))
    x = np.column_stack([np.ones_like(h), h ** order])
    w = 1.0 / e ** 2
    cov = np.linalg.inv(x.T @ (x * w[:, None]))
    a, b = cov @ (x.T @ (w * y))
    chi2 = float(np.sum(w * (y - x @ np.array([a, b])) ** 2))
    dof = len(pts) - 2
    sd_b = math.sqrt(cov[1, 1])
    out.update({"a": float(a), "b": float(b), "sd_a": math.sqrt(cov[0, 0]), "sd_b": sd_b,
                "b_rel": float(b) / q_norm, "sd_b_rel": sd_b / q_norm,
                "chi2": chi2, "dof": dof, "p_chi2": float(stats.chi2.sf(chi2, dof)),
                "resolved": bool(abs(b) >= 2 * sd_b), "free_order": float("nan"), "free_order_sd": float("nan")})
    if len(pts) >= 4:
        try:
            c, cv = optimize.curve_fit(lambda t, a_, b_, q_: a_ + b_ * t ** q_, h, y, p0=[a, b, order],
                                       sigma=e, absolute_sigma=True, bounds=([-np.inf, -np.inf, 0.1], [np.inf, np.inf, 8.0]))
            if finite(float(cv[2, 2])):
                out["free_order"], out["free_order_sd"] = float(c[2]), math.sqrt(float(cv[2, 2]))
        except (RuntimeError, ValueError):  # no convergence, or a degenerate fit: the order stays unknown
            pass
    agrees = (not out["resolved"]) or (finite(out["free_order"]) and
                                       abs(out["free_order"] - order) <= 2 * out["free_order_sd"])
    if out["p_chi2"] < 0.01:
        out["why"] = f"chi^2 = {chi2:.3g} on {dof} dof (p < 0.01): Q is not a + b h^{order:g}"
        out["reason"] = "chi2"
    elif not agrees:
        out["reason"] = "order"
        out["why"] = (f"the free order {out['free_order']:.2f} +- {out['free_order_sd']:.2f} is not {order:g}"
                      if finite(out["free_order"]) else "the free order could not be fitted")
    else:
        out["used"], out["why"], out["reason"] = True, "fit", "fit"
        for s, st in width["steps"].items():
            st["bias"] = float(b) * (1.0 / s) ** order / q_norm
            st["bias_err"] = sd_b * (1.0 / s) ** order / q_norm
    return out


# -- the experiment's predicted statistical error and the checks ----------------------------------

def rho_at(model_stats, width):
    """One run's relative error at the study window, interpolated in ln(width) between study widths."""
    ws = sorted(model_stats)
    xs = [math.log(w) for w in ws]
    ys = [model_stats[w]["rho"] for w in ws]
    return float(np.interp(math.log(width), xs, ys))


def sigma_rel(model_stats, width, seeds, window, study_window):
    """Predicted relative error of the mean flow rate of `seeds` runs of `window` s at `width`."""
    return rho_at(model_stats, width) * math.sqrt(study_window / window) / math.sqrt(seeds)


def sigma_beta(model_stats, widths, study_window):
    """Predicted error of the fitted exponent: weighted least squares of ln Q on ln D."""
    x = np.array([math.log(w["width"]) for w in widths])
    s = np.array([sigma_rel(model_stats, w["width"], w["seeds"], w["window"], study_window) for w in widths])
    wt = 1.0 / s ** 2
    xbar = float(np.sum(wt * x) / np.sum(wt))
    return 1.0 / math.sqrt(float(np.sum(wt * (x - xbar) ** 2)))


def checks(exp, model_stats, study_window, steps):
    """{spt: [(statistic, error, sigma)]} of one experiment value, the quantity checked and the study
    widths checked."""
    # the study widths that stand for this experiment's narrowest and widest exit (a model may be
    # studied at more widths, for other experiments)
    allw = sorted(model_stats)
    near = lambda x: min(allw, key=lambda w: abs(math.log(w / x)))  # noqa: E731
    ew = [w["width"] for w in exp["widths"]]
    ws = sorted({near(min(ew)), near(max(ew))})
    out = {s: [] for s in steps}
    if exp["fitted"] and len(ws) >= 2:
        lo, hi = ws[0], ws[-1]
        span = math.log(hi / lo)
        sb = sigma_beta(model_stats, exp["widths"], study_window)
        for s in steps:
            a, b = model_stats[lo]["steps"].get(s, {}), model_stats[hi]["steps"].get(s, {})
            d = (b.get("bias", float("nan")) - a.get("bias", float("nan"))) / span
            e = math.hypot(b.get("bias_err", float("nan")), a.get("bias_err", float("nan"))) / span
            out[s].append((d, e, sb))
        return out, "beta", [lo, hi]
    seeds = {round(w["width"], 9): w for w in exp["widths"]}
    for w in ws:
        er = seeds.get(round(w, 9)) or min(exp["widths"], key=lambda r: abs(r["width"] - w))
        sg = sigma_rel(model_stats, w, er["seeds"], er["window"], study_window)
        for s in steps:
            st = model_stats[w]["steps"].get(s, {})
            out[s].append((st.get("bias", float("nan")), st.get("bias_err", float("nan")), sg))
    return out, "Q", ws


def score(check_list):
    """max over checks of (|statistic| + 2 error) / sigma; inf when a check has no value."""
    vals = [(abs(v) + 2 * e) / sg for v, e, sg in check_list]
    if not vals or not all(finite(x) for x in vals):
        return float("inf")
    return max(vals)


def choose(scores, default, fraction, floor):
    """The equivalence rule on {spt: score} (score: (|stat| + 2 err) / sigma). Returns
    (steps_per_tc, rule, bound) with rule one of: equivalence, floor, default, not established."""
    cand = sorted(s for s in scores if s <= default)
    if default not in scores:
        raise ValueError(f"the default {default} is not a tested step ({sorted(scores)})")
    bound = {}
    run = float("-inf")
    for s in reversed(cand):  # from the default to coarser: B(s) = max over s..default
        run = max(run, scores[s])
        bound[s] = run
    if not bound[default] <= fraction:
        return default, "not established", bound
    ok = [s for s in cand if bound[s] <= fraction]
    coarsest = min(ok)
    if coarsest >= floor:
        return coarsest, "equivalence" if coarsest < default else "default", bound
    above = [s for s in ok if s >= floor]
    if above:
        return min(above), "floor", bound
    return default, "floor", bound


# -- floor -----------------------------------------------------------------------------------------

def zeta_of(e):
    """Damping ratio of a linear spring-dashpot with restitution e."""
    le = math.log(e)
    return -le / math.sqrt(math.pi ** 2 + le ** 2)


def box_limit(stability_rows, zeta, scheme="verlet"):
    """Smallest (over k_n) stable dt / t_c of the settling boxes, interpolated at zeta."""
    by_k = {}
    for r in stability_rows:
        if r["method"] == "box" and r["scheme"] == scheme:
            by_k.setdefault(num(r["k_n"]), []).append((num(r["zeta"]), num(r["dt_over_tc_max"])))
    lims = []
    for pts in by_k.values():
        pts.sort()
        lims.append(float(np.interp(zeta, [p[0] for p in pts], [p[1] for p in pts])))
    return min(lims) if lims else float("nan")


def case_floor(floor_runs, steps, default):
    """The coarsest candidate at which every floor case and every finer candidate up to the default
    ended without going unstable; {case: that step}, and the overall one (max over cases)."""
    per_case = {}
    for case, by in floor_runs.items():
        stable = {s: by[s].get("status") != "unstable" for s in by}
        cand = sorted(s for s in steps if s <= default)
        best = float("inf")
        for s in reversed(cand):
            if not stable.get(s, False):
                break
            best = s
        per_case[case] = best
    return per_case, (max(per_case.values()) if per_case else 0.0)


# -- the whole choice ------------------------------------------------------------------------------

def parse_study(paths):
    """model -> width (m) -> spt -> [summary]."""
    out = {}
    for p in paths:
        m = re.search(r"timestep/([^/]+)/W~([^/]+)/spt~([^/]+)/seed~\d+/summary.json$", p)
        if not m:
            raise ValueError(f"{p}: not a study run path (data/runs/numerics/timestep/<model>/W~<w>/spt~<s>/seed~<n>/)")
        out.setdefault(m.group(1), {}).setdefault(float(m.group(2)), {}).setdefault(
            float(m.group(3)), []).append(load(p))
    return out


def parse_floor(paths):
    out = {}
    for p in paths:
        m = re.search(r"floor/([^/]+)/spt~([^/]+)/summary.json$", p)
        if not m:
            raise ValueError(f"{p}: not a floor run path (data/runs/numerics/floor/<case>/spt~<s>/)")
        out.setdefault(m.group(1), {})[float(m.group(2))] = load(p)
    return out


def predicted_cost(model_stats, exp, spt, settle):
    """Simulator seconds of one experiment value's runs at a step, from the study's wall time per
    simulated second (interpolated in width)."""
    ws = sorted(model_stats)
    rates = [model_stats[w]["steps"].get(spt, {}).get("wall_per_sim_s", float("nan")) for w in ws]
    total = 0.0
    for w in exp["widths"]:
        rate = float(np.interp(w["width"], ws, rates))
        total += w["seeds"] * rate * (settle + w["transient"] + w["window"])
    return total


def decide(settings, plan, study, stability_rows, floor_runs):
    steps = sorted(float(s) for s in settings["steps_per_tc"])
    default = float(settings["default"])
    reference = float(settings["reference"]) if settings.get("reference") is not None else None  # none: the fit alone
    fraction = float(settings["fraction"])
    study_window, study_seeds = float(settings["window"]), int(settings["seeds"])
    stats = {m: {w: width_stats(by, reference) for w, by in ws.items()} for m, ws in study.items()}
    ex = settings.get("extrapolate")
    fits = {m: {w: fit_steps(st, float(ex["order"])) for w, st in ws.items()} for m, ws in stats.items()} if ex else {}
    per_case, f_cases = case_floor(floor_runs, steps, default)
    models = {}
    for m, ws in study.items():
        runs = [r for by in ws.values() for rs in by.values() for r in rs]
        e = [r["restitution"] for r in runs if finite(r.get("restitution"))]
        zeta = zeta_of(float(np.median(e))) if e else 0.0
        lim = box_limit(stability_rows, zeta)
        f_box = float(settings["floor"]["safety"]) / lim if finite(lim) and lim > 0 else 0.0
        settle = float(np.median([r["window_start"] - float(settings["transient"]) for r in runs]))
        models[m] = {"zeta": zeta, "box_dt_over_tc": lim, "floor_box": f_box,
                     "floor": max(f_box, f_cases), "settle": settle,
                     "runs": len(runs), "wall_seconds": float(sum(r["wall_seconds"] for r in runs)),
                     "widths": {f"{w:g}": {"rho": st["rho"], "s_pool": st["s_pool"], "dof": st["dof"],
                                           "q_ref": st["q_ref"], "q_norm": st["q_norm"],
                                           "fit": fits.get(m, {}).get(w),
                                           "steps": {f"{s:g}": v for s, v in sorted(st["steps"].items())}}
                                for w, st in sorted(stats[m].items())}}
    out_exp = {}
    for exp in plan:
        m = exp["model"]
        if m not in stats:
            raise ValueError(f"experiment {exp['experiment']} value {exp['value']}: model {m!r} has no study runs")
        ck, quantity, used = checks(exp, stats[m], study_window, steps)
        fitted = [fits[m][w]["used"] for w in used] if fits else []
        method = "fit" if fitted and all(fitted) else "fit at some widths" if any(fitted) else "direct"
        sc = {s: score(ck[s]) for s in steps}
        spt, rule, bound = choose(sc, default, fraction, models[m]["floor"])
        sigma = ck[default][0][2]
        at = ck.get(spt) or ck[default]
        worst = max(at, key=lambda c: (abs(c[0]) + 2 * c[1]) / c[2])
        rec = {"model": m, "auto": exp["auto"], "quantity": quantity, "title": exp["title"],
               "fraction": fraction, "sigma": sigma, "tolerance": fraction * sigma,
               "steps_per_tc": spt, "rule": rule, "method": method, "bias": worst[0], "bias_err": worst[1],
               "bound": {f"{s:g}": b for s, b in sorted(bound.items())},
               "bound_coarsest": bound[min(bound)], "coarsest": min(bound),
               "checks": {f"{s:g}": [list(c) for c in ck[s]] for s in steps}}
        # what a study would need for 2 error <= tolerance at the default (all checks)
        e_def = max(c[1] / c[2] for c in ck[default])
        factor = (2 * e_def / fraction) ** 2 if finite(e_def) else float("nan")
        rec["needed_factor"] = factor
        rec["needed_window_s"] = factor * study_seeds * study_window
        rec["needed_core_s"] = factor * models[m]["wall_seconds"]
        rec["cost_default_s"] = predicted_cost(stats[m], exp, default, models[m]["settle"])
        rec["cost_chosen_s"] = predicted_cost(stats[m], exp, spt, models[m]["settle"])
        rec["cost_coarsest_s"] = predicted_cost(stats[m], exp, min(steps), models[m]["settle"])
        out_exp.setdefault(exp["experiment"], {})[exp["value"]] = rec
    study_wall = sum(mm["wall_seconds"] for mm in models.values())
    floor_wall = sum(r.get("wall_seconds", 0.0) for by in floor_runs.values() for r in by.values())
    auto = [r for by in out_exp.values() for r in by.values() if r["auto"]]
    return {"rule": "coarsest steps per t_c s with (|bias| + 2 err) <= fraction x sigma for s and every finer "
                    "candidate up to the default, not below the floor (workflow/scripts/timestep_choice.py)",
            "mode": settings.get("mode", "auto"), "default": default, "reference": reference,
            "steps_per_tc": steps, "fraction": fraction, "seeds": study_seeds, "window": study_window,
            "extrapolate": ex or None,
            "transient": float(settings["transient"]),
            "floor": {"safety": float(settings["floor"]["safety"]), "cases": per_case, "from_cases": f_cases},
            "models": models, "experiments": out_exp,
            "study_wall_seconds": study_wall, "floor_wall_seconds": floor_wall,
            "cost_default_s": sum(r["cost_default_s"] for r in auto),
            "cost_chosen_s": sum(r["cost_chosen_s"] for r in auto),
            "cost_coarsest_s": sum(r["cost_coarsest_s"] for r in auto)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--plan", required=True, help="JSON: {settings: numerics.timestep, experiments: [...]}")
    ap.add_argument("--stability", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--study", nargs="+", required=True)
    ap.add_argument("--floor", nargs="*", default=[])
    a = ap.parse_args()
    plan = json.loads(a.plan)
    settings = plan["settings"]
    for k, lo in (("fraction", 0.0), ("window", 0.0), ("default", 0.0), ("reference", 0.0)):
        if k in settings and not float(settings[k]) > lo:
            sys.exit(f"timestep_choice.py: numerics.timestep.{k} = {settings[k]}: must be > {lo}")
    res = decide(settings, plan["experiments"], parse_study(a.study), read_csv(a.stability), parse_floor(a.floor))
    write_json(a.out, clean(res))
    dkey = f"{res['default']:g}"
    for name, by in res["experiments"].items():
        for v, r in by.items():
            print(f"{name} {v}: steps_per_tc {r['steps_per_tc']:g} ({r['rule']}; {r['quantity']}, "
                  f"bound at {r['coarsest']:g}: {r['bound_coarsest']:.2f} sigma, at the default "
                  f"{r['bound'][dkey]:.2f} sigma, tolerance {r['fraction']:g} sigma)")


if __name__ == "__main__":
    main()
