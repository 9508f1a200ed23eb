#!/usr/bin/env python3
"""Aggregate the escape-panic runs (Helbing, Farkas & Vicsek 2000) into two CSV files.

    helbing_aggregate.py --profile P --tau 0.5 --fraction 0.9
        --means data/helbing.csv --runs data/helbing_runs.csv
        data/runs/helbing/v0~<v0>/seed~<s>/summary.json ...

Escape times are seconds after the exit opened (bunker.settle_time of the run's scene.yaml; 0 in
scenes/helbing_room.yaml), read from the run's exits.csv:
    T_all   the time of the last exit, for runs in which every particle left
            (summary.json's evacuation_time, which this script checks against exits.csv)
    T_k     the time of the k-th exit, k = ceil(fraction N): Helbing's first 180 of 200 for N = 200
            and fraction 0.9; for runs with at least k exits (a run that clogged later counts)

runs:  one row per run: v0, g, seed, status, outcome, exits, k, T_k, T_all, ...
       outcome: evacuated (all left), clogged (no exit for measure.clog_time s), unstable, or
       timeout (the run reached the end of measure.window with particles left).
means: one row per v0 (config order):
    n_runs, n_evacuated, n_clogged, n_unstable, n_timeout
    k, n_Tk, Tk_mean, Tk_sd, Tk_lo, Tk_hi, Tk_min, Tk_max      over the runs with at least k exits
    n_Tall, Tall_mean, Tall_sd, Tall_lo, Tall_hi, ...           over the fully evacuated runs
    *_lo, *_hi: 95 % Student-t interval of the mean, mean -+ t(0.975, n-1) sd / sqrt(n) (n >= 2)
    wall_seconds (summed over runs), sim_time (mean), dt, particles, and the provenance:
    profile, git_commit, sim_version, scene_sha256 of every run (space separated).
"""

import argparse
import csv
import math
import os
import re
import sys

from scipy import stats

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from aggregate import fnum, get, git_commit, read_run_files  # noqa: E402

RUN_RE = re.compile(r"data/runs/helbing/v0~(?P<v0>[^/]+)/seed~(?P<seed>\d+)/summary\.json$")
LEVEL = 0.95


def read_run(path, tau, fraction):
    m = RUN_RE.search(path.replace(os.sep, "/"))
    if not m:
        sys.exit(f"helbing_aggregate.py: {path} is not data/runs/helbing/v0~V/seed~S/summary.json")
    folder = os.path.dirname(path)
    s, scene, times, _ = read_run_files(path)
    v0 = float(get(scene, "driving.v0"))
    g = float(get(scene, "driving.g"))
    if abs(v0 - float(m["v0"])) > 1e-12 or abs(g - v0 / tau) > 1e-9 * max(1.0, g):
        sys.exit(f"helbing_aggregate.py: {folder}: scene has v0 = {v0}, g = {g}; expected v0 = {m['v0']}, "
                 f"g = v0 / {tau}")
    n = int(s["particles"])
    k = math.ceil(fraction * n - 1e-9)
    evac = s.get("evacuation_time")
    t_all = times[-1] if evac is not None else None
    if evac is not None and (len(times) != n or abs(t_all - float(evac)) > 1e-6):
        sys.exit(f"helbing_aggregate.py: {folder}: evacuation_time {evac} but exits.csv has {len(times)} "
                 f"exits, the last at {times[-1] if times else None}")
    status = s.get("status", "missing")
    if evac is not None:
        outcome = "evacuated"
    elif status in ("clogged", "unstable"):
        outcome = status
    else:
        outcome = "timeout"
    return {
        "v0": m["v0"], "v0_value": v0, "g": g, "seed": int(m["seed"]), "status": status,
        "outcome": outcome, "particles": n, "exits": len(times), "k": k,
        "Tk": times[k - 1] if len(times) >= k else None, "Tall": t_all,
        "last_exit": times[-1] if times else None,
        "sim_time": s.get("sim_time"), "wall_seconds": s.get("wall_seconds"), "dt": s.get("dt"),
        "version": s.get("version", ""), "scene_sha256": s.get("scene_sha256", ""),
    }


