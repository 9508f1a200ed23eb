#!/usr/bin/env python3
"""Aggregate the runs of one experiment into two CSV files.

    aggregate.py --experiment EXP --profile P --d D --means data/EXP.csv --runs data/EXP_runs.csv
                 data/runs/EXP/<param>~<value>/<D|W>~<width>/seed~<s>/summary.json ...

runs:  one row per run (the input of exitflow-fit, which fits its columns Q and Q_stderr).
    Q, Q_stderr      the run's flow rate as the means and fits use it: with the clog breaker on
                     (the run's measure.clog_break > 0) the flowing-state rate flow_rate_flowing (exits in
                     the window / the window's flowing time, clogged time left out; docs/outputs.md,
                     "Clogs"), else the plain windowed flow_rate; Q_kind says which (flowing | plain)
    clog_break, clogs_broken, clogs_in_window, clogged_time, flowing_time   from summary.json
means: one row per (value, exit width) with
    Q_mean           mean of Q over the runs with status ok (1/s)
    Q_stderr_seeds   standard error of that mean from the scatter across seeds, s/sqrt(n)
    Q_stderr_within  within-run error of the mean, sqrt(mean(flow_rate_stderr^2)/n)
    Q_err            the error bar used everywhere: the larger of the two
    n_runs, n_ok, n_clogged, n_unstable, wall_seconds (sum over runs), sim_time (mean)
and the provenance of every row: profile, git commit of the work tree, the simulator version and
the scene_sha256 of every run (space separated), and n_clogs (clogs broken in the windows, summed over
the runs) and clogged_fraction (clogged time / window time, over the runs with status ok). Clogged and
unstable runs are counted but left out of Q_mean (Q is the steady flow rate of an open exit). With the
clog breaker on a run clogs only when its breaks did not restart the flow for measure.clog_time s: every
clog is broken, its time removed, and the run kept, whether the clog came early or in the last seconds.
"""

import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # workflow/: the pipeline package
from pipeline.results import fnum, get, git_commit, read_run as read_run_of  # noqa: E402


