"""Why the flow rates are what they are (issue 31): the exit's packing-fraction and velocity profiles, as
Janda, Zuriguel & Maza (PRL 108, 248001, 2012) measured them in a 2D silo, and Janda's Q(D) as a third
fitted form beside the plain power law and Beverloo's. One study (workflow/studies/__init__.py); config: the
`flowrates:` block (config/base.yaml; config/schema.yaml); section: paper/sections/flowrates.tex; figures:
figures/flowrates.gp.

Runs: none of its own. The sweeps' runs measure the coarse-grained fields on the exit line (measure.fields =
exit, set for every sweep run by the config's `defaults:`), so the profiles come from the same runs as the
counted Q of Fig. 2 and Table 1 (fields only read the state: the trajectories are the same bits).

Per run (fields.csv beside summary.json, the exit line y = 0, x from -R - margin to R + margin, R = D/2):
    phi(x), n(x), v_y(x), j_y(x) (number flux); Q_CG = -int j_y dx (particles leave downwards: summary.json's
    fields.exit_flux).
Per point (experiment, value, width; the runs' profiles averaged):
    v(x) = -v_y(x) fitted by v_c sqrt(1 - (x/R)^2) on |x| < R (linear least squares);
    phi(x) fitted by phi_c (1 - (x/R)^2)^(1/nu) on |x| < R (scipy curve_fit; reported as 1/nu, in [0, 10]:
    a flat profile has 1/nu -> 0);
    v_c / sqrt(2 g R) for the granular models (g = driving.g), v_c / v0 for the pedestrians;
    Q_CG against the counted Q (the runs' flow_rate): the ratio and whether it is within `tolerance`.
Per series (experiment, value):
    phi_c(D/d) fitted by phi_inf (1 - a1 exp(-(D/d) / (2 a2))) (Janda's saturation; needs 4 widths);
    the exponents of v_c and phi_c against D/d (log-log least squares): Q ~ phi_c v_c D, so the exponent
    of Q beyond 3/2 is carried by the velocity when beta_v - 1/2 exceeds beta_phi, else by the density;
    the three forms' chi2/dof (exitflow-fit: power, beverloo, janda; data/<exp>_fit.json) and the collapse
    Q / Janda's fitted form against D/d.
Table 1 (the `table1` experiment): the ratio Q(aspect 1.1) / Q(aspect 2.0) of each model split into the
ratios of phi_c, v_c and the profiles' shape (the rest).
"""

import json
import math
import os

import numpy as np
from scipy import optimize, stats

from pipeline.profiles import centre_fits, read_profile
from pipeline.results import get, write_csv
from pipeline.sweeps import experiment, param_values, summaries
from pipeline.tex import esc, f, fd, finite, macro, macro_name, read_csv, write

BLOCK = "flowrates"
OUTPUTS = {
    "profiles": "data/flowrates_profiles.csv",
    "centre": "data/flowrates_centre.csv",
    "series": "data/flowrates_series.csv",
    "collapse": "data/flowrates_collapse.csv",
    "json": "data/flowrates.json",
    "vars": "paper/generated/flowrates_vars.tex",
    "forms_table": "paper/generated/flowrates_forms_table.tex",
    "split_table": "paper/generated/flowrates_split_table.tex",
    "centre_table": "paper/generated/flowrates_centre_table.tex",
}
FORMS = ("power", "beverloo", "janda")


def runs(config):
    return []  # the sweeps' runs (module docstring)


def inputs(config):
    b = config[BLOCK]
    return {"fits": [f"data/{e}_fit.json" for e in b["fitted"]],
            "means": [f"data/{e}.csv" for e in b["fitted"]],
            "profile_runs": [s for e in b["profiles"] for s in summaries(config, e)]}


def figures(config):
    b = config[BLOCK]
    series = " ".join(f"{e}:{v}" for e in dict.fromkeys(b["profiles"] + b["fitted"])
                      for v in param_values(experiment(config, e)))
    titles = {"profiles": "Exit profiles scaled by their centre values", "centre": "Centre values at the exit",
              "collapse": "Q(D) scaled by Janda's fitted form"}
    data = {"profilesfile": "profiles", "centrefile": "centre", "collapsefile": "collapse"}
    return {f"flowrates_{p}": ("figures/flowrates.gp", data,
                               {"panel": p, "series": series, "plottitle": f"{t} [{config['profile']} profile]"})
            for p, t in titles.items()}


