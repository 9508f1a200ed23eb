"""The Box2D cross-check (issue 4; crosscheck/, paper/sections/crosscheck.tex), as one study
(workflow/studies/__init__.py): the contact model against a second engine.

    simple cases   `exitflow-box2d cases` on the config's case scenes (scenes/crosscheck), a program of the
                   study (programs()): closed form | exitflow | Box2D per case, both engines in one program
                   -> data/crosscheck/cases.csv
    disk silo      the same scene, exit widths and seeds in both engines (Run.program exitflow | box2d):
                   data/crosscheck/silo/engine~<engine>/D~<D/d>/seed~<s>/summary.json
                   -> data/crosscheck/silo_runs.csv (per run) and silo.csv (per engine and width),
                   exitflow-fit per engine on the widths where both have an open run (silo_fit.*)
    probe          our engine with crosscheck.probe.set (a stiffer k_t) at its widths, the same seeds
                   (data/crosscheck/probe*.csv)
    paper          figures/out/crosscheck.{pdf,png}; paper/generated/crosscheck_{cases,silo,vars}.tex

runs:  `value` is the engine (exitflow-fit's group); `fit_status` is the run's status, but "not_common" for
       an ok run at an exit width where the other engine has no ok run: both engines' exponents are then
       fitted on the same widths.
means: per (engine, D/d): Q_mean over the ok runs, Q_err = max(standard error across seeds, within-run error
       of the mean) as in workflow/scripts/aggregate.py, the runs, clogged runs and their cost.
Two silo flow rates agree when |Q_box2d - Q_exitflow| <= tolerance * Q_exitflow + 2 sigma, with sigma the two
error bars in quadrature: the tolerance is the systematic difference allowed between rigid and soft contacts,
the 2 sigma the statistics of a finite window and few seeds. Config: the `crosscheck:` block (config/schema.yaml);
the engines' settings: the scene file for both, crosscheck.box2d for Box2D's step and iterations.
"""

import glob
import json
import math

from scipy import stats

from pipeline.config import binaries
from pipeline.fits import run_fit, write_curves
from pipeline.results import read_run, write_csv
from pipeline.runs import Run, fmt
from pipeline.stats import seed_mean
from pipeline.sweeps import seeds  # a block's seeds: n (1..n) or a list
from pipeline.tex import esc, f, fd, macro, num, p_is, read_csv, write

BLOCK = "crosscheck"
LISTED = False  # paper/paper.tex inputs sections/crosscheck.tex after the methods
ENGINES = ["exitflow", "box2d"]
OUTPUTS = {
    "means": "data/crosscheck/silo.csv",
    "runs": "data/crosscheck/silo_runs.csv",
    "fit_json": "data/crosscheck/silo_fit.json",
    "fit_csv": "data/crosscheck/silo_fit.csv",
    "curves": "data/crosscheck/silo_fitcurves.csv",
    "probe": "data/crosscheck/probe.csv",
    "probe_runs": "data/crosscheck/probe_runs.csv",
    "cases_tex": "paper/generated/crosscheck_cases.tex",
    "silo_tex": "paper/generated/crosscheck_silo.tex",
    "vars": "paper/generated/crosscheck_vars.tex",
}


def box2d_args(b):
    return "--dt {dt} --velocity-iterations {velocity_iterations} --position-iterations {position_iterations}".format(
        **b["box2d"])


def sweeps(b):
    """(sweep, engines, widths, overrides): the silo in both engines, the probe in ours."""
    probe = b.get("probe") or {"set": {}, "D_over_d": []}
    return [("silo", ENGINES, b["D_over_d"], {}), ("probe", ["exitflow"], probe["D_over_d"], probe["set"])]


def runs(config):
    """The disk silo at every width and seed: the config's overrides, then the sweep's, then D = (D/d) d."""
    b = config[BLOCK]
    return [(f"data/crosscheck/{sweep}/engine~{engine}/D~{fmt(x)}/seed~{s}",
             Run(b["scene"], {**(b.get("set") or {}), **extra, "bunker.exit_width": float(x) * float(b["d"])}, s,
                 program=engine, args=box2d_args(b) if engine == "box2d" else ""))
            for sweep, engines, widths, extra in sweeps(config[BLOCK]) for engine in engines
            for x in widths for s in seeds(b)]


