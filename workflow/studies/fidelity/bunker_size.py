"""The bunker-size study (issue 15, item 1): Q against the fill (particles.count) and the bunker width.

    analyse(a, runs)   a: tolerance, profile, table1_models, height_scene ({name: scene}) and the outputs csv,
                       points, curves, json, vars, table; runs: (model, series, count, width, summary.json)

points (data/bunker_size_points.csv): one row per model, series (count | width), count and width with
    Q_mean           mean flow rate of the runs with status ok (1/s)
    Q_stderr_seeds   seed scatter s/sqrt(n);  Q_stderr_within  block error sqrt(mean(stderr^2)/n)
    Q_err            the larger of the two (as data/<exp>.csv, workflow/scripts/aggregate.py)
    height           bunker.height of the runs (m); wall_s, particle_steps: mean per run
    drift            mean over runs of (last block rate - first block rate): a window still in the transient
    Q_rel, Q_rel_err Q / Q_ref, Q_ref = the model's Q at the scene's own count and width
curves (data/bunker_size_curves.csv): the fitted saturation and its limit band Q_inf (1 +- tolerance), in
    units of Q_ref, for the figure
fits (data/bunker_size.csv): per model and series, the weighted least-squares fit (scipy least_squares,
    weights 1/Q_err) of the saturation Q(x) = Q_inf (1 - a exp(-x / x0)) (Janssen-type: the pressure at
    the bottom of a silo saturates exponentially with depth), with 4 points or more (at least one degree
    of freedom): Q_inf and its standard error (covariance from the Jacobian, scaled by chi2/dof when
    that exceeds 1), x_tol = the smallest x where the fitted Q is within `tolerance` of Q_inf, x0 ln(|a| /
    tolerance), with its 68 % interval from 4000 draws of the parameters (normal, the covariance);
    determined = the fit converged with x0 inside its bounds (0.05 x_min, 10 x_max) and a > -1 (a = 1, Q(0)
    = 0, is the form's physical limit and allowed), sigma(Q_inf) < 3 tolerance Q_inf and x_tol's 68 %
    interval is finite and below 10 x_max. Beside the fit the model-free step between the two largest x, with its error.
json (data/bunker_size.json): the fits and the proposed defaults {"count", "width"}: the largest x_tol of
    the Table 1 models' count and width series where determined (rounded up to 100 particles and 1 m),
    null with the reason otherwise; the cost relative to the scene's fill (particle-steps scale with the
    count) and the bunker.height each --height-scene needs for the proposal (fidelity_design.fill_height).
"""

import csv
import json
import math
import os
import sys

import numpy as np
from scipy.optimize import least_squares

from pipeline.results import read_run
from pipeline.runs import scene_keys
from pipeline.stats import seed_mean
from pipeline.tex import esc, f, fd, finite, macro_name, write
from studies.fidelity import design as fidelity_design


def summarise(runs):
    """Q of one point from its runs (summary, scene) pairs."""
    ok = [s for s, _ in runs if s.get("status") == "ok" and s.get("flow_rate") is not None]
    n = len(ok)
    mean, err, se_seeds, se_within = seed_mean([s["flow_rate"] for s in ok], [s.get("flow_rate_stderr") for s in ok])
    drift = [b[-1] - b[0] for b in (s.get("block_rates") or [] for s in ok) if len(b) >= 2]
    heights = {float(sc.get("bunker", {}).get("height", float("nan"))) for _, sc in runs}
    return {
        "n_runs": len(runs), "n_ok": n, "Q_mean": mean, "Q_stderr_seeds": se_seeds,
        "Q_stderr_within": se_within, "Q_err": err,
        "height": max(heights), "drift": float(np.mean(drift)) if drift else float("nan"),
        "wall_s": float(np.mean([float(s.get("wall_seconds") or 0) for s, _ in runs])),
        "particle_steps": float(np.mean([float(s.get("particles") or 0) * float(s.get("steps") or 0)
                                         for s, _ in runs])),
    }


def saturation(p, x):
    q_inf, a, x0 = p
    return q_inf * (1.0 - a * np.exp(-x / x0))


