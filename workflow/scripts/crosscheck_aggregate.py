#!/usr/bin/env python3
"""Aggregate the two-engine disk-silo sweep of the Box2D cross-check (stdlib only).

    crosscheck_aggregate.py --means data/crosscheck/silo.csv --runs data/crosscheck/silo_runs.csv
        data/crosscheck/silo/engine~<exitflow|box2d>/D~<D/d>/seed~<s>/summary.json ...

runs:  one row per run; `value` is the engine (the group of exitflow-fit). `fit_status` is the run's
       status, except "not_common" for an ok run at an exit width where the other engine has no ok
       run: the exponents of both engines are then fitted on the same widths.
means: one row per (engine, D/d): Q_mean over the ok runs, Q_err = max(standard error across
       seeds, within-run error of the mean) as in workflow/scripts/aggregate.py, n_runs, n_ok,
       n_clogged, wall_seconds (sum) and steps (sum).
"""

import argparse
import json
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # workflow/: the pipeline package
from pipeline.results import write_csv  # noqa: E402

RUN_RE = re.compile(r"engine~(?P<engine>[a-z0-9]+)/D~(?P<width>[^/]+)/seed~(?P<seed>\d+)/summary\.json$")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--means", required=True)
    ap.add_argument("--runs", required=True)
    ap.add_argument("--d", type=float, required=True, help="disk diameter (m)")
    ap.add_argument("summaries", nargs="+")
    a = ap.parse_args()

    runs = []
    for path in a.summaries:
        m = RUN_RE.search(path.replace(os.sep, "/"))
        if not m:
            sys.exit(f"crosscheck_aggregate.py: {path} is not .../engine~E/D~W/seed~S/summary.json")
        with open(path) as f:
            s = json.load(f)
        x = float(m["width"])
        runs.append({
            "engine": m["engine"], "value": m["engine"], "D_over_d": x, "exit_width": x * a.d,
            "seed": int(m["seed"]), "status": s.get("status", "missing"),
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

    run_cols = ["engine", "value", "D_over_d", "exit_width", "seed", "status", "fit_status", "flow_rate",
                "flow_rate_stderr", "exits_in_window", "wall_seconds", "sim_time", "dt", "steps", "particles",
                "restitution", "scene_sha256", "version"]
    write_csv(a.runs, run_cols, runs)

    groups = {}
    for r in runs:
        groups.setdefault((r["engine"], r["D_over_d"]), []).append(r)
    rows = []
    for (engine, x), rs in groups.items():
        ok = [r for r in rs if r["status"] == "ok" and r["flow_rate"] is not None]
        n = len(ok)
        q = [float(r["flow_rate"]) for r in ok]
        mean = sum(q) / n if n else None
        se_seeds = math.sqrt(sum((v - mean) ** 2 for v in q) / (n - 1) / n) if n >= 2 else None
        se_within = math.sqrt(sum(float(r["flow_rate_stderr"] or 0) ** 2 for r in ok) / n / n) if n else None
        err = max(v for v in (se_seeds, se_within, 0.0) if v is not None) if n else None
        rows.append({
            "engine": engine, "value": engine, "D_over_d": x, "exit_width": x * a.d, "n_runs": len(rs),
            "n_ok": n, "n_clogged": sum(r["status"] == "clogged" for r in rs),
            "n_unstable": sum(r["status"] not in ("ok", "clogged") for r in rs),
            "common": int(x in common), "Q_mean": mean, "Q_err": err, "Q_stderr_seeds": se_seeds,
            "Q_stderr_within": se_within,
            "wall_seconds": sum(float(r["wall_seconds"] or 0) for r in rs),
            "steps": sum(int(r["steps"] or 0) for r in rs), "dt": rs[0]["dt"],
        })
    rows.sort(key=lambda r: (engines.index(r["engine"]), r["D_over_d"]))
    write_csv(a.means, list(rows[0].keys()), rows)
    print(f"crosscheck: {len(runs)} runs, {len(rows)} points, common widths {sorted(common)} -> {a.means}")


if __name__ == "__main__":
    main()