def inputs(config):
    return {"fit": binaries(config)["fit"]}


def programs(config):
    """The simple cases, in both engines in one program."""
    b = config[BLOCK]
    return {"cases": {"program": "box2d", "args": ["cases", b["cases"], "--out", "data/crosscheck/cases.csv",
                                                    *box2d_args(b).split()],
                      "output": "data/crosscheck/cases.csv", "inputs": sorted(glob.glob(f"{b['cases']}/*.yaml"))}}


def figures(config):
    n = len(seeds(config[BLOCK]))
    return {"crosscheck": ("figures/crosscheck.gp", {"datafile": "means", "curvefile": "curves"},
                           {"series": " ".join(ENGINES), "label": "engine",
                            "plottitle": f"Disk silo in both engines [{config['profile']} profile, {n} seed"
                                         f"{'s' if n > 1 else ''} per point]"})}


# --- aggregate --------------------------------------------------------------------------------------

def aggregate(paths, d, runs_csv, means_csv):
    """The runs (one row each) and the means per (engine, D/d) of one sweep's summaries; the means."""
    runs = []
    for path in paths:
        fields, s, _ = read_run(path)
        x = float(fields["D"])
        runs.append({
            "engine": fields["engine"], "value": fields["engine"], "D_over_d": x, "exit_width": x * d,
            "seed": fields["seed"], "status": s.get("status", "missing"),
            "flow_rate": s.get("flow_rate"), "flow_rate_stderr": s.get("flow_rate_stderr"),
            "exits_in_window": s.get("exits_in_window"), "wall_seconds": s.get("wall_seconds"),
            "sim_time": s.get("sim_time"), "dt": s.get("dt"), "steps": s.get("steps"),
            "particles": s.get("particles"), "restitution": s.get("restitution"),
            "scene_sha256": s.get("scene_sha256", ""), "version": s.get("version", ""),
        })
    ok_widths = {}
    for r in runs:
        if r["status"] == "ok":
            ok_widths.setdefault(r["engine"], set()).add(r["D_over_d"])
    engines = list(dict.fromkeys(r["engine"] for r in runs))
    common = set.intersection(*(ok_widths.get(e, set()) for e in engines)) if engines else set()
    for r in runs:
        r["fit_status"] = ("ok" if r["D_over_d"] in common else "not_common") if r["status"] == "ok" else r["status"]
    write_csv(runs_csv, ["engine", "value", "D_over_d", "exit_width", "seed", "status", "fit_status", "flow_rate",
                         "flow_rate_stderr", "exits_in_window", "wall_seconds", "sim_time", "dt", "steps", "particles",
                         "restitution", "scene_sha256", "version"], runs)
    groups = {}
    for r in runs:
        groups.setdefault((r["engine"], r["D_over_d"]), []).append(r)
    rows = []
    for (engine, x), rs in groups.items():
        ok = [r for r in rs if r["status"] == "ok" and r["flow_rate"] is not None]
        n = len(ok)
        mean, err, se_seeds, se_within = (None if math.isnan(v) else v for v in seed_mean(
            [r["flow_rate"] for r in ok], [r["flow_rate_stderr"] for r in ok]))
        rows.append({
            "engine": engine, "value": engine, "D_over_d": x, "exit_width": x * d, "n_runs": len(rs),
            "n_ok": n, "n_clogged": sum(r["status"] == "clogged" for r in rs),
            "n_unstable": sum(r["status"] not in ("ok", "clogged") for r in rs),
            "common": int(x in common), "Q_mean": mean, "Q_err": err, "Q_stderr_seeds": se_seeds,
            "Q_stderr_within": se_within,
            "wall_seconds": sum(float(r["wall_seconds"] or 0) for r in rs),
            "steps": sum(int(r["steps"] or 0) for r in rs), "dt": rs[0]["dt"],
        })
    rows.sort(key=lambda r: (engines.index(r["engine"]), r["D_over_d"]))
    cols = list(rows[0].keys()) if rows else ["engine", "value", "D_over_d", "Q_mean", "Q_err"]
    write_csv(means_csv, cols, rows)
    print(f"crosscheck: {len(runs)} runs, {len(rows)} points, common widths {sorted(common)} -> {means_csv}")


# --- TeX --------------------------------------------------------------------------------------------