# --- one run, one point ------------------------------------------------------------------------------

def point(exp_name, value, group):
    """One exit width of one series: the seeds' profiles averaged, Janda's fits, Q_CG against Q."""
    s0, scene, p0 = group[0]
    D = float(get(scene, "bunker.exit_width"))
    R = D / 2
    x = p0["x"]
    mean = {k: np.mean([p[k] for _, _, p in group], axis=0) for k in ("phi", "n", "vy", "jy")}
    v = -mean["vy"]
    vc, v_rms, phic, inv_nu = centre_fits(x, v, mean["phi"], R)
    q_cg = [float(s["fields"]["exit_flux"]) for s, _, _ in group]  # -int j_y dx, by the engine
    q = [float(s["flow_rate"]) for s, _, _ in group if s.get("flow_rate") is not None]
    model = get(scene, "model", "")
    g, v0 = float(get(scene, "driving.g")), float(get(scene, "driving.v0", math.inf))
    d = float(get(scene, "particles.diameter"))
    row = {"experiment": exp_name, "value": value, "model": model, "D_over_d": D / d, "exit_width": D, "R": R,
           "runs": len(group), "v_c": vc, "v_rms": v_rms, "phi_c": phic, "inv_nu": inv_nu,
           "v_c_over_free_fall": vc / math.sqrt(2 * g * R) if g > 0 else math.nan,
           "v_c_over_v0": vc / v0 if math.isfinite(v0) and v0 > 0 else math.nan,
           "Q_cg": float(np.mean(q_cg)), "Q": float(np.mean(q)) if q else math.nan}
    row["Q_cg_ratio"] = row["Q_cg"] / row["Q"] if row["Q"] > 0 else math.nan
    prof = [{"experiment": exp_name, "value": value, "model": model, "D_over_d": row["D_over_d"],
             "x_over_R": float(xi / R), "phi": float(ph), "v": float(vi),
             "phi_over_phi_c": float(ph / phic) if phic > 0 else math.nan,
             "v_over_v_c": float(vi / vc) if vc > 0 else math.nan}
            for xi, ph, vi in zip(x, mean["phi"], v)]
    return row, prof


# --- series ------------------------------------------------------------------------------------------

def loglog(xs, ys):
    """Exponent of y ~ x^b by least squares on logs, and its standard error (NaN below 3 points)."""
    ok = [(a, b) for a, b in zip(xs, ys) if a > 0 and b > 0 and math.isfinite(b)]
    if len(ok) < 3:
        return math.nan, math.nan
    lx, ly = np.log([a for a, _ in ok]), np.log([b for _, b in ok])
    (b, _), cov = np.polyfit(lx, ly, 1, cov=True)
    return float(b), float(math.sqrt(cov[0, 0]))


def saturation(xs, ys):
    """phi_c(x) = phi_inf (1 - a1 exp(-x / (2 a2))): (phi_inf, a1, a2, rms) or NaNs below 4 points."""
    if len(xs) < 4:
        return math.nan, math.nan, math.nan, math.nan
    fn = lambda x, p, a1, a2: p * (1 - a1 * np.exp(-x / (2 * a2)))  # noqa: E731
    try:
        (p, a1, a2), _ = optimize.curve_fit(fn, np.array(xs), np.array(ys), p0=(max(ys), 0.5, 1.0),
                                            bounds=([0, -5, 1e-3], [1, 5, 100]))
    except (RuntimeError, ValueError):
        return math.nan, math.nan, math.nan, math.nan
    rms = float(np.sqrt(np.mean((fn(np.array(xs), p, a1, a2) - np.array(ys)) ** 2)))
    return float(p), float(a1), float(a2), rms