def read_run(path, d_ref):
    fields, s, scene = read_run_of(path)
    parts = path.replace(os.sep, "/").split("/")
    if len(fields) != 3 or not ({"D", "W"} & set(fields)) or "runs" not in parts:
        sys.exit(f"aggregate.py: {path} is not a run path data/runs/EXP/P~V/D~W/seed~S/summary.json")
    wkind = "D" if "D" in fields else "W"
    param = next(k for k in fields if k not in (wkind, "seed"))
    exit_width = get(scene, "bunker.exit_width")
    clog_break = float(get(scene, "measure.clog_break", 0.0) or 0.0)
    flowing = clog_break > 0 and s.get("flow_rate_flowing") is not None
    width = float(fields[wkind])
    d_over_d = width if wkind == "D" else (
        width / d_ref if d_ref > 0 else width / float(get(scene, "particles.diameter", 1.0)))
    return {
        "experiment": parts[parts.index("runs") + 1], "param": param, "value": fields[param],
        "width_kind": wkind, "width": fields[wkind], "D_over_d": d_over_d,
        "exit_width": exit_width if exit_width is not None else "",
        "seed": fields["seed"], "status": s.get("status", "missing"),
        "clogged": int(bool(s.get("clogged", False))),
        "flow_rate": s.get("flow_rate"), "flow_rate_stderr": s.get("flow_rate_stderr"),
        "Q": s.get("flow_rate_flowing") if flowing else s.get("flow_rate"),
        "Q_stderr": s.get("flow_rate_flowing_stderr") if flowing else s.get("flow_rate_stderr"),
        "Q_kind": "flowing" if flowing else "plain", "clog_break": clog_break,
        "flow_rate_flowing": s.get("flow_rate_flowing"), "clogs_broken": s.get("clogs_broken", 0),
        "clogs_in_window": s.get("clogs_in_window", 0), "clogged_time": s.get("clogged_time", 0.0),
        "flowing_time": s.get("flowing_time"),
        "exits_in_window": s.get("exits_in_window"),
        "window_start": s.get("window_start"), "window_end": s.get("window_end"),
        "wall_seconds": s.get("wall_seconds"), "sim_time": s.get("sim_time"),
        "particles": s.get("particles"), "model": get(scene, "model", ""),
        "aspect_ratio": get(scene, "particles.aspect_ratio", ""),
        "restitution": s.get("restitution"), "t_c": s.get("t_c"), "dt": s.get("dt"),
        "version": s.get("version", ""), "scene_sha256": s.get("scene_sha256", ""),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--experiment", required=True)
    ap.add_argument("--profile", required=True)
    ap.add_argument("--d", type=float, default=0.0, help="reference diameter (m) for W~ widths")
    ap.add_argument("--means", required=True)
    ap.add_argument("--runs", required=True)
    ap.add_argument("summaries", nargs="+")
    a = ap.parse_args()

    runs = [read_run(p, a.d) for p in a.summaries]
    commit = git_commit()

    run_cols = ["experiment", "param", "value", "width_kind", "width", "D_over_d", "exit_width",
                "seed", "status", "clogged", "flow_rate", "flow_rate_stderr", "exits_in_window",
                "window_start", "window_end", "wall_seconds", "sim_time", "particles", "model",
                "aspect_ratio", "restitution", "t_c", "dt", "version", "scene_sha256",
                "Q", "Q_stderr", "Q_kind", "clog_break", "flow_rate_flowing", "clogs_broken",
                "clogs_in_window", "clogged_time", "flowing_time"]
    os.makedirs(os.path.dirname(a.runs) or ".", exist_ok=True)
    with open(a.runs + ".tmp", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(run_cols)
        for r in runs:
            w.writerow([fnum(r[c]) if isinstance(r[c], float) else r[c] for c in run_cols])
    os.replace(a.runs + ".tmp", a.runs)

    # Group by (value, width) in the order of the inputs (= the config's order).
    groups = {}
    for r in runs:
        groups.setdefault((r["value"], r["width_kind"], r["width"]), []).append(r)
    rows = []
    for (value, wkind, width), rs in groups.items():
        ok = [r for r in rs if r["status"] == "ok" and r["Q"] is not None]
        n = len(ok)
        q = [float(r["Q"]) for r in ok]
        mean = sum(q) / n if n else None
        se_seeds = math.sqrt(sum((x - mean) ** 2 for x in q) / (n - 1) / n) if n >= 2 else None
        se_within = (math.sqrt(sum(float(r["Q_stderr"] or 0) ** 2 for r in ok) / n / n)
                     if n else None)
        window = sum(float(r["window_end"] or 0) - float(r["window_start"] or 0) for r in ok)
        err = max(x for x in (se_seeds, se_within, 0.0) if x is not None) if n else None
        first = rs[0]
        rows.append({
            "experiment": a.experiment, "param": first["param"], "value": value,
            "width_kind": wkind, "width": width, "D_over_d": first["D_over_d"],
            "exit_width": first["exit_width"], "model": first["model"],
            "aspect_ratio": first["aspect_ratio"], "n_runs": len(rs), "n_ok": n,
            "n_clogged": sum(r["status"] == "clogged" for r in rs),
            "n_unstable": sum(r["status"] not in ("ok", "clogged") for r in rs),
            "Q_mean": mean, "Q_err": err, "Q_stderr_seeds": se_seeds,
            "Q_stderr_within": se_within,
            "Q_min": min(q) if q else None, "Q_max": max(q) if q else None,
            "Q_kind": " ".join(sorted({r["Q_kind"] for r in ok})),
            "n_clogs": sum(int(r["clogs_in_window"] or 0) for r in rs),
            "clogged_fraction": (sum(float(r["clogged_time"] or 0) for r in ok) / window
                                 if window > 0 else None),
            "wall_seconds": sum(float(r["wall_seconds"] or 0) for r in rs),
            "sim_time": sum(float(r["sim_time"] or 0) for r in rs) / len(rs),
            "particles": first["particles"], "restitution": first["restitution"],
            "t_c": first["t_c"], "profile": a.profile, "git_commit": commit,
            "sim_version": first["version"],
            "scene_sha256": " ".join(r["scene_sha256"] for r in rs),
        })
    cols = list(rows[0].keys())
    with open(a.means + ".tmp", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(cols)
        for r in rows:
            w.writerow([fnum(r[c]) if isinstance(r[c], float) or r[c] is None else r[c]
                        for c in cols])
    os.replace(a.means + ".tmp", a.means)
    print(f"{a.experiment}: {len(runs)} runs, {len(rows)} points -> {a.means}")


if __name__ == "__main__":
    main()