def fit_saturation(x, q, err, tol, seed=1):
    """The fit of Q(x) = Q_inf (1 - a exp(-x/x0)); see the module's docstring."""
    x, q, err = map(np.asarray, (x, q, err))
    out = {"n_points": int(len(x)), "dof": max(0, int(len(x) - 3))}
    good = np.isfinite(q) & np.isfinite(err) & (err > 0)
    if good.sum() < 4:
        why = f"{int(good.sum())} points with errors: a 3-parameter fit needs 4"
        out.update(determined=False, reason=why, reason_tex=why)
        return out
    x, q, err = x[good], q[good], err[good]
    lo = [0.0, -1.0, 0.05 * x.min()]
    hi = [np.inf, 1.0, 10.0 * x.max()]
    p0 = [q[np.argmax(x)], 0.1, np.median(x)]
    res = least_squares(lambda p: (saturation(p, x) - q) / err, p0, bounds=(lo, hi), x_scale="jac")
    dof = len(x) - 3
    chi2 = float(np.sum(res.fun ** 2))
    try:
        cov = np.linalg.inv(res.jac.T @ res.jac) * max(1.0, chi2 / dof)
    except np.linalg.LinAlgError:
        cov = np.full((3, 3), np.inf)
    q_inf, a, x0 = res.x
    sd = np.sqrt(np.clip(np.diag(cov), 0, np.inf))
    # x0 at a bound: no saturation inside the range (a straight line, or a step before the first point).
    # a = 1 (Q(0) = 0) is the physical limit of the form, not a failure; a = -1 is.
    at_bound = bool(np.isclose(res.x[2], lo[2], rtol=1e-3) or np.isclose(res.x[2], hi[2], rtol=1e-3)
                    or np.isclose(res.x[1], lo[1], rtol=1e-3))

    def x_tol(p):
        return p[2] * math.log(abs(p[1]) / tol) if abs(p[1]) > tol else 0.0

    xt = x_tol(res.x)
    lo68 = hi68 = float("nan")
    if np.all(np.isfinite(cov)):
        rng = np.random.default_rng(seed)
        draws = rng.multivariate_normal(res.x, cov, size=4000, check_valid="ignore")
        draws = draws[(draws[:, 0] > 0) & (draws[:, 2] > 0)]
        if len(draws):
            xs = np.array([x_tol(p) for p in draws])
            lo68, hi68 = (float(v) for v in np.percentile(xs, [16, 84]))
    determined = (res.success and not at_bound and math.isfinite(sd[0]) and sd[0] < 3 * tol * q_inf
                  and math.isfinite(hi68) and hi68 < 10 * x.max())
    reason = "" if determined else (
        "x0 (or a = -1) at a bound of the fit: no saturation inside the range" if at_bound else
        f"sigma(Q_inf) = {f(sd[0])} is not below 3 x tolerance x Q_inf" if not sd[0] < 3 * tol * q_inf else
        "x_tol's interval is not finite")
    reason_tex = "" if determined else (   # the same for the paper
        "no saturation inside the range ($x_0$ or $a = -1$ at a bound of the fit)" if at_bound else
        f"$\\sigma(Q_\\infty) = {f(sd[0])}$~1/s is not below $3\\times$ the tolerance $\\times\\,Q_\\infty$"
        if not sd[0] < 3 * tol * q_inf else "the interval of $x_{\\rm tol}$ is not finite")
    out.update(Q_inf=float(q_inf), Q_inf_err=float(sd[0]), a=float(a), a_err=float(sd[1]), x0=float(x0),
               x0_err=float(sd[2]), chi2=chi2, dof=dof, x_tol=float(xt), x_tol_lo=lo68, x_tol_hi=hi68,
               determined=bool(determined), reason=reason, reason_tex=reason_tex)
    return out


def saturation_tex(r, tol, unit):
    """A series' limit for the paper: Q_inf and where it is reached, or why no limit is determined."""
    var = "$N$" if r["series"] == "count" else "$W$"
    chi = f"; $\\chi^2$/dof {fd(r['chi2'], 1)}/{r['dof']}" if math.isfinite(r.get("chi2", math.nan)) else ""
    if not r["determined"]:
        return f"not determined ({r['reason_tex']}{chi})"
    return (f"$Q_\\infty$ = {f(r['Q_inf'])} $\\pm$ {f(r['Q_inf_err'], 2)}~1/s, within {f(100 * tol, 2)}\\,\\% from "
            f"{var} = {f(r['x_tol'], 3)}{unit} (68\\,\\%: {f(r['x_tol_lo'], 3)}--{f(r['x_tol_hi'], 3)}{chi})")


def last_step(pts):
    """The model-free step of Q between the two largest x: (Q_last - Q_prev) / Q_prev and its error."""
    if len(pts) < 2:
        return float("nan"), float("nan")
    (_, a), (_, b) = pts[-2], pts[-1]
    rel = b["Q_mean"] / a["Q_mean"] - 1.0
    err = abs(b["Q_mean"] / a["Q_mean"]) * math.hypot(a["Q_err"] / a["Q_mean"], b["Q_err"] / b["Q_mean"])
    return rel, err


def gnum(x):
    return "--" if not math.isfinite(x) else "%g" % x


def fmt_csv(v):
    if isinstance(v, float):
        return "" if not math.isfinite(v) else "%.10g" % v
    return v


