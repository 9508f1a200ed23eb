#!/usr/bin/env python3
"""The design step (issue 30, item 2): size a profile's experiments by the precision their claims need, from a
pilot, and write the overlay that gives them those seeds and windows.

    /usr/bin/python3 tools/design.py --pilot DIR [--profile config/full.yaml] [--out config/design/full.yaml]

DIR is a tree in which a profile ran (its data/claims.json, data/<exp>_runs.csv, data/helbing_runs.csv; e.g. a
clone after `bash tools/regenerate.sh full`). For every claim, the pilot's precision (data/claims.json: reached,
needed, status; workflow/pipeline/claims/precision.py) sets the relative standard error its experiments' points
need: the pilot's times needed / reached. Each experiment's variance per seed and per second of window and its
cost come from its pilot runs (workflow/pipeline/design.py: estimate), and its seeds and window from that target
(allocate): the strictest target among its claims whose cost stays within the budget per claim (config
precision.budget_core_hours). A claim over the budget is listed as "would need N core-hours" and sizes nothing; a
misfit-bound claim (an exponent whose form chi2 rejects) or one without an estimate sizes nothing either: more
runs would not decide it. C6 (force bands over time) and C8 (Helbing's escape time) scale by seeds only.

The obstacles study's claims (C9, C10: `obstacles`) are sized by their own power calculations (see obstacles()).

The overlay (YAML, merged after the profile's own file when the profile names it under `design_overlay:`) sets
experiments.<exp>.seeds and .set.measure.window, helbing.seeds, obstacles.models.<model>.seeds, and records the pilot and the table under
`design:` (what the paper prints). Prints the table.
"""

import argparse
import json
import math
import os
import sys

import numpy as np
import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "workflow"))
from pipeline import config as cfg  # noqa: E402
from pipeline import design, sweeps  # noqa: E402
from pipeline.tex import num, read_csv as rows  # noqa: E402

QUANTITY = {"C1", "C2", "C3", "C4", "C5", "C7"}   # claims on flow rates (seeds and window); C6, C8: seeds only


