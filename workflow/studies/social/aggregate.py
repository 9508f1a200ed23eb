"""Aggregate the runs of the paper's model with and without social repulsion into two CSV files.

    run(a): a.summaries data/runs/social/<steady|evac>/a~A/mu~M/rep~R/<desire>/D~D/v0~V/seed~S/summary.json
    -> a.means (data/social.csv), a.runs (data/social_runs.csv)

Times are seconds after the exit opened (bunker.settle_time of the run's scene.yaml), from exits.csv.
    steady runs (re-injection):  Q = exits in the nominal window [transient, transient + window) / window.
             A run that clogged (no exit for measure.clog_time s) stopped early; it counts with no exit
             after it stopped, so a clog lowers Q instead of dropping out of the mean (that a clog
             would not have resolved itself is the assumption). For the other runs Q is summary.json's
             flow_rate. The block rates are the same count in measure.blocks equal blocks.
    evac runs (no re-injection): T_all, the time of the last exit when everyone left
             (summary.json's evacuation_time), and T_k, the time of the k-th exit, k = ceil(fraction N)
             (for runs with at least k exits), as for Helbing's room (workflow/studies/helbing.py).

runs:  one row per run.
means: one row per model (aspect, mu, rep, desire), D/d and v0 (config order):
    n_steady, n_steady_clogged, n_steady_unstable, Q_mean (over the stable steady runs),
    Q_stderr_seeds (s/sqrt(n)), Q_stderr_within (sqrt(mean(se_blocks^2)/n), se_blocks = sd/sqrt(blocks)),
    Q_err (the larger), n_evac, n_evacuated, n_clogged, n_unstable, n_timeout, k,
    n_Tk, Tk_mean, Tk_sd, Tk_lo, Tk_hi (95 % t-interval), the same for Tall, wall_seconds (all runs),
    and the provenance: profile, git_commit, sim_version, scene_sha256 of every run.
"""

import math
import os
import sys

import numpy as np

from pipeline.results import fnum, get, git_commit, read_run_files, run_fields, write_csv
from pipeline.stats import t_summary as summary

KEYS = ("aspect", "mu", "rep", "desire", "D", "v0")


def read_run(path, fraction):
    m = run_fields(path, plain=("kind", "desire"))
    m["aspect"] = m.get("a")
    if m["kind"] not in ("steady", "evac") or m["desire"] not in ("paper", "helbing") or None in map(m.get, KEYS):
        sys.exit(f"social: {path} is not a run path of workflow/studies/social/design.py")
    folder = os.path.dirname(path)
    s, scene, times, _ = read_run_files(path)
    status = s.get("status", "missing")
    n = int(s["particles"])
    row = {**{k: m[k] for k in KEYS}, "kind": m["kind"], "seed": m["seed"], "status": status,
           "particles": n, "exits": len(times), "v0_value": float(get(scene, "driving.v0")),
           "g": float(get(scene, "driving.g")), "Q": None, "Q_se_within": None, "blocks": "",
           "k": None, "Tk": None, "Tall": None, "outcome": status,
           "sim_time": s.get("sim_time"), "wall_seconds": s.get("wall_seconds"), "dt": s.get("dt"),
           "version": s.get("version", ""), "scene_sha256": s.get("scene_sha256", "")}
    if m["kind"] == "steady":
        t0 = float(get(scene, "measure.transient"))
        window = float(get(scene, "measure.window"))
        nb = int(get(scene, "measure.blocks"))
        counts, _ = np.histogram(times, bins=np.linspace(t0, t0 + window, nb + 1))
        rates = counts / (window / nb)
        if status != "unstable":
            row["Q"] = float(counts.sum()) / window
            row["Q_se_within"] = float(np.std(rates, ddof=1) / math.sqrt(nb)) if nb >= 2 else None
            q = s.get("flow_rate")
            if status == "ok" and q is not None and abs(q - row["Q"]) > 1.5 / window:
                print(f"warning: {folder}: Q from exits.csv {row['Q']} != flow_rate {q}")
        row["blocks"] = " ".join(fnum(float(r)) for r in rates)
    else:
        k = math.ceil(fraction * n - 1e-9)
        evac = s.get("evacuation_time")
        row["k"] = k
        row["Tk"] = times[k - 1] if len(times) >= k else None
        row["Tall"] = times[-1] if evac is not None and len(times) == n else None
        if evac is not None:
            row["outcome"] = "evacuated"
        elif status not in ("clogged", "unstable"):
            row["outcome"] = "timeout"
    return row