def carrier(beta_v, beta_v_se, beta_phi, beta_phi_se):
    """Which factor carries the exponent of Q beyond Beverloo's 3/2 (Q ~ phi_c v_c D; v_c ~ D^(1/2)): the
    excess is (beta_v - 1/2) + beta_phi; none when it is not above twice its error, else the larger part,
    or both when the two parts lie within twice their combined error."""
    ev, ep = beta_v - 0.5, beta_phi
    if not (math.isfinite(ev) and math.isfinite(ep)):
        return "undecided"
    err = math.hypot(beta_v_se, beta_phi_se)
    if ev + ep <= 2 * err:
        return "no excess"
    if abs(ev - ep) <= 2 * err:
        return "both"
    return "velocity" if ev > ep else "density"


def read_fits(paths):
    """{(experiment, series): {model: fit}} of exitflow-fit's JSON files."""
    out = {}
    for p in paths:
        exp = os.path.basename(p)[: -len("_fit.json")]
        with open(p) as fh:
            for ft in json.load(fh)["fits"]:
                out.setdefault((exp, ft["group"]), {})[ft["model"]] = ft
    return out


def janda(ft, x):
    return ft["C"] * (1 - ft["a1"] * math.exp(-x / (2 * ft["a2"]))) * x ** ft["beta"]


def chi2nu(ft):
    return ft["chi2"] / ft["dof"] if ft and ft.get("converged") and ft["dof"] > 0 else math.nan


def passes(ft, alpha):
    """A form fits a series when P(chi2_dof >= chi2) >= alpha (scipy); None without a fit with dof."""
    if not ft or not ft.get("converged") or ft["dof"] <= 0:
        return None
    return bool(stats.chi2.sf(ft["chi2"], ft["dof"]) >= alpha)


# --- the study ---------------------------------------------------------------------------------------

def analyse(config, inputs, out):
    b = config[BLOCK]
    tol = float(b["tolerance"])
    groups = {}
    for path in inputs.profile_runs:
        parts = path.replace(os.sep, "/").split("/")  # data/runs/<exp>/<param>~<value>/<kind>~<w>/seed~<s>/...
        exp_name, value, width = parts[2], parts[3].split("~", 1)[1], parts[4]
        s, scene, prof = read_profile(path)
        if s.get("status") != "ok":
            continue
        groups.setdefault((exp_name, value, width), []).append((s, scene, prof))
    rows, profiles = [], []
    for (e, v, _), grp in groups.items():
        row, prof = point(e, v, grp)
        rows.append(row)
        profiles += prof
    cols = list(rows[0]) if rows else ["experiment"]
    write_csv(out.centre, cols, rows)
    write_csv(out.profiles, list(profiles[0]) if profiles else ["experiment"], profiles)

    fits = read_fits(inputs.fits)
    means = {}
    for p in inputs.means:
        for r in read_csv(p):
            means.setdefault((r["experiment"], r["value"]), []).append(r)
    series, collapse = [], []
    for (e, v), fts in fits.items():
        pts = [r for r in rows if r["experiment"] == e and r["value"] == v]
        xs = [r["D_over_d"] for r in pts]
        bv, bv_se = loglog(xs, [r["v_c"] for r in pts])
        bp, bp_se = loglog(xs, [r["phi_c"] for r in pts])
        pinf, a1, a2, rms = saturation(xs, [r["phi_c"] for r in pts])
        model = pts[0]["model"] if pts else (means.get((e, v)) or [{}])[0].get("model", "")
        row = {"experiment": e, "value": v, "model": model, "widths": len(pts),
               "beta_v": bv, "beta_v_se": bv_se, "beta_phi": bp, "beta_phi_se": bp_se,
               "carrier": carrier(bv, bv_se, bp, bp_se), "phi_inf": pinf, "phi_a1": a1, "phi_a2": a2,
               "phi_rms": rms}
        for m in FORMS:
            ft = fts.get(m)
            row[f"{m}_chi2nu"] = chi2nu(ft)
            row[f"{m}_passes"] = {None: "--", True: "yes", False: "no"}[passes(ft, float(b["alpha"]))]
            row[f"{m}_beta"] = ft["beta"] if ft and ft.get("converged") else math.nan
        jd = fts.get("janda")
        row.update({k: jd[k] if jd and jd.get("converged") else math.nan for k in ("a1", "a2")})
        series.append(row)
        if jd and jd.get("converged"):
            for r in means.get((e, v), []):
                x, q, err = float(r["D_over_d"]), float(r["Q_mean"]), float(r["Q_err"] or "nan")
                collapse.append({"experiment": e, "value": v, "series": f"{e} {v}", "D_over_d": x,
                                 "ratio": q / janda(jd, x), "err": err / janda(jd, x)})
    write_csv(out.series, list(series[0]) if series else ["experiment"], series)
    write_csv(out.collapse, ["experiment", "value", "series", "D_over_d", "ratio", "err"], collapse)

    split = table1_split(rows)
    doc = {"profile": config["profile"], "tolerance": tol, "points": rows, "series": series, "table1": split}
    with open(out.json + ".tmp", "w") as fh:
        json.dump(finite(doc), fh, indent=1, allow_nan=False)
        fh.write("\n")
    os.replace(out.json + ".tmp", out.json)
    write_tex(config, rows, series, split, tol, out)
    print(f"flowrates: {len(rows)} points, {len(series)} series -> {out.json}")


