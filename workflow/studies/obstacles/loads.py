"""Forces on people with and without a column before the door (issue 32, item 4), stdlib + scipy.

Runs (the `obstacles.loads:` block): every scene below with no obstacle and with the block's column, a disk
of diameter size x D whose centre stands h x D above the exit line and offset x D to the side (Helbing et
al. 2000 stand theirs off the door's axis), at the block's seeds; each writes its contact forces and a
snapshot at `snapshots` times (measure.force_times = measure.snapshot_times, engine time):
  - the obstacle study's pedestrian models named in `models` (those the profile keeps), at D/d =
    `D_over_d`: the model's sweep run and overrides, as design.points builds them; the times evenly
    spaced over the measurement window, t_i = settle + transient + window (i + 1/2) / snapshots;
  - Helbing's room (the `helbing:` block's scene and `set`, driving.v0 = v0 and g = v0 / tau, as
    studies.helbing.sets, then `helbing.set`) at every v0 of `helbing.v0`; D is its door; the times are `helbing.times`
    (s after the door opened, while the crowd still presses on it).
    data/runs/obstacles/loads/<model>/D~<D/d>/<none|column>/seed~<s>
    data/runs/obstacles/loads/helbing/v0~<v0>/<none|column>/seed~<s>

Per run and snapshot (particle_forces_K.csv joined to snapshot_K.csv by id): the share of the particles in
each force band of the paper's Fig. 2d (published.yaml force_categories) by f_sum, the summed contact-force
magnitude on a particle (walls and the column included: the load a person feels), and the largest f_sum at
the door, over the particles whose centre lies within `door` x D of the exit's centre. Per run: the bands'
shares averaged over its snapshots, the door's largest load over them (`door_max`), and for Helbing's room
T_k, the time of the ceil(fraction N)-th exit (the helbing block's fraction; None if fewer left).
Per point (scene, without or with the column): the seeds' means and standard errors; with the column, the
two-sided Welch p of each against the column-free point: door_max, the share at risk (f_sum at or above the
lower edge of the second band, "in danger") and T_k.
"""

import math
import os

import numpy as np

from pipeline.results import read_run_files
from pipeline.runs import Run, fmt
from pipeline.stats import welch_p
from pipeline.tex import read_csv
from pipeline import sweeps
from studies.helbing import sets as helbing_sets


def column(c, D):
    """The column of the block's `column` ({size, h, offset} in exit widths) for an exit of D metres."""
    return {"shape": "disk", "h": float(c["h"]) * D, "offset": float(c.get("offset", 0.0)) * D,
            "radius": float(c["size"]) * D / 2}


def window_times(keys, n):
    """n snapshot times spread evenly over a run's measurement window (engine time: the settle first;
    bunker.settle_time's default 3 s is the engine's, sim/include/exitflow/params.hpp)."""
    start = float(keys.get("bunker.settle_time", 3.0)) + float(keys.get("measure.transient", 0.0))
    window = float(keys["measure.window"])
    return [round(start + window * (i + 0.5) / n, 6) for i in range(n)]


def with_times(sets, times):
    return {**sets, "measure.force_times": list(times), "measure.snapshot_times": list(times)}


def points(config):
    """[{scene, label, D, column, seed, times, dir, run}] of every run: scene is a pedestrian model's name or
    'helbing', label its text in tables (the model, or Helbing and v0 in m/s), D the exit width in m."""
    block = config["obstacles"]
    L, out = block["loads"], []
    models = [m for m in L["models"] if m in block["models"]]
    for name in models:
        m = block["models"][name]
        exp, value, D = m["experiment"], str(m["value"]), L["D_over_d"]
        base = {**sweeps.overrides(config, exp, value, "D", fmt(D)), **(m.get("set") or {})}
        metres = float(D) * float(sweeps.experiment(config, exp)["d"])
        scene = sweeps.scene_of(config, exp, value)
        times = window_times(Run(scene, base).keys(), int(L["snapshots"]))
        for col in (False, True):
            sets = with_times(base, times)
            if col:
                sets["obstacles"] = [column(L["column"], metres)]
            for seed in sweeps.seeds(L):
                out.append({"scene": name, "label": name, "D": metres, "column": col,
                            "seed": seed, "times": times, "dir": f"data/runs/obstacles/loads/{name}/D~{fmt(D)}/"
                                                 f"{'column' if col else 'none'}/seed~{seed}",
                            "run": Run(scene, sets, seed, step=(exp, value))})
    if "helbing" in L and "helbing" in config:
        H, h = config["helbing"], L["helbing"]
        metres = float(Run(H["scene"]).keys()["bunker.exit_width"])
        for v0 in h["v0"]:
            for col in (False, True):
                sets = with_times({**helbing_sets(H, v0), **(h.get("set") or {})}, h["times"])
                if col:
                    sets["obstacles"] = [column(L["column"], metres)]
                for seed in sweeps.seeds(h):
                    out.append({"scene": "helbing", "label": f"Helbing v0 = {fmt(v0)}", "D": metres,
                                "column": col, "seed": seed, "v0": v0, "times": list(h["times"]),
                                "dir": f"data/runs/obstacles/loads/helbing/v0~{fmt(v0)}/"
                                       f"{'column' if col else 'none'}/seed~{seed}",
                                "run": Run(H["scene"], sets, seed, unstable_is_result=True)})
    return out


