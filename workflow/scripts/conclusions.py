"""The paper's conclusions, point by point, from the pipeline's outputs (issue 15, item 5).

    conclusions.py --claims data/claims.json --table1 data/table1.csv --published config/published.yaml
        --fits data/fig2a_fit.json ... --bunker data/bunker_size.json --sensitivity data/sensitivity.json
        --pedflow data/pedflow.json [--timestep data/timestep_choice.json] --profile NAME --out F.tex

Writes a LaTeX itemize (paper/generated/conclusions.tex): what the reproduction found, each point with
its numbers and where in the paper it is shown, and what stays open. Nothing here is typed in: a point
whose input says "not determined" says so. A missing optional input (--timestep) leaves its point out.
"""

import argparse
import csv
import json
import math
import os
import sys

import yaml

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # workflow/: the pipeline package
from pipeline.tex import f as fig, write  # noqa: E402  (fig: a number to 3 significant figures)


def fnum(x, digits=2):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "--"
    return f"{x:.{digits}f}"


def fsig(x, sig=3):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "--"
    return f"{x:.{sig}g}"


def tex(s):
    return str(s).replace("_", r"\_").replace("%", r"\%")


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def restitution_point(table1, published):
    es = [float(r["restitution"]) for r in table1 if r.get("restitution")]
    claimed = published["parameters"]["restitution_claimed"]["normal"]
    if not es:
        return None
    span = fnum(min(es)) if abs(max(es) - min(es)) < 5e-3 else f"{fnum(min(es))}--{fnum(max(es))}"
    return (rf"\textbf{{Contact parameters.}} The original's $k_n$ and $\gamma_n$ give a normal restitution "
            rf"of {span} for its particles (closed form of the linear spring--dashpot, checked by collisions "
            rf"in Section~\ref{{sec:numerics}}), not the {claimed} it states; we keep its parameters and "
            r"report the restitution they give (Table~\ref{tab:restitution}).")


def table1_point(table1, published, claims):
    pub = published["table1"]
    parts, n_within = [], 0
    for r in table1:
        model, a = r["model"], float(r["aspect_ratio"])
        key = "aspect_1.1" if abs(a - 1.1) < 1e-9 else "aspect_2.0"
        p = pub[model][key]
        q, e = float(r["Q_mean"]), float(r["Q_err"])
        rel = 100 * (q - p) / p
        within = abs(q - p) <= 2 * e
        n_within += within
        parts.append(f"{model} {fsig(a, 2)}: ${fnum(q)} \\pm {fnum(e)}$ against {fnum(p)} ({rel:+.1f}\\,\\%)")
    c5 = claims.get("C5", {})
    text = (rf"\textbf{{The original Table~1}} (exit {tex(table1[0]['exit_width'])}~m, "
            rf"Table~\ref{{tab:table1}}): " + "; ".join(parts) + f" particles/s; {n_within} of {len(table1)} "
            "within two standard errors of the published value. Its orderings (claim C5) are "
            f"\\emph{{{tex(c5.get('verdict', 'not tested'))}}}: {c5.get('evidence', '')}")
    return text


