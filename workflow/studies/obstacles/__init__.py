"""Obstacles before the exit (issue 32, items 2, 3 and 5), as one study (workflow/studies/__init__.py):
Q against a disk obstacle's height and size for the granular disks of Fig. 2a (mu = 0.5) and the
pedestrian model (aspect 2) with and without Helbing's social repulsion, at a narrow and a wider exit;
the exit's phi_c and v_c at each point; the seeds a 5 % change of Q would need; clogging against the
obstacle's height at the narrow exit; claims C9 (an obstacle can raise Q: Alonso-Marroquin et al., PRE 85,
020301(R) (2012)) and C10 (an obstacle reduces clogging: Zuriguel et al., PRL 107, 278001 (2011)),
judged here by the criteria of flow.CRITERION_C9 and clog.CRITERION_C10 (the claims machinery,
workflow/pipeline/claims/, judges C1-C8 only). Config: the `obstacles:` block (config/base.yaml, the
profiles' overlays; config/schema.yaml); the claims' texts: config/published.yaml (C9, C10); section:
paper/sections/obstacles.tex; figures: figures/obstacles.gp.

    design.py   the runs (model x D/d x obstacle size x height x seed, and the obstacle-free point)
    flow.py     per run and per point: Q, Q/Q0 with its error, phi_c and v_c, the power calculation, C9
    clog.py     the avalanche size, the clog rate's reduction factor, the lapse statistics, C10
    loads.py    forces on people with and without a column (issue 32, item 4): the pedestrian models and
                Helbing's room, the force bands of Fig. 2d, the largest load at the door, Helbing's T_k
    report.py   data/obstacles*.csv|json, paper/generated/obstacles_{vars,table,clog_table,power_table,loads_table}.tex
"""

import math

from pipeline.results import write_csv
from studies.obstacles import clog, design, flow, loads, report

BLOCK = "obstacles"
OUTPUTS = {
    "points": "data/obstacles.csv",
    "runs": "data/obstacles_runs.csv",
    "clogging": "data/obstacles_clogging.csv",
    "power": "data/obstacles_power.csv",
    "loads": "data/obstacles_loads.csv",
    "loads_runs": "data/obstacles_loads_runs.csv",
    "json": "data/obstacles.json",
    "vars": "paper/generated/obstacles_vars.tex",
    "table": "paper/generated/obstacles_table.tex",
    "clog_table": "paper/generated/obstacles_clog_table.tex",
    "power_table": "paper/generated/obstacles_power_table.tex",
    "loads_table": "paper/generated/obstacles_loads_table.tex",
}


def runs(config):
    return [(p["dir"], p["run"]) for p in design.points(config) + loads.points(config)]


def figures(config):
    b = config[BLOCK]
    series = " ".join(f"{m}:{design.fmt(D)}:{design.fmt(s)}" for m in b["models"]
                      for D in design.grid(b, m)["D_over_d"] for s in design.grid(b, m)["sizes"])
    tail = f"[{config['profile']} profile]"
    return {
        "obstacles_q": ("figures/obstacles.gp", {"pointsfile": "points", "clogfile": "clogging"},
                        {"panel": "q", "series": series, "plottitle": f"Q, phi_c and v_c against the obstacle's height {tail}"}),
        "obstacles_clogging": ("figures/obstacles.gp", {"pointsfile": "points", "clogfile": "clogging"},
                               {"panel": "clogging", "series": series, "zuriguel": clog.ZURIGUEL,
                                "plottitle": f"Clogging against the obstacle's height, D/d = "
                                             f"{design.fmt(b['clogging']['D_over_d'])} {tail}"}),
        "obstacles_loads": ("figures/obstacles.gp", {"pointsfile": "points", "clogfile": "clogging", "loadsfile": "loads"},
                            {"panel": "loads", "series": series,
                             "plottitle": f"Loads on people without and with a column {tail}"}),
    }


def analyse(config, inputs, out):
    b, c = config[BLOCK], config[BLOCK]["clogging"]
    points, lpoints = design.points(config), loads.points(config)
    summaries = list(inputs.summaries)
    runs = flow.read(points, summaries[:len(points)])
    bands = report.bands(config["published"])
    L = b["loads"]
    lruns = loads.read(lpoints, summaries[len(points):], bands, float(L["door"]),
                       float(config["helbing"]["fraction"]))
    lpts = loads.summarise(lruns, bands)
    pts = flow.summarise(runs)
    c9 = flow.judge_c9(pts, float(b["alpha"]), float(b["delta"]), float(b["level"]))
    family = sum(p["size"] is not None for p in pts)
    power = flow.power_rows(pts, float(b["delta"]), float(b["alpha"]), float(b["power"]), family,
                            {m: len(design.sweeps.seeds(design.grid(b, m))) for m in b["models"]})
    peaks = flow.peaks(pts)
    paths = {}
    for p, s in zip(points, inputs.summaries):
        paths.setdefault((p["model"], p["D_over_d"], p["size"], p["h"]), []).append(s)
    crows = clog.rows(pts, c["model"], c["D_over_d"], float(b["level"]), float(c["tmin_factor"]),
                      float(c["burst_factor"]), int(config["clogging"]["min_tail"]), paths)
    c10 = clog.judge_c10(crows, float(b["alpha"]))
    write_csv(out.runs, ["model", "D_over_d", "size", "h", "seed", "status", "Q", "Q_stderr", "clogs", "exits",
                         "sim_time", "wall_seconds", "dir"], runs)
    cols = ["model", "D_over_d", "size", "h", "runs", "n", "stuck", "Q_mean", "Q_sd", "Q_se", "Q_block", "Q0", "n0",
            "ratio", "ratio_se", "upper", "p", "raised", "phi_c", "v_c", "phi_ratio", "v_ratio", "clogs", "exits",
            "s_mean", "wall_seconds"]
    for p in pts:
        p.setdefault("upper", math.nan)
    for p in pts:
        p["series"] = f"{p['model']}:{design.fmt(p['D_over_d'])}:{design.fmt(p['size'])}"
    write_csv(out.points, ["series"] + cols, pts)
    write_csv(out.power, list(power[0]), power)
    write_csv(out.clogging, list(crows[0]), crows)
    write_csv(out.loads_runs, list(lruns[0]), lruns)
    lwide = loads.wide(lpts)
    write_csv(out.loads, list(lwide[-1]), lwide)
    report.write_all(config, pts, peaks, power, crows, c9, c10, runs, out,
                     extra=report.write_loads(config, bands, lpts, lruns, out))