def snapshot_loads(folder, k, door_radius):
    """(f_sum of every particle, the door's f_sum values) at snapshot k of a run: particle_forces_k.csv
    joined to snapshot_k.csv by id; the door: centres within door_radius of the exit's centre (0, 0).
    None when the run wrote neither (it ended before that time: a room that emptied)."""
    forces, shapes = (os.path.join(folder, f"{name}_{k}.csv") for name in ("particle_forces", "snapshot"))
    if not os.path.exists(forces) and not os.path.exists(shapes):
        return None
    for p in (forces, shapes):
        if not os.path.exists(p):
            raise SystemExit(f"obstacles (loads): {p} is missing, its partner is not")
    where = {r["id"]: (float(r["x"]), float(r["y"])) for r in read_csv(shapes)}
    f = {r["id"]: float(r["f_sum"]) for r in read_csv(forces)}
    door = [v for i, v in f.items() if i in where and math.hypot(*where[i]) <= door_radius]
    return list(f.values()), door


def band_shares(values, bands):
    """The share of `values` in each band [lo, hi) of `bands` (name -> [lo, hi]), in the bands' order."""
    n = len(values)
    return {name: (sum(lo <= v < hi for v in values) / n if n else math.nan) for name, (lo, hi) in bands.items()}


def read(points, summaries, bands, door, fraction):
    """One row per run: its point's keys, the bands' shares (mean over its snapshots), door_max, T_k and
    the snapshots it reached (a snapshot after the run's end is left out; one before it must be there)."""
    rows = []
    for p, path in zip(points, summaries):
        folder = os.path.dirname(path)
        s, scene, times, _ = read_run_files(path)
        shares, door_max, at_door, n_snap = {b: [] for b in bands}, 0.0, 0, 0
        for k, t in enumerate(p["times"]):
            got = snapshot_loads(folder, k, door * p["D"])
            if got is None:
                if t <= float(s.get("sim_time") or 0) - 1e-9:
                    raise SystemExit(f"obstacles (loads): {folder}: no forces at t = {t} s, inside the run "
                                     f"(sim_time {s.get('sim_time')})")
                continue
            values, doors = got
            n_snap += 1
            for b, v in band_shares(values, bands).items():
                shares[b].append(v)
            door_max = max([door_max] + doors)
            at_door += len(doors)
        n = int(s.get("particles") or 0)
        kth = math.ceil(fraction * n - 1e-9) if n else 0
        row = {k: p.get(k) for k in ("scene", "label", "v0", "column", "seed")}
        row.update({f"share_{b}": float(np.nanmean(v)) if v else math.nan for b, v in shares.items()})
        row.update({"door_max": door_max if n_snap else math.nan, "snapshots": n_snap,
                    "at_door": at_door / n_snap if n_snap else math.nan,
                    "Tk": times[kth - 1] if p["scene"] == "helbing" and 0 < kth <= len(times) else None,
                    "status": s.get("status", "missing"), "wall_seconds": float(s.get("wall_seconds") or 0),
                    "dir": folder})
        rows.append(row)
    return rows


def _mean_se(xs):
    xs = [float(x) for x in xs if x is not None and math.isfinite(float(x))]
    if not xs:
        return math.nan, math.nan, 0
    se = float(np.std(xs, ddof=1)) / math.sqrt(len(xs)) if len(xs) >= 2 else math.nan
    return float(np.mean(xs)), se, len(xs)


def summarise(rows, bands):
    """One row per (scene, label, column): n, each quantity's mean and SE; with the column, the Welch p of
    door_max, the share at risk and T_k against the column-free point (two-sided)."""
    risky = list(bands)[1:]
    for r in rows:
        r["share_risk"] = sum(r[f"share_{b}"] for b in risky)
    keys = ["door_max", "share_risk", "Tk"] + [f"share_{b}" for b in bands]
    groups = {}
    for r in rows:
        groups.setdefault((r["label"], r["column"]), []).append(r)
    out = []
    for (label, col), rs in groups.items():
        row = {"scene": rs[0]["scene"], "label": label, "v0": rs[0]["v0"], "column": int(col), "n": len(rs)}
        for k in keys:
            row[k], row[k + "_se"], _ = _mean_se(r[k] for r in rs)
        out.append(row)
    for row in out:
        base = groups.get((row["label"], False))
        mine = groups[(row["label"], bool(row["column"]))]
        for k in ("door_max", "share_risk", "Tk"):
            a = [r[k] for r in mine if r[k] is not None]
            b = [r[k] for r in base if r[k] is not None]
            row["p_" + k] = welch_p(a, b, "two-sided") if row["column"] else math.nan
    return out


def wide(points):
    """One row per scene (data/obstacles_loads.csv, the figure's): scene, label, v0, then each quantity
    Q of summarise as Q_none, Q_none_se, Q_column, Q_column_se and, for door_max, share_risk and T_k, p_Q."""
    out = {}
    for p in points:
        row = out.setdefault(p["label"], {"scene": p["scene"], "label": p["label"], "v0": p["v0"]})
        arm = "column" if p["column"] else "none"
        row[f"n_{arm}"] = p["n"]
        for k, v in p.items():
            if k.endswith("_se") or k in ("scene", "label", "v0", "column", "n") or k.startswith("p_"):
                continue
            row[f"{k}_{arm}"], row[f"{k}_{arm}_se"] = v, p[k + "_se"]
            if p["column"] and "p_" + k in p:
                row["p_" + k] = p["p_" + k]
    return list(out.values())