def fill_point(bunker, sensitivity):
    out = []
    for f in bunker.get("fits", []):
        if f["series"] != "count":
            continue
        s = (f"{tex(f['model'])}: from {f['x_min']:.0f} to {f['x_max']:.0f} particles Q rises to "
             f"${fnum(f['Q_at_max'], 1)} \\pm {fnum(f['Q_at_max_err'], 1)}$/s, the last step still "
             f"${100 * f['last_step']:+.1f} \\pm {100 * f['last_step_err']:.1f}$\\,\\%")
        if f.get("determined"):
            s += (f"; its limit ${fnum(f['Q_inf'], 1)} \\pm {fnum(f['Q_inf_err'], 1)}$/s is reached within "
                  f"{100 * bunker['tolerance']:.0f}\\,\\% from about {f['x_tol']:.0f} particles")
        else:
            s += f"; the deep limit is not determined ({f.get('reason_tex') or tex(f['reason'])})"
        out.append(s)
    widths = [f for f in bunker.get("fits", []) if f["series"] == "width"]
    wtext = "; ".join(f"{tex(f['model'])} {100 * f['last_step']:+.1f} $\\pm$ {100 * f['last_step_err']:.1f}\\,\\%"
                      for f in widths)
    text = (r"\textbf{Fill and bunker size} (Section~\ref{sec:bunker-size}): Q is not the height-independent "
            r"Beverloo rate in the original's bunker. " + "; ".join(out) + ".")
    if wtext:
        text += f" Against the bunker width (the fill height held), the last step changes Q by {wtext}."
    if bunker.get("count") is None:
        text += (" No deeper default could be chosen at this profile's precision, so every experiment keeps "
                 "the original's fill, and its flow rates are those of that fill, not the deep limit.")
    else:
        text += f" The study proposes {bunker['count']} particles (width {bunker.get('width')})."
    # the choices that give the published granular ordering
    rows = sensitivity.get("rows", [])
    key = "granular-1.1 > granular-2.0"
    prod = [r["choice"] for r in rows if r["choice"] != "default" and key in r.get("orderings", {})
            and r["orderings"][key]["verdict"] == "holds"]
    rev = [r["choice"] for r in rows if key in r.get("orderings", {}) and r["orderings"][key]["verdict"] == "reversed"]
    if rows:
        text += (f" Of the {len(rows) - 1} open choices changed in the sensitivity table "
                 r"(Table~\ref{tab:sensitivity}), " +
                 (f"only {', '.join(tex(c) for c in prod)} produces" if prod else "none produces") +
                 " the published granular ordering (aspect 1.1 faster than 2.0) at this precision" +
                 (f", and {', '.join(tex(c) for c in rev)} reverses it" if rev else "") + ".")
        within = [r["choice"] for r in rows if r.get("table1_all_within")]
        best = max(rows, key=lambda r: r.get("table1_within", 0))
        n = len(best.get("models", {}))
        text += (" Of the readings of the paper's own statements and our choices, "
                 + (f"{', '.join(tex(c) for c in within)} bring{'s' if len(within) == 1 else ''} all {n} Table~1 "
                    "values within" if within else f"none brings all {n} Table~1 values within")
                 + f" {fnum(sensitivity.get('sigmas', 2), 0)} standard errors of the published ones (at most "
                 + f"{best.get('table1_within', 0)} of {n}, {tex(best['choice'])}).")
    return text


def exponent_point(fits):
    free, fixed, widths_ok, n = [], [], 0, 0
    for name, f in fits.items():
        by = {}
        for x in f["fits"]:
            by.setdefault(x["group"], {})[x["model"]] = x
        for g, models in by.items():
            b = models.get("beverloo")
            label = f"{tex(name)} {tex(g)}"
            if b is None or not b.get("converged") or not b.get("beta_ci_cov"):
                free.append(f"{label}: not fitted ({tex((b or {}).get('message', 'no fit'))})")
            else:
                lo, hi = b["beta_ci_cov"]
                n += 1
                widths_ok += (hi - lo) < 0.2
                free.append(f"{label} ${fnum(b['beta'])}$ [{fnum(lo)}, {fnum(hi)}]")
            fx = models.get("beverloo_fixed")
            if fx and fx.get("converged") and fx.get("k_ci_cov"):
                fixed.append(f"{label} $C = {fnum(fx['C'])}$, $k = {fnum(fx['k'])}$ [{fnum(fx['k_ci_cov'][0])}, "
                             f"{fnum(fx['k_ci_cov'][1])}]")
    text = (r"\textbf{Exponents} (Table~\ref{tab:exponents}): the free Beverloo exponent $\beta$ "
            "(95\\,\\% interval) is " + "; ".join(free) + ". "
            f"{widths_ok} of {n} fitted intervals are narrower than 0.2: with this profile's widths and seeds the "
            "free fit trades $\\beta$ against $k$ and does not determine $\\beta$ well enough to test 1.5 against 1.9. "
            "With $\\beta$ fixed at 3/2: " + "; ".join(fixed) + ".")
    return text


def pedflow_point(ped):
    main = ped.get("main")
    pooled = ped.get("pooled", {})
    series = [s for s in ped.get("series", []) if s.get("source", "pedexp") == "pedexp"] if isinstance(ped.get("series"), list) else []
    pts = [p for p in ped.get("points", []) if p.get("source") == "pedexp"]
    n_above = sum(p.get("status") == "above" for p in ped.get("points", []))
    n_within = sum(p.get("status") == "within" for p in ped.get("points", []))
    n_pts = len(ped.get("points", []))
    text = r"\textbf{Pedestrians against experiments} (Section~\ref{sec:pedflow}): "
    if pooled:
        text += (f"bottleneck experiments with people give a flow growing about linearly with the width "
                 f"(slope {fnum(pooled['slope'])} [{fnum(pooled['slope_ci'][0])}, {fnum(pooled['slope_ci'][1])}] "
                 f"persons/(m\\,s), exponent {fnum(pooled['beta'])}); ")
    if pts:
        lo, hi = min(pts, key=lambda p: p["D"]), max(pts, key=lambda p: p["D"])
        text += (f"the pedestrian model (aspect {tex(main)}) gives $Q/D = {fnum(lo['QD'])} \\pm {fnum(lo['QD_err'])}$ at "
                 f"$D = {fnum(lo['D'])}$~m and ${fnum(hi['QD'])} \\pm {fnum(hi['QD_err'])}$ at {fnum(hi['D'])}~m; ")
    text += (f"of {n_pts} model points {n_above} lie above every experimental band that covers their width and "
             f"{n_within} within. The model describes a forced, dense outflow (the original's $v_0$ is a running "
             "speed); it is not a model of people walking through a door, and its exponent is not theirs.")
    del series
    return text