QUANTITY = {
    "a (m/s^2)": r"$a$ (m\,s$^{-2}$)",
    "alpha (rad/s^2)": r"$|\dot\omega|$ (s$^{-2}$)",
    "e": r"$e$",
    "t_c (s)": r"$t_c$ (s)",
    "v(tau) (m/s)": r"$v(\tau)$ (m/s)",
    "v(10 tau) (m/s)": r"$v(10\,\tau)$ (m/s)",
    "(floor + side walls) F_y / (N m g)": r"walls: $F_y / N m g$",
    "floor F_y / (N m g)": r"floor: $F_y / N m g$",
}
CASE = {
    "a1": r"(a) fixed rotation, $\tan\theta<\mu$ (sticks)",
    "a2": r"(a) fixed rotation, $\tan\theta>\mu$ (slides)",
    "b1": r"(b) rolling, $\tan\theta<3\mu$ (no slip)",
    "b2": r"(b) rolling, $\tan\theta>3\mu$ (slip)",
    "c1": r"(c) head-on, disk--disk",
    "c2": r"(c) head-on, disk--wall",
    "d": r"(d) fall with drag $\gamma=g/v_0$",
    "e": r"(e) settled column, 60 disks",
}


def sci(x):
    """A small error as LaTeX: 1.2e-04 -> $1.2\\times10^{-4}$."""
    if x is None or not math.isfinite(x):
        return "--"
    if x == 0:
        return "0"
    mant, exp = f"{x:.1e}".split("e")
    return f"${mant}\\times10^{{{int(exp)}}}$"


def val(x):
    """A value of the case table: 6 significant digits; tiny ones (a sticking disk's a) in powers of 10."""
    if not math.isfinite(x):
        return "--"
    if x != 0 and abs(x) < 1e-3:
        return ("$-$" if x < 0 else "") + sci(abs(x))
    return f(x, 6)


def count(x):
    """A large count as LaTeX: 1.06e6 -> $1.06\times10^{6}$."""
    mant, exp = f"{x:.2e}".split("e")
    return f"${mant}\\times10^{{{int(exp)}}}$"


def tol_text(r):
    """The tolerances of both engines, once where they agree: 0.01 -> $10^{-2}$."""
    def one(x):
        return sci(x).replace("$1.0\\times", "$")
    tols = [one(num(r[k])) for k in ("tol_exitflow", "tol_box2d") if math.isfinite(num(r[k]))]
    return " / ".join(dict.fromkeys(tols)) or "--"


def cases_table(rows):
    out = [r"% generated by workflow/studies/crosscheck.py -- do not edit",
           r"\begin{tabular}{@{}>{\raggedright\arraybackslash}p{0.14\linewidth}llllll>{\raggedright\arraybackslash}p{0.09\linewidth}@{}}",
           r"\toprule & & & \multicolumn{2}{c}{measured} & \multicolumn{2}{c}{error} & \\"
           r" \cmidrule(lr){4-5} \cmidrule(lr){6-7}",
           r"case & quantity & closed form & exitflow & Box2D & exitflow & Box2D & tol. \\ \midrule"]
    seen = set()
    for r in rows:
        case_id = r["id"][:2] if r["id"][0] in "abc" else r["id"][0]  # b1w -> b1, dv -> d
        label = CASE.get(case_id, esc(r["title"])) if case_id not in seen else ""
        seen.add(case_id)
        dagger = r"$^\dagger$" if r["err_basis"] != "relative" else ""
        box2d = val(num(r["box2d"])) if math.isfinite(num(r["box2d"])) else (
            "rigid" if r["quantity"].startswith("t_c") else "--")
        out.append(f"{label} & {QUANTITY.get(r['quantity'], esc(r['quantity']))} & {val(num(r['closed']))} & "
                   f"{val(num(r['exitflow']))} & {box2d} & {sci(num(r['err_exitflow']))}{dagger} & "
                   f"{sci(num(r['err_box2d']))}{dagger} & {tol_text(r)} \\\\")
    out += [r"\bottomrule", r"\end{tabular}"]
    return "\n".join(out) + "\n"


def fits_of(path):
    with open(path) as fh:
        doc = json.load(fh)
    return {(x["group"], x["model"]): x for x in doc["fits"]}