def plain(x):
    """numpy scalars as Python numbers, recursively (yaml.safe_dump writes only those)."""
    if isinstance(x, dict):
        return {k: plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [plain(v) for v in x]
    if isinstance(x, np.generic):
        return x.item()
    return x


def experiments_of(config, data):
    """claim -> the experiments it is judged on (config `claims:` and the fitted sweeps; granular by model)."""
    c = config.get("claims") or {}
    fitted = [e for e in config["experiments"] if sweeps.fitted(config, e) and
              os.path.exists(os.path.join(data, f"{e}_fit.json"))]
    model = {e: {r["model"] for r in rows(os.path.join(data, f"{e}.csv"))} for e in fitted}
    ped = c.get("pedestrian", "pedexp")
    return {"C1": [e for e in fitted if "granular" in model[e] and e != ped], "C2": [c.get("friction", "fig2a")],
            "C3": [c.get("polydispersity", "fig2b")], "C4": [c.get("speed", "fig2c")], "C5": ["table1"],
            "C6": ["table1"], "C7": [ped], "C8": ["helbing"]}


def pilot_runs(data, exp):
    out = []
    for r in rows(os.path.join(data, f"{exp}_runs.csv")):
        if r.get("status") != "ok":
            continue
        out.append({"point": (r["value"], r["D_over_d"]), "Q": num(r["Q"]), "Q_stderr": num(r["Q_stderr"]),
                    "T": num(r["window_end"]) - num(r["window_start"]), "wall_seconds": num(r["wall_seconds"]),
                    "sim_time": num(r["sim_time"])})
    return out


def provenance(data, exp):
    r = rows(os.path.join(data, f"{exp}.csv"))[0]
    return r.get("profile", ""), r.get("git_commit", "")


def obstacles(data, config, budget, min_seeds):
    """C9 and C10 (the obstacles study, issue 32): their design rows and the seeds a model they size. C9: each
    model and width needs the seeds the study's power calculation asks for (data/obstacles_power.csv: a change
    of `delta` in Q at Holm's strictest level); a model's seeds serve all its widths, so the needs are funded
    cheapest first within the budget (design.fund) and the rest listed with their cost. C10: at the clogging
    width, the seeds a point that find a halving of the clog rate (the criterion's threshold) at Holm's
    strictest level over the obstacle points, from the obstacle-free point's clogs per seed
    (data/obstacles_clogging.csv). Costs: the pilot's mean run time of the model, times its points."""
    b = config["obstacles"]
    runs = [r for r in rows(os.path.join(data, "obstacles_runs.csv")) if r.get("status") in ("ok", "clogged")]
    per_seed = {}   # model -> core-hours a seed over all its points
    for m in {r["model"] for r in runs}:
        rs = [r for r in runs if r["model"] == m]
        points = len({(r["D_over_d"], r["size"], r["h"]) for r in rs})
        per_seed[m] = points * float(np.mean([num(r["wall_seconds"]) for r in rs])) / 3600
    power = [r for r in rows(os.path.join(data, "obstacles_power.csv")) if r["model"] in per_seed]
    seeds = {r["model"]: int(num(r["seeds"])) for r in power}
    cost = lambda m, n: per_seed[m] * n
    needs = [(r["model"], num(r["D_over_d"]), int(num(r["n_needed"]))) for r in power if r["n_needed"] not in ("", None)]
    n9, _, left = design.fund(seeds, needs, cost, budget)
    out = [{"claim": "C9", "experiments": ["obstacles"], "status": "power", "reached": math.nan, "needed": math.nan,
            "core_hours": sum(cost(m, k) for m, k in n9.items()),
            "decision": "sized" if not left else "sized in part: " + "; ".join(
                f"{m} at D/d = {w:g} would need {k} seeds ({h:.3g} core-hours)" for m, w, k, h in left),
            "alloc": {f"obstacles/{m}": {"seeds": k, "window": None} for m, k in n9.items()}}]
    c = b["clogging"]
    crows = rows(os.path.join(data, "obstacles_clogging.csv"))
    base = next((r for r in crows if r["size"] in ("", None)), None)
    m_pts = sum(1 for r in crows if r["size"] not in ("", None))
    n10 = (design.seeds_for_rate_ratio(num(base["clogs"]) / num(base["n"]), 0.5, float(b["alpha"]) / max(1, m_pts),
                                       float(b["power"]), min_seeds) if base and num(base["n"]) > 0 else None)
    model = c["model"]
    if n10 is None or model not in n9:
        out.append({"claim": "C10", "experiments": ["obstacles"], "status": "no estimate", "reached": math.nan,
                    "needed": math.nan, "decision": "not sized: the pilot's obstacle-free point has no clogs"})
        return out, n9
    h = cost(model, max(n9[model], n10))
    row = {"claim": "C10", "experiments": ["obstacles"], "status": "power", "reached": math.nan, "needed": math.nan,
           "core_hours": h, "alloc": {f"obstacles/{model}": {"seeds": max(n9[model], n10), "window": None}}}
    if h > budget:
        row["decision"] = f"would need {h:.3g} core-hours (budget {budget:g}): not run half-way"
    else:
        row["decision"] = "sized"
        n9[model] = max(n9[model], n10)
    out.append(row)
    return out, n9


def plan(pilot, config, min_seeds, max_window):
    """(overlay, table rows) of the design."""
    data = os.path.join(pilot, "data")
    with open(os.path.join(data, "claims.json")) as fh:
        claims = json.load(fh)
    budget = float(config["precision"]["budget_core_hours"])
    exps = experiments_of(config, data)
    est = {e: design.estimate(pilot_runs(data, e)) for c in QUANTITY for e in exps[c]}
    table, sized = [], {}
    for c in sorted(k for k in claims if k.startswith("C")):
        pr = claims[c].get("precision") or {}
        status, reached, needed = pr.get("status"), pr.get("reached", math.nan), pr.get("needed", math.nan)
        row = {"claim": c, "experiments": exps.get(c, []), "status": status, "reached": reached, "needed": needed}
        if status in ("misfit-bound", "difference-bound", "no estimate") or not (reached and math.isfinite(reached)):
            row["decision"] = f"not sized ({status}): more runs would not decide it"
            table.append(row)
            continue
        # the factor on the seeds that reaches the target: (reached / needed)^2, or the claim's own (C2's
        # difference does not shrink with the seeds; precision.cost)
        k = float(pr.get("factor") or math.nan)
        k = k if math.isfinite(k) and k > 0 else (reached / needed) ** 2
        ratio = 1 / math.sqrt(k)
        if c in QUANTITY:
            alloc = {e: design.allocate(est[e], est[e]["se_rel"] * ratio, min_seeds, max_window) for e in exps[c]}
            hours = sum(h for _, _, h in alloc.values())
        else:
            n0 = int(pr.get("seeds") or 1)
            n = design.seeds_only(n0, k, min_seeds)
            alloc = {e: (n, None, float(pr.get("core_hours") or 0) * n / n0) for e in exps[c]}
            hours = sum(h for _, _, h in alloc.values())
        row.update({"core_hours": hours, "alloc": {e: {"seeds": n, "window": T} for e, (n, T, _) in alloc.items()}})
        if hours > budget:
            row["decision"] = f"would need {hours:.3g} core-hours (budget {budget:g}): not run half-way"
        else:
            row["decision"] = "sized"
            for e, (n, T, _) in alloc.items():
                s = sized.setdefault(e, {"seeds": 0, "window": None})
                s["seeds"] = max(s["seeds"], n)
                if T is not None:
                    s["window"] = max(s["window"] or 0, T)
        table.append(row)
    # Helbing's faster-is-slower verdict (C8's room): the seeds a v0 that find the pilot's own rise of T_k from its
    # minimum to the largest v0 (one-sided Welch at the claims' alpha, power `precision.power`): the size at which
    # this profile reaches the pilot's verdict (issue 30, item 5), within the budget
    hb = os.path.join(data, "helbing_runs.csv")
    if os.path.exists(hb):
        by = {}
        for r in rows(hb):
            if r.get("Tk") not in ("", None):
                by.setdefault(num(r["v0"]), []).append((num(r["Tk"]), num(r["wall_seconds"])))
        if len(by) >= 2:
            vmin = min(by, key=lambda v: np.mean([t for t, _ in by[v]]))
            vmax = max(by)
            n = design.seeds_for_effect([t for t, _ in by[vmax]], [t for t, _ in by[vmin]],
                                        float((config.get("claims") or {}).get("alpha", 0.05)),
                                        float(config["precision"]["power"]), min_seeds)
            v0s = (config.get("helbing") or {}).get("v0", [])
            cost = (n or 0) * sum(np.mean([w for _, w in by[v]]) for v in by) / len(by) * len(v0s) / 3600
            row = {"claim": "C8 (Helbing's verdict)", "experiments": ["helbing"], "status": "effect",
                   "reached": float(np.mean([t for t, _ in by[vmax]]) / np.mean([t for t, _ in by[vmin]]) - 1),
                   "needed": math.nan, "core_hours": cost}
            if n is None:
                row["decision"] = "not sized: the pilot shows no rise from its minimum to the largest v0"
            elif cost > budget:
                row["decision"] = f"would need {cost:.3g} core-hours (budget {budget:g})"
            else:
                row["decision"] = "sized"
                row["alloc"] = {"helbing": {"seeds": n, "window": None}}
                s = sized.setdefault("helbing", {"seeds": 0, "window": None})
                s["seeds"] = max(s["seeds"], n)
            table.append(row)
    obstacle_seeds = {}
    if os.path.exists(os.path.join(data, "obstacles_power.csv")) and config.get("obstacles"):
        rows_, obstacle_seeds = obstacles(data, config, budget, min_seeds)
        table += rows_
    overlay = {}
    if obstacle_seeds:
        overlay["obstacles"] = {"models": {m: {"seeds": n} for m, n in obstacle_seeds.items()}}
    for e, s in sized.items():
        if e == "helbing":
            overlay.setdefault("helbing", {})["seeds"] = s["seeds"]
            continue
        x = overlay.setdefault("experiments", {}).setdefault(e, {"seeds": s["seeds"]})
        if s["window"] is not None:
            x["set"] = {**(config["experiments"][e].get("set") or {}),
                        "measure.window": float(5 * math.ceil(s["window"] / 5))}
    profile, commit = provenance(data, "table1")
    overlay["design"] = {"pilot": {"dir": os.path.abspath(pilot), "profile": profile, "commit": commit},
                         "budget_core_hours": budget, "min_seeds": min_seeds, "max_window": max_window,
                         "claims": [{k: v for k, v in r.items() if k != "alloc"} | (
                             {"alloc": r["alloc"]} if "alloc" in r else {}) for r in table]}
    return overlay, table


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--pilot", required=True, help="a tree in which a profile ran (its data/)")
    ap.add_argument("--profile", default="config/full.yaml", help="the profile to size (its claims, experiments)")
    ap.add_argument("--out", default="config/design/full.yaml")
    ap.add_argument("--min-seeds", type=int, default=3, help="at least this many seeds a point (Welch, TOST)")
    ap.add_argument("--max-window", type=float, default=200.0, help="s, the longest window a run may get")
    ap.add_argument("--budget", type=float, default=None,
                    help="core-hours per claim (default: the profile's precision.budget_core_hours)")
    a = ap.parse_args()
    os.chdir(ROOT)
    config = cfg.load(a.profile)
    if a.budget is not None:
        config["precision"]["budget_core_hours"] = a.budget
    if not os.path.exists(os.path.join(a.pilot, "data", "claims.json")):
        sys.exit(f"design.py: {a.pilot}/data/claims.json is missing: run a profile there first")
    overlay, table = plan(a.pilot, config, a.min_seeds, a.max_window)
    os.makedirs(os.path.dirname(a.out) or ".", exist_ok=True)
    head = (f"# generated by tools/design.py from the pilot {overlay['design']['pilot']['profile']} at "
            f"{overlay['design']['pilot']['commit']} -- rerun it, do not edit\n")
    with open(a.out + ".tmp", "w") as fh:
        fh.write(head + yaml.safe_dump(plain(overlay), sort_keys=False, default_flow_style=None, width=120))
    os.replace(a.out + ".tmp", a.out)
    print(f"{'claim':6} {'status':16} {'reached':>9} {'needed':>7} {'core-h':>8}  decision / seeds, window")
    for r in table:
        alloc = "; ".join(f"{e}: {x['seeds']} seeds" + (f", {x['window']:.0f} s" if x["window"] else "")
                          for e, x in (r.get("alloc") or {}).items())
        print(f"{r['claim'][:6]:6} {str(r['status']):16} {r['reached']:9.3g} {r['needed']:7.3g} "
              f"{r.get('core_hours', math.nan):8.3g}  {r['decision']}" + (f" ({alloc})" if alloc else ""))
    print(f"-> {a.out}")


if __name__ == "__main__":
    main()