def run(a):
    """a: profile, fraction (T_k: k = ceil(fraction N)), means and runs (the two CSV paths), summaries."""

    runs = [read_run(p, a.fraction) for p in a.summaries]
    cols = ["kind", *KEYS, "seed", "status", "outcome", "particles", "exits", "v0_value", "g", "Q",
            "Q_se_within", "blocks", "k", "Tk", "Tall", "sim_time", "wall_seconds", "dt", "version",
            "scene_sha256"]
    write_csv(a.runs, cols, runs)

    commit = git_commit()
    groups = {}
    for r in runs:  # the inputs' order: the config's
        groups.setdefault(tuple(r[k] for k in KEYS), []).append(r)
    rows = []
    for key, rs in groups.items():
        st = [r for r in rs if r["kind"] == "steady"]
        ev = [r for r in rs if r["kind"] == "evac"]
        qs = [r["Q"] for r in st if r["Q"] is not None]
        within = [r["Q_se_within"] for r in st if r["Q_se_within"] is not None]
        q_mean = float(np.mean(qs)) if qs else None
        se_seeds = float(np.std(qs, ddof=1) / math.sqrt(len(qs))) if len(qs) >= 2 else None
        se_within = math.sqrt(sum(w * w for w in within) / len(within)) / math.sqrt(len(within)) if within else None
        errs = [e for e in (se_seeds, se_within) if e is not None]
        row = {**dict(zip(KEYS, key)), "g": rs[0]["g"], "n_steady": len(st),
               "n_steady_clogged": sum(r["status"] == "clogged" for r in st),
               "n_steady_unstable": sum(r["status"] == "unstable" for r in st),
               "Q_mean": q_mean, "Q_stderr_seeds": se_seeds, "Q_stderr_within": se_within,
               "Q_err": max(errs) if errs else None, "n_evac": len(ev),
               **{f"n_{o}": sum(r["outcome"] == o for r in ev)
                  for o in ("evacuated", "clogged", "unstable", "timeout")},
               "particles_evac": ev[0]["particles"] if ev else None, "k": ev[0]["k"] if ev else None}
        for name in ("Tk", "Tall"):
            sm = summary([r[name] for r in ev if r[name] is not None])
            row[f"n_{name}"] = sm["n"]
            for s_key in ("mean", "sd", "lo", "hi"):
                row[f"{name}_{s_key}"] = sm[s_key]
        row.update({"wall_seconds": sum(float(r["wall_seconds"] or 0) for r in rs), "profile": a.profile,
                    "git_commit": commit, "sim_version": rs[0]["version"],
                    "scene_sha256": " ".join(r["scene_sha256"] for r in rs)})
        rows.append(row)
    write_csv(a.means, list(rows[0]), rows)
    for r in rows:
        print(" ".join(f"{k}={r[k]}" for k in KEYS), f"Q = {fnum(r['Q_mean'])} +- {fnum(r['Q_err'])}",
              f"T_k = {fnum(r['Tk_mean'])} (n = {r['n_Tk']}), clogged {r['n_clogged']}/{r['n_evac']}")
    print(f"social: {len(runs)} runs, {len(rows)} points, "
          f"{sum(float(r['wall_seconds'] or 0) for r in runs):.1f} s of simulator time -> {a.means}")