def beta_text(fit):
    if not fit or not fit["converged"]:
        return "no fit", "--", "--"
    ci = fit.get("beta_ci_boot") or fit.get("beta_ci_cov")
    return fd(fit["beta"]), (fd(ci[0]) if ci else "--"), (fd(ci[1]) if ci else "--")


def probe_macros(rows, probe_set, pts):
    """The probe (exitflow with other settings, e.g. a stiffer k_t) against both engines at its widths."""
    diffs, first = [], None
    for r in rows:
        x = float(r["D_over_d"])
        b, e = pts.get(x, {}).get("box2d"), pts.get(x, {}).get("exitflow")
        qp, sp = num(r["Q_mean"]), num(r["Q_err"])
        if not (b and e and math.isfinite(qp)):
            continue
        qb, qe = num(b["Q_mean"]), num(e["Q_mean"])
        sb, se = num(b["Q_err"]), num(e["Q_err"])
        item = {"x": x, "qp": qp, "sp": sp, "qb": qb, "sb": sb, "qe": qe, "se": se,
                "rel_p": (qb - qp) / qp, "sig_p": math.hypot(sb, sp) / qp,
                "rel_e": (qb - qe) / qe, "sig_e": math.hypot(sb, se) / qe}
        first = first or item
        diffs.append(f"$D/d = {x:g}$: ${item['rel_p']:+.3f} \\pm {item['sig_p']:.3f}$")
    sets = [esc(f"{k} = {fmt(v)}") for k, v in probe_set.items()]
    out = [macro("CcProbeSet", ", ".join(sets) or "--"),
           macro("CcProbeList", "; ".join(diffs) or "--")]
    if first:
        out += [macro("CcProbeWidth", f"{first['x']:g}"),
                macro("CcProbeQ", f"{f(first['qp'])} $\\pm$ {f(first['sp'], 2)}"),
                macro("CcProbeQExitflow", f"{f(first['qe'])} $\\pm$ {f(first['se'], 2)}"),
                macro("CcProbeQBox", f"{f(first['qb'])} $\\pm$ {f(first['sb'], 2)}"),
                macro("CcProbeRel", f"${first['rel_p']:+.3f} \\pm {first['sig_p']:.3f}$"),
                macro("CcProbeRelDefault", f"${first['rel_e']:+.3f} \\pm {first['sig_e']:.3f}$")]
    else:
        out += [macro(n, "--") for n in ("CcProbeWidth", "CcProbeQ", "CcProbeQExitflow", "CcProbeQBox",
                                         "CcProbeRel", "CcProbeRelDefault")]
    return out