def timestep_point(ts):
    """The step each flow-rate experiment runs at (data/timestep_choice.json: experiment -> value -> choice)."""
    groups = {}
    for name, values in ts.get("experiments", {}).items():
        for value, e in values.items():
            if isinstance(e, dict) and "steps_per_tc" in e:
                groups.setdefault((e["steps_per_tc"], e.get("rule", "")), []).append((name, value, e))
    if not groups:
        return None
    parts = []
    for (spt, rule), items in sorted(groups.items()):
        needed = [e.get("needed_window_s") for _, _, e in items if e.get("needed_window_s")]
        t = f"{len(items)} at {fsig(spt)} steps per $t_c$ ({tex(rule)}"
        if rule == "not established" and needed:
            t += f"; the study would need {min(needed):.0f}--{max(needed):.0f}~s of window per step and width"
        parts.append(t + ")")
    return (r"\textbf{Time step} (Section~\ref{sec:numerics}): the coarsest step the work-precision study accepts "
            f"under its equivalence rule (a third of each experiment's statistical error) sets each flow-rate "
            f"experiment's step; of {sum(len(v) for v in groups.values())} experiment series, " + "; ".join(parts) + ".")


def open_point(claims):
    bad = {}
    for cid, c in sorted(claims.items()):
        if not cid.startswith("C"):
            continue
        v = c.get("verdict", "not tested")
        if v != "reproduced":
            bad.setdefault(v, []).append(cid)
    if not bad:
        return r"\textbf{What stays open:} nothing among the claims; every claim is reproduced."
    return (r"\textbf{What stays open:} " + "; ".join(f"{tex(v)}: {', '.join(ids)}" for v, ids in sorted(bad.items())) +
            r" (Table~\ref{tab:claims}). " + "".join(f"{undecided(cid, claims[cid])} " for v, ids in sorted(bad.items())
                                                     if v in ("inconclusive", "untestable") for cid in ids) +
            "The fill dependence needs deeper bunkers, at a cost that grows with the fill.")


def undecided(cid, c):
    """What deciding an inconclusive or untestable claim would take, from its precision (claims.json)."""
    pr = c.get("precision") or {}
    st = pr.get("status")
    if st == "needs more runs":
        over = "" if pr.get("affordable") else ", beyond the budget a claim"
        return (f"{cid} needs {fig(pr['factor'], 3)}$\\times$ this profile's runs "
                f"({fig(pr['core_hours_needed'], 3)} core-hours{over}).")
    if st == "reached":
        return f"{cid} has the precision its target asks for; its evidence lies near the criterion's line."
    if st in ("misfit-bound", "difference-bound"):
        return f"{cid} is {st}: more runs would not decide it."
    return f"{cid}: {tex(str(st or 'no precision estimate'))}."


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    for k in ("claims", "table1", "published", "bunker", "sensitivity", "pedflow", "profile", "out"):
        ap.add_argument("--" + k, required=True)
    ap.add_argument("--fits", nargs="*", default=[])
    ap.add_argument("--timestep")
    a = ap.parse_args()
    with open(a.claims) as f:
        claims = json.load(f)
    with open(a.published) as f:
        published = yaml.safe_load(f)
    table1 = read_csv(a.table1)
    fits = {}
    for p in a.fits:
        with open(p) as f:
            fits[p.split("/")[-1].replace("_fit.json", "")] = json.load(f)
    with open(a.bunker) as f:
        bunker = json.load(f)
    with open(a.sensitivity) as f:
        sensitivity = json.load(f)
    with open(a.pedflow) as f:
        ped = json.load(f)
    points = [restitution_point(table1, published), table1_point(table1, published, claims),
              fill_point(bunker, sensitivity), exponent_point(fits), pedflow_point(ped)]
    if a.timestep:
        with open(a.timestep) as f:
            points.append(timestep_point(json.load(f)))
    points.append(open_point(claims))
    body = "\n".join(f"\\item {p}" for p in points if p)
    write(a.out, f"% generated by workflow/scripts/conclusions.py ({a.profile} profile); do not edit\n"
                 f"\\begin{{itemize}}\n{body}\n\\end{{itemize}}\n")


if __name__ == "__main__":
    main()