def table1_split(rows):
    """Q(1.1) / Q(2.0) of each model of Table 1 as phi_c ratio x v_c ratio x the rest (profile shape)."""
    t = {r["value"]: r for r in rows if r["experiment"] == "table1"}
    out = {}
    for model in ("granular", "pedestrian"):
        a, b = t.get(f"{model}-1.1"), t.get(f"{model}-2.0")
        if not a or not b or not (b["Q"] > 0 and b["phi_c"] > 0 and b["v_c"] > 0):
            continue
        q, p, v = a["Q"] / b["Q"], a["phi_c"] / b["phi_c"], a["v_c"] / b["v_c"]
        out[model] = {"Q_ratio": q, "phi_ratio": p, "v_ratio": v, "shape_ratio": q / (p * v)}
    return out


def pm(x, e):
    return f"{fd(x)} $\\pm$ {fd(e)}" if math.isfinite(x) else "--"


CHUNK = 40  # rows a float of the exit-profile table


def write_tex(config, rows, series, split, tol, out):
    t = [r"% generated by workflow/studies/flowrates.py -- do not edit",
         r"\begin{tabular}{@{}lllllll@{}}",
         r"\toprule experiment & series & model & plain & Beverloo & Janda & Janda's $\alpha_1$, $\alpha_2/d$ \\ \midrule"]
    widest = {}
    for r in rows:
        k = (r["experiment"], r["value"])
        widest[k] = max(widest.get(k, 0.0), float(r["D_over_d"]))
    for r in series:
        # an alpha_2 beyond ten times the widest exit is a saturation the widths do not resolve
        a2 = (f"{f(r['a2'])}" if not r["a2"] > 10 * widest.get((r["experiment"], r["value"]), math.inf)
              else "$\\gg D/d$ (unresolved)")
        t.append(f"{esc(r['experiment'])} & {esc(r['value'])} & {r['model']} & "
                 + " & ".join(f"{f(r[f'{m}_chi2nu'])} ({r[f'{m}_passes']})" for m in FORMS)
                 + f" & {f(r['a1'])}, {a2} \\\\")
    t += [r"\bottomrule", r"\end{tabular}"]
    write(out.forms_table, "\n".join(t) + "\n")

    x = [r"% generated by workflow/studies/flowrates.py -- do not edit",
         r"\begin{tabular}{@{}lllllll@{}}",
         r"\toprule experiment & series & widths & $\beta_v$ & $\beta_\phi$ & carrier & "
         r"$\phi_\infty$, $\alpha_1$, $\alpha_2/d$ of $\phi_c$ \\ \midrule"]
    for r in series:
        x.append(f"{esc(r['experiment'])} & {esc(r['value'])} & {r['widths']} & {pm(r['beta_v'], r['beta_v_se'])} & "
                 f"{pm(r['beta_phi'], r['beta_phi_se'])} & {r['carrier']} & "
                 f"{fd(r['phi_inf'], 3)}, {fd(r['phi_a1'])}, {fd(r['phi_a2'])} \\\\")
    x += [r"\bottomrule", r"\end{tabular}"]
    write(out.split_table, "\n".join(x) + "\n")

    # a row a point: in floats of at most CHUNK rows (the full profile's 80 rows are taller than a page; a
    # longtable there overfilled the page of the figures that follow it), the first with the section's caption
    # \FlowratesCentreCaption, the others marked as its continuation
    head = (r"\toprule series & $D/d$ & $\phi_c$ & $1/\nu$ & $v_c$ (m/s) & $v_c/v_\mathrm{ref}$ & $Q_\mathrm{CG}/Q$ & "
            r"$Q$ (1/s) \\ \midrule")
    body = []
    for r in rows:
        ratio = r["v_c_over_free_fall"] if r["model"] == "granular" else r["v_c_over_v0"]
        body.append(f"{esc(r['experiment'])} {esc(r['value'])} & {fd(r['D_over_d'], 1)} & {fd(r['phi_c'])} & "
                    f"{fd(r['inv_nu'])} & {fd(r['v_c'])} & {fd(ratio)} & {fd(r['Q_cg_ratio'], 3)} & {fd(r['Q'])} \\\\")
    c = [r"% generated by workflow/studies/flowrates.py -- do not edit"]
    for k in range(0, max(len(body), 1), CHUNK):
        c += [r"\begin{table}[htbp]", r"\centering\footnotesize",
              r"\caption{\FlowratesCentreCaption}\label{tab:flowrates-centre}" if k == 0 else
              r"Table~\ref{tab:flowrates-centre}, continued.\par\medskip",
              r"\begin{tabular}{@{}lrrrrrrr@{}}", head] + body[k:k + CHUNK] + [r"\bottomrule", r"\end{tabular}",
                                                                              r"\end{table}"]
    write(out.centre_table, "\n".join(c) + "\n")

    gran = [r for r in rows if r["model"] == "granular"]
    ped = [r for r in rows if r["model"] == "pedestrian"]
    ratios = [r["Q_cg_ratio"] for r in rows if math.isfinite(r["Q_cg_ratio"])]
    within = sum(abs(x - 1) <= tol for x in ratios)
    m = ["% generated by workflow/studies/flowrates.py -- do not edit",
         macro("FrPoints", len(rows)), macro("FrSeries", len(series)),
         macro("FrTolPct", f"{100 * tol:g}"), macro("FrAlpha", f"{float(config[BLOCK]['alpha']):g}"),
         macro("FrQcgWithin", within), macro("FrQcgN", len(ratios)),
         macro("FrQcgLo", fd(min(ratios), 3) if ratios else "--"),
         macro("FrQcgHi", fd(max(ratios), 3) if ratios else "--")]
    for name, sel, key in (("Gran", gran, "v_c_over_free_fall"), ("Ped", ped, "v_c_over_v0")):
        vals = [r[key] for r in sel if math.isfinite(r[key])]
        m += [macro(f"Fr{name}VcLo", fd(min(vals)) if vals else "--"),
              macro(f"Fr{name}VcHi", fd(max(vals)) if vals else "--")]
    for form in FORMS:
        rs = [r for r in series if r[f"{form}_passes"] != "--"]
        m.append(macro(macro_name("Fr", form, "Passes"), f"{sum(r[f'{form}_passes'] == 'yes' for r in rs)} of {len(rs)}"))
    rescued = [f"{r['experiment']} {r['value']}" for r in series
               if r["beverloo_passes"] == "no" and r["janda_passes"] == "yes"]
    m.append(macro("FrJandaRescues", esc(", ".join(rescued)) if rescued else "none"))
    carriers = [f"{esc(r['experiment'])} {esc(r['value'])}: {r['carrier']}" for r in series if r["model"] == "pedestrian"]
    m.append(macro("FrPedCarrier", "; ".join(carriers) if carriers else "--"))
    for model in ("granular", "pedestrian"):
        s = split.get(model, {})
        tag = "Gran" if model == "granular" else "Ped"
        m += [macro(f"Fr{tag}Tab{k}", fd(s.get(key, math.nan), 3))
              for k, key in (("Q", "Q_ratio"), ("Phi", "phi_ratio"), ("V", "v_ratio"), ("Shape", "shape_ratio"))]
    write(out.vars, "\n".join(m) + "\n")