def summary(xs):
    """n, mean, sd, the 95 % t-interval (lo, hi), min, max of xs (None where undefined)."""
    n = len(xs)
    if n == 0:
        return {"n": 0, "mean": None, "sd": None, "lo": None, "hi": None, "min": None, "max": None}
    mean = sum(xs) / n
    sd = math.sqrt(sum((x - mean) ** 2 for x in xs) / (n - 1)) if n >= 2 else None
    half = stats.t.ppf(0.5 + LEVEL / 2, n - 1) * sd / math.sqrt(n) if n >= 2 else None
    return {"n": n, "mean": mean, "sd": sd, "lo": mean - half if half is not None else None,
            "hi": mean + half if half is not None else None, "min": min(xs), "max": max(xs)}


def write_csv(path, cols, rows):
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    with open(path + ".tmp", "w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(cols)
        for r in rows:
            w.writerow([fnum(r[c]) if isinstance(r[c], float) or r[c] is None else r[c] for c in cols])
    os.replace(path + ".tmp", path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--profile", required=True)
    ap.add_argument("--tau", type=float, required=True, help="s, the relaxation time: g = v0 / tau")
    ap.add_argument("--fraction", type=float, required=True, help="T_k: k = ceil(fraction N)")
    ap.add_argument("--means", required=True)
    ap.add_argument("--runs", required=True)
    ap.add_argument("summaries", nargs="+")
    a = ap.parse_args()

    runs = [read_run(p, a.tau, a.fraction) for p in a.summaries]
    run_cols = ["v0", "g", "seed", "status", "outcome", "particles", "exits", "k", "Tk", "Tall",
                "last_exit", "sim_time", "wall_seconds", "dt", "version", "scene_sha256"]
    write_csv(a.runs, run_cols, runs)

    commit = git_commit()
    groups = {}
    for r in runs:  # in the order of the inputs = the config's order of v0
        groups.setdefault(r["v0"], []).append(r)
    rows = []
    for v0, rs in groups.items():
        if len({r["k"] for r in rs}) != 1:
            sys.exit(f"helbing_aggregate.py: v0 = {v0}: runs with different particle counts")
        tk = summary([r["Tk"] for r in rs if r["Tk"] is not None])
        ta = summary([r["Tall"] for r in rs if r["Tall"] is not None])
        row = {"v0": v0, "g": rs[0]["g"], "tau": a.tau, "n_runs": len(rs),
               **{f"n_{o}": sum(r["outcome"] == o for r in rs)
                  for o in ("evacuated", "clogged", "unstable", "timeout")},
               "particles": rs[0]["particles"], "k": rs[0]["k"]}
        for name, st in (("Tk", tk), ("Tall", ta)):
            row[f"n_{name}"] = st["n"]
            for key in ("mean", "sd", "lo", "hi", "min", "max"):
                row[f"{name}_{key}"] = st[key]
        row.update({
            "wall_seconds": sum(float(r["wall_seconds"] or 0) for r in rs),
            "sim_time": sum(float(r["sim_time"] or 0) for r in rs) / len(rs),
            "dt": rs[0]["dt"], "profile": a.profile, "git_commit": commit,
            "sim_version": rs[0]["version"], "scene_sha256": " ".join(r["scene_sha256"] for r in rs),
        })
        rows.append(row)
    write_csv(a.means, list(rows[0]), rows)
    for r in rows:
        print(f"v0 = {r['v0']}: {r['n_runs']} runs, {r['n_evacuated']} evacuated, "
              f"T_k = {fnum(r['Tk_mean'])} s (n = {r['n_Tk']}), T_all = {fnum(r['Tall_mean'])} s "
              f"(n = {r['n_Tall']})")
    print(f"helbing: {len(runs)} runs, {len(rows)} points -> {a.means}")


if __name__ == "__main__":
    main()