def write_tex(block, profile, cases_csv, box2d_summary, out):
    """The case table, the silo table and the numbers of the text."""
    tolerance = float(block["tolerance"])
    cases = read_csv(cases_csv)
    write(out.cases_tex, cases_table(cases))
    by_id = {r["id"]: r for r in cases}

    means = read_csv(out.means)
    fits = fits_of(out.fit_json)
    with open(box2d_summary) as fh:
        b2 = json.load(fh)
    pts = {}
    for r in means:
        pts.setdefault(float(r["D_over_d"]), {})[r["engine"]] = r
    lines = [r"% generated by workflow/studies/crosscheck.py -- do not edit",
             r"\begin{tabular}{@{}rllllll@{}}",
             r"\toprule $D/d$ & $Q$ exitflow (1/s) & clogged & $Q$ Box2D (1/s) & clogged & "
             r"$(Q_{\rm B} - Q_{\rm e})/Q_{\rm e}$ & agree \\ \midrule"]
    n_cmp = n_agree = n_below = 0
    max_rel = 0.0
    for x in sorted(pts):
        e, b = pts[x].get("exitflow"), pts[x].get("box2d")
        qe, se = (num(e["Q_mean"]), num(e["Q_err"])) if e else (math.nan, math.nan)
        qb, sb = (num(b["Q_mean"]), num(b["Q_err"])) if b else (math.nan, math.nan)
        rel, verdict = "--", "--"
        if math.isfinite(qe) and math.isfinite(qb):
            d = qb - qe
            sig = math.hypot(se, sb)
            ok = abs(d) <= tolerance * qe + 2 * sig
            n_cmp += 1
            n_agree += ok
            n_below += d < 0
            max_rel = max(max_rel, abs(d) / qe)
            rel = f"${d / qe:+.3f} \\pm {sig / qe:.3f}$"
            verdict = "yes" if ok else "no"
        cell = lambda q, s: f"{f(q)} $\\pm$ {f(s, 2)}" if math.isfinite(q) else "--"
        lines.append(f"{x:g} & {cell(qe, se)} & {e['n_clogged'] if e else '--'}/{e['n_runs'] if e else '--'} & "
                     f"{cell(qb, sb)} & {b['n_clogged'] if b else '--'}/{b['n_runs'] if b else '--'} & "
                     f"{rel} & {verdict} \\\\")
    lines.append(r"\midrule")
    for model, label in (("power", r"$\beta$, $Q = C (D/d)^\beta$"), ("beverloo", r"$\beta$, $Q = C (D/d - k)^\beta$")):
        cells = []
        for eng in ("exitflow", "box2d"):
            bt, lo, hi = beta_text(fits.get((eng, model)))
            cells.append(f"{bt} [{lo}, {hi}]")
        lines.append(f"\\multicolumn{{2}}{{l}}{{{label}}} & \\multicolumn{{2}}{{l}}{{exitflow {cells[0]}}} & "
                     f"\\multicolumn{{3}}{{l}}{{Box2D {cells[1]}}} \\\\")
    lines += [r"\bottomrule", r"\end{tabular}"]
    write(out.silo_tex, "\n".join(lines) + "\n")

    # Numbers of the text.
    wall = {eng: sum(num(r["wall_seconds"]) for r in means if r["engine"] == eng) for eng in ("exitflow", "box2d")}
    steps = {eng: sum(num(r["steps"]) for r in means if r["engine"] == eng) for eng in ("exitflow", "box2d")}
    runs = {eng: sum(int(r["n_runs"]) for r in means if r["engine"] == eng) for eng in ("exitflow", "box2d")}
    clog = {eng: sum(int(r["n_clogged"]) for r in means if r["engine"] == eng) for eng in ("exitflow", "box2d")}
    def clog_widths(eng):
        xs = sorted(float(r["D_over_d"]) for r in means if r["engine"] == eng and int(r["n_clogged"]) > 0)
        return ", ".join(f"{x:g}" for x in xs) or "none"

    # Clogging: the runs at the widths where either engine clogged, one engine against the other.
    cw = {x for x in pts for e in pts[x].values() if int(e["n_clogged"]) > 0}
    cl = {eng: [sum(int(pts[x][eng]["n_clogged"]) for x in cw if eng in pts[x]),
                sum(int(pts[x][eng]["n_runs"]) for x in cw if eng in pts[x])] for eng in ("exitflow", "box2d")}
    p_clog = (float(stats.fisher_exact([[cl["exitflow"][0], cl["exitflow"][1] - cl["exitflow"][0]],
                                        [cl["box2d"][0], cl["box2d"][1] - cl["box2d"][0]]])[1]) if cw else math.nan)

    dt = {eng: next((num(r["dt"]) for r in means if r["engine"] == eng), math.nan) for eng in ("exitflow", "box2d")}
    common = sorted(float(r["D_over_d"]) for r in means if r["engine"] == "exitflow" and r["common"] == "1")
    bp = {eng: beta_text(fits.get((eng, "power"))) for eng in ("exitflow", "box2d")}
    d_row, c1, c2, e_row, ef_row = by_id["d"], by_id["c1"], by_id["c2"], by_id["e"], by_id["ef"]
    pade = num(d_row["box2d_discrete"])
    m = [r"% generated by workflow/studies/crosscheck.py -- do not edit",
         macro("CcProfile", esc(profile)),
         macro("CcTolerance", f"{100 * tolerance:g}\\,\\%"),
         macro("CcBoxDt", f"{dt['box2d']:g}"),
         macro("CcExitflowDt", f(dt["exitflow"], 2)),
         macro("CcVelIters", b2["box2d"]["velocity_iterations"]),
         macro("CcPosIters", b2["box2d"]["position_iterations"]),
         macro("CcThreshold", f"{b2['box2d']['restitution_threshold']:g}"),
         macro("CcSkin", f"{100 * b2['box2d']['skin']:g}"),
         macro("CcBoxVersion", esc(b2["box2d"]["version"])),
         macro("CcEPair", f(num(b2["restitution"]), 3)),
         macro("CcEWall", f(num(b2["restitution_wall"]), 3)),
         macro("CcParticles", b2["particles"]),
         macro("CcRunsPerEngine", runs["exitflow"]),
         macro("CcWallExitflow", f(wall["exitflow"], 3)),
         macro("CcWallBox", f(wall["box2d"], 3)),
         macro("CcStepsExitflow", count(steps["exitflow"])),
         macro("CcStepsBox", count(steps["box2d"])),
         macro("CcUsPerStepExitflow", f(1e6 * wall["exitflow"] / steps["exitflow"], 3) if steps["exitflow"] else "--"),
         macro("CcUsPerStepBox", f(1e6 * wall["box2d"] / steps["box2d"], 3) if steps["box2d"] else "--"),
         macro("CcClogExitflow", clog["exitflow"]),
         macro("CcClogBox", clog["box2d"]),
         macro("CcClogWidthsExitflow", clog_widths("exitflow")),
         macro("CcClogRunsExitflow", cl["exitflow"][1]),
         macro("CcClogRunsBox", cl["box2d"][1]),
         macro("CcClogFisherP", p_is(p_clog)),
         macro("CcClogWidthsBox", clog_widths("box2d")),
         macro("CcNWidths", len(pts)),
         macro("CcNCompared", n_cmp),
         macro("CcNAgree", n_agree),
         macro("CcNBoxBelow", n_below),
         macro("CcMaxRelDiff", f"{100 * max_rel:.0f}\\,\\%"),
         macro("CcCommonWidths", ", ".join(f"{x:g}" for x in common) or "--"),
         macro("CcBetaExitflow", bp["exitflow"][0]),
         macro("CcBetaExitflowCI", f"[{bp['exitflow'][1]}, {bp['exitflow'][2]}]"),
         macro("CcBetaBox", bp["box2d"][0]),
         macro("CcBetaBoxCI", f"[{bp['box2d'][1]}, {bp['box2d'][2]}]"),
         macro("CcErrEPair", sci(num(c1["err_exitflow"]))),
         macro("CcErrEWall", sci(num(c2["err_exitflow"]))),
         macro("CcErrEBox", sci(max(num(c1["err_box2d"]), num(c2["err_box2d"])))),
         macro("CcVtauExact", f(num(d_row["closed"]), 5)),
         macro("CcVtauBox", f(num(d_row["box2d"]), 5)),
         macro("CcVtauPade", f(pade, 5)),
         macro("CcVtauPadeErr", sci(abs(pade - num(d_row["closed"])) / num(d_row["closed"]))),
         macro("CcColumnExitflow", f(num(e_row["exitflow"]), 4)),
         macro("CcColumnBox", f(num(e_row["box2d"]), 4)),
         macro("CcFloorExitflow", f(num(ef_row["exitflow"]), 3)),
         macro("CcFloorBox", f(num(ef_row["box2d"]), 3)),
         ]
    probe = sweeps(block)[1]
    m += probe_macros(read_csv(out.probe) if probe[2] else [], probe[3], pts)
    write(out.vars, "\n".join(m) + "\n")
    print(f"crosscheck_tex: {len(cases)} case rows, {n_agree}/{n_cmp} widths agree")




def analyse(config, inputs, out):
    b = config[BLOCK]
    n_silo = sum(1 for d, _ in runs(config) if d.startswith("data/crosscheck/silo/"))
    silo, probe = inputs.summaries[:n_silo], inputs.summaries[n_silo:]
    aggregate(silo, float(b["d"]), out.runs, out.means)
    aggregate(probe, float(b["d"]), out.probe_runs, out.probe)
    run_fit(inputs.fit, out.runs, out.fit_json, out.fit_csv,
            ["--group", "value", "--status-col", "fit_status", "--keep", "ok", "--bootstrap",
             str(config["fit"]["bootstrap"]), "--seed", str(config["fit"]["seed"])])
    write_curves(out.fit_csv, out.curves)
    box2d = f"data/crosscheck/silo/engine~box2d/D~{fmt(b['D_over_d'][-1])}/seed~{seeds(b)[0]}/summary.json"
    write_tex(b, config["profile"], inputs.cases, box2d, out)