def write_csv(path, rows):
    cols = list(rows[0])
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    with open(path + ".tmp", "w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(cols)
        for r in rows:
            w.writerow([fmt_csv(r[c]) for c in cols])
    os.replace(path + ".tmp", path)


def analyse(a, runs):
    if not 0 < a.tolerance < 1:
        sys.exit(f"bunker_size: tolerance {a.tolerance} must be in (0, 1)")
    groups = {}
    for model, series, count, width, path in runs:
        groups.setdefault((model, series, count, width), []).append(read_run(path)[1:])

    points = []
    for (model, series, count, width), runs in groups.items():
        points.append({"model": model, "series": series, "count": count, "width": width,
                       **summarise(runs)})
    # Q relative to the model's point at the scene's own fill and width (the figure's common scale).
    for p in points:
        same = [q for q in points if q["model"] == p["model"] and q["series"] == "width"
                and any(r["model"] == q["model"] and r["series"] == "count" and r["width"] == q["width"]
                        and r["count"] == q["count"] for r in points)]
        q_ref = same[0]["Q_mean"] if same else float("nan")
        p["Q_ref"] = q_ref
        p["Q_rel"] = p["Q_mean"] / q_ref
        p["Q_rel_err"] = p["Q_err"] / q_ref
    write_csv(a.points, points)

    models = list(dict.fromkeys(p["model"] for p in points))
    fits = []
    for model in models:
        for series in ("count", "width"):
            pts = sorted(((p[series], p) for p in points if p["model"] == model and p["series"] == series),
                         key=lambda t: t[0])
            if not pts:
                continue
            fr = fit_saturation([x for x, _ in pts], [p["Q_mean"] for _, p in pts],
                                [p["Q_err"] for _, p in pts], a.tolerance)
            step, step_err = last_step(pts)
            fits.append({"model": model, "series": series, "x_min": pts[0][0], "x_max": pts[-1][0],
                         "Q_at_max": pts[-1][1]["Q_mean"], "Q_at_max_err": pts[-1][1]["Q_err"],
                         "last_step": step, "last_step_err": step_err,
                         **{k: fr.get(k, float("nan")) for k in
                            ("Q_inf", "Q_inf_err", "a", "a_err", "x0", "x0_err", "chi2", "dof", "x_tol",
                             "x_tol_lo", "x_tol_hi")},
                         "determined": bool(fr["determined"]), "reason": fr["reason"],
                         "reason_tex": fr["reason_tex"]})
    write_csv(a.csv, fits)
    curves = []
    for r in fits:
        if not math.isfinite(r["Q_inf"]):
            continue
        q_ref = next(p["Q_ref"] for p in points if p["model"] == r["model"])
        for x in np.linspace(0.9 * r["x_min"], 1.1 * r["x_max"], 60):
            q = float(saturation((r["Q_inf"], r["a"], r["x0"]), x))
            curves.append({"model": r["model"], "series": r["series"], "x": float(x), "Q_rel": q / q_ref,
                           "limit_lo": r["Q_inf"] * (1 - a.tolerance) / q_ref,
                           "limit_hi": r["Q_inf"] * (1 + a.tolerance) / q_ref})
    write_csv(a.curves, curves or [{"model": "", "series": "", "x": "", "Q_rel": "", "limit_lo": "", "limit_hi": ""}])

    # The proposal: the largest determined x_tol of the Table 1 models' series.
    t1 = a.table1_models or [m for m in models if not m.startswith("disk")]
    proposal, notes, notes_tex = {}, {}, {}
    for series, step in (("count", 100), ("width", 1.0)):
        rs = [r for r in fits if r["model"] in t1 and r["series"] == series]
        bad = [r for r in rs if not r["determined"]]
        if not rs:
            proposal[series], notes[series] = None, "no series"
            notes_tex[series] = notes[series]
        elif bad:
            proposal[series] = None
            notes[series] = "; ".join(f"{r['model']}: {r['reason']}" for r in bad)
            notes_tex[series] = "; ".join(f"{esc(r['model'])}: {r['reason_tex']}" for r in bad)
        else:
            x = max(max(r["x_tol"], r["x_min"]) for r in rs)
            v = math.ceil(x / step) * step
            proposal[series] = int(v) if series == "count" else float(v)
            notes[series] = "largest x_tol of " + ", ".join(r["model"] for r in rs)
            notes_tex[series] = "the largest $x_{\\rm tol}$ of " + ", ".join(esc(r["model"]) for r in rs)
    heights = {}
    for name, scene in a.height_scene.items():
        keys = scene_keys(scene)
        if proposal.get("count"):
            keys["particles.count"] = proposal["count"]
        if proposal.get("width"):
            keys["bunker.width"] = proposal["width"]
        heights[name] = {"scene": scene, "height": float(fidelity_design.key(keys, "bunker.height")),
                         "needs": round(fidelity_design.fill_height(keys), 3)}
    cost = {}
    for m in t1:
        pts = [p for p in points if p["model"] == m and p["series"] == "count"]
        if pts:
            p0 = min(pts, key=lambda p: abs(p["count"] - 600))
            cost[m] = {"count": p0["count"], "wall_s_per_run": p0["wall_s"],
                       "particle_steps_per_run": p0["particle_steps"]}
    out = {"tolerance": a.tolerance, "profile": a.profile, "count": proposal["count"],
           "width": proposal["width"], "notes": notes, "fits": fits, "height_needed": heights,
           "cost_at_scene_fill": cost}
    os.makedirs(os.path.dirname(a.json) or ".", exist_ok=True)
    with open(a.json + ".tmp", "w") as fh:
        json.dump(finite(out), fh, indent=1, allow_nan=False)
        fh.write("\n")
    os.replace(a.json + ".tmp", a.json)

    # LaTeX: macros and the table of the points.
    m = ["% generated by workflow/studies/fidelity/bunker_size.py -- do not edit",
         f"\\newcommand{{\\BsTolPct}}{{{f(100 * a.tolerance, 2)}}}",
         f"\\newcommand{{\\BsProfile}}{{{esc(a.profile)}}}",
         f"\\newcommand{{\\BsPropCount}}{{{proposal['count'] if proposal['count'] else 'not determined'}}}",
         f"\\newcommand{{\\BsPropWidth}}{{{fd(proposal['width'], 0) + '~m' if proposal['width'] else 'not determined'}}}",
         f"\\newcommand{{\\BsPropCountNote}}{{{notes_tex['count']}}}",
         f"\\newcommand{{\\BsPropWidthNote}}{{{notes_tex['width']}}}",
         f"\\newcommand{{\\BsNRuns}}{{{sum(p['n_runs'] for p in points)}}}",
         f"\\newcommand{{\\BsWallMin}}{{{fd(sum(p['wall_s'] * p['n_runs'] for p in points) / 60, 1)}}}"]
    for r in fits:
        pre = (r["model"], r["series"])
        unit = "" if r["series"] == "count" else "~m"
        m += [f"\\newcommand{{\\{macro_name('Bs', *pre, 'Sat')}}}{{{saturation_tex(r, a.tolerance, unit)}}}",
              f"\\newcommand{{\\{macro_name('Bs', *pre, 'Step')}}}{{{fd(100 * r['last_step'], 1)} $\\pm$ {fd(100 * r['last_step_err'], 1)}\\,\\%}}",
              f"\\newcommand{{\\{macro_name('Bs', *pre, 'Range')}}}{{{gnum(r['x_min'])}--{gnum(r['x_max'])}{unit}}}"]
    ref = next((p for p in points if p["model"] in t1 and p["series"] == "width"
                and any(q["model"] == p["model"] and q["series"] == "count" and q["width"] == p["width"]
                        for q in points)), None)
    if ref:  # the scene's own bunker: the width series' point at the count series' width
        m += [f"\\newcommand{{\\BsSceneWidth}}{{{gnum(ref['width'])}}}",
              f"\\newcommand{{\\BsSceneCount}}{{{ref['count']}}}",
              f"\\newcommand{{\\BsSceneHeight}}{{{gnum(ref['height'])}}}"]
    basis = ("the proposed " + " and ".join(k for k in ("count", "width") if proposal.get(k))
             if proposal.get("count") or proposal.get("width") else "the scene files' own count and width")
    m.append(f"\\newcommand{{\\BsHeightBasis}}{{{basis}}}")
    for name, h in heights.items():
        m.append(f"\\newcommand{{\\{macro_name('Bs', name, 'Height')}}}{{{fd(h['needs'], 1)}}}")
    write(a.vars, "\n".join(m) + "\n")

    t = ["% generated by workflow/studies/fidelity/bunker_size.py -- do not edit",
         r"\begin{tabular}{@{}llrrrrrrr@{}}",
         r"\toprule model & series & $N$ & $W$ (m) & $H$ (m) & $Q$ (1/s) & runs & drift (1/s) & wall s/run \\ \midrule"]
    for p in points:
        t.append(f"{esc(p['model'])} & {p['series']} & {p['count']} & {gnum(p['width'])} & {gnum(p['height'])}"
                 f" & {fd(p['Q_mean'])} $\\pm$ {fd(p['Q_err'])} & {p['n_ok']}/{p['n_runs']}"
                 f" & {fd(p['drift'], 1)} & {fd(p['wall_s'], 1)} \\\\")
    t += [r"\bottomrule", r"\end{tabular}"]
    write(a.table, "\n".join(t) + "\n")
    print(f"bunker_size: {len(points)} points, {len(fits)} fits, proposal {proposal}")
