#!/usr/bin/env python3
"""Contact-force statistics of the Table 1 runs, for Fig. 2d and claim C6.

    forces.py --published published.yaml --cdf-seed S --stats data/forces.csv
              --cdf data/forces_cdf.csv --bands data/forces_bands.csv RUN/summary.json ...

For every run and every force time K (forces_K.csv, particle_forces_K.csv next to summary.json):
  - the distribution of the contact-force magnitudes f between two particles (wall contacts are
    left out: the paper's Fig. 2d is of "contact forces between pedestrians");
  - the fraction of particles whose summed contact-force magnitude f_sum (walls included: the load
    a pedestrian feels) falls in each band of the paper (published.yaml force_categories);
  - how unequal the load is: the share of the total f_sum carried by the 10 % most loaded
    particles, and the Gini coefficient of f_sum (0 = all equal, 1 = one particle carries all);
  - the same share under a null of a smooth load (top10_share_null): f_sum replaced by its
    least-squares fit by a quadratic in the particle's position (x, y), so that a load that only
    grows with depth (hydrostatic, Janssen) or towards the exit is democratic by construction. A
    particle's position is the mean of its contact points (forces_K.csv has no positions);
    particles without contact carry 0 in both;
  - top10_share_relative: the share of the 10 % largest relative loads f_sum / smooth load (the
    smooth load floored at RELATIVE_FLOOR times the mean load, so that the free surface, where the
    fit goes to 0, does not divide by ~0), over the particles with contacts: how unequal the load
    is beyond what position alone explains. Claim C6 judges this one (claims.py).
stats: one row per (run, K). cdf: the empirical CDF of f (at most 200 points per curve) for the
runs of seed S. bands: per variant, the mean and standard deviation over times and seeds of the
fraction of particles in each band.
"""

import argparse
import csv
import glob
import math
import os
import re
import statistics
import sys

import numpy as np
import yaml

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # workflow/: the pipeline package
from pipeline.results import run_fields  # noqa: E402



def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def gini(values):
    v = sorted(values)
    n, total = len(v), sum(v)
    if n == 0 or total <= 0:
        return float("nan")
    cum = sum((i + 1) * x for i, x in enumerate(v))
    return (2 * cum) / (n * total) - (n + 1) / n


def top10_share(values):
    """Share of the sum carried by the 10 % largest values (at least one value)."""
    v = sorted(values, reverse=True)
    total = sum(v)
    return sum(v[: max(1, len(v) // 10)]) / total if v and total > 0 else float("nan")


def smooth_load(f, x, y):
    """f replaced by its least-squares fit by 1, x, y, x^2, xy, y^2 (clipped at 0): the load a
    particle would carry if the load depended on position only smoothly (a depth gradient, a bowl
    towards the exit). f, x, y: arrays of the particles with contacts."""
    f, x, y = (np.asarray(a, dtype=float) for a in (f, x, y))
    A = np.column_stack([np.ones_like(x), x, y, x * x, x * y, y * y])
    coef, *_ = np.linalg.lstsq(A, f, rcond=None)
    return np.clip(A @ coef, 0.0, None)


def positions_from_contacts(contacts):
    """id -> (x, y): the mean contact point of every particle with a contact."""
    acc = {}
    for c in contacts:
        cx, cy = float(c["cx"]), float(c["cy"])
        for pid in (int(c["i"]), int(c["j"])):
            if pid >= 0:
                a = acc.setdefault(pid, [0.0, 0.0, 0])
                a[0] += cx
                a[1] += cy
                a[2] += 1
    return {k: (a[0] / a[2], a[1] / a[2]) for k, a in acc.items()}


RELATIVE_FLOOR = 0.1  # the smooth load divides f_sum only where it exceeds 0.1 x the mean load


def null_top10_shares(f_by_id, pos):
    """(top10_share of the smooth-load null, top10_share of the relative loads f / smooth load)
    of the loads f_by_id (id -> f_sum), pos from positions_from_contacts."""
    ids = [i for i in f_by_id if i in pos]
    if len(ids) < 6:
        return float("nan"), float("nan")
    f = np.array([f_by_id[i] for i in ids])
    null = smooth_load(f, [pos[i][0] for i in ids], [pos[i][1] for i in ids])
    floor = RELATIVE_FLOOR * float(np.mean(f))
    relative = f / np.maximum(null, floor) if floor > 0 else f
    return top10_share(list(null) + [0.0] * (len(f_by_id) - len(ids))), top10_share(list(relative))


def fnum(x):
    return "" if x is None or (isinstance(x, float) and not math.isfinite(x)) else "%.8g" % x


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--published", required=True)
    ap.add_argument("--cdf-seed", type=int, default=1)
    ap.add_argument("--stats", required=True)
    ap.add_argument("--cdf", required=True)
    ap.add_argument("--bands", required=True)
    ap.add_argument("summaries", nargs="+")
    a = ap.parse_args()

    with open(a.published) as f:
        pub = yaml.safe_load(f)
    bands = [(name, float(lo), float(hi)) for name, (lo, hi) in pub["force_categories"].items()]

    stats_rows, cdf_rows = [], []
    per_variant = {}
    for summary in a.summaries:
        fields = run_fields(summary)  # data/runs/EXP/<param>~<variant>/<D|W>~<width>/seed~<s>/
        m = {"value": next(v for k, v in fields.items() if k not in ("D", "W", "seed")), "seed": fields["seed"]}
        run = os.path.dirname(summary)
        with open(os.path.join(run, "scene.yaml")) as f:
            scene = yaml.safe_load(f) or {}
        model = scene.get("model", "")
        aspect = (scene.get("particles") or {}).get("aspect_ratio", "")
        seed = int(m["seed"])
        files = sorted(glob.glob(os.path.join(run, "forces_*.csv")),
                       key=lambda p: int(re.search(r"forces_(\d+)\.csv$", p)[1]))
        files = [p for p in files if re.search(r"/forces_\d+\.csv$", p.replace(os.sep, "/"))]
        for path in files:
            k = int(re.search(r"forces_(\d+)\.csv$", path)[1])
            contacts = read_csv(path)
            particles = read_csv(os.path.join(run, f"particle_forces_{k}.csv"))
            t = float(contacts[0]["t"]) if contacts else (float(particles[0]["t"]) if particles else float("nan"))
            f_pair = sorted(float(c["f"]) for c in contacts if int(c["j"]) >= 0)
            f_sum = [float(p["f_sum"]) for p in particles]
            n = len(f_sum)
            row = {"variant": m["value"], "model": model, "aspect_ratio": aspect, "seed": seed,
                   "K": k, "t": t, "n_particles": n, "n_contacts": len(f_pair)}
            for name, lo, hi in bands:
                row["frac_" + name] = (sum(lo <= x < hi for x in f_sum) / n) if n else float("nan")
            row["top10_share"] = top10_share(f_sum)
            row["top10_share_null"], row["top10_share_relative"] = null_top10_shares(
                {int(p["id"]): float(p["f_sum"]) for p in particles}, positions_from_contacts(contacts))
            row["gini"] = gini(f_sum)
            row["f_mean"] = statistics.fmean(f_pair) if f_pair else float("nan")
            row["f_median"] = statistics.median(f_pair) if f_pair else float("nan")
            row["f_max"] = max(f_pair) if f_pair else float("nan")
            stats_rows.append(row)
            per_variant.setdefault(m["value"], []).append(row)
            if seed == a.cdf_seed and f_pair:
                npts = len(f_pair)
                step = max(1, npts // 200)
                idx = list(range(0, npts, step))
                if idx[-1] != npts - 1:
                    idx.append(npts - 1)
                for i in idx:
                    cdf_rows.append([m["value"], k, fnum(t), fnum(f_pair[i]), fnum((i + 1) / npts)])

    if not stats_rows:
        raise SystemExit("forces.py: no forces_K.csv in the runs: set measure.force_times for them")
    cols = list(stats_rows[0].keys())
    with open(a.stats, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(cols)
        for r in stats_rows:
            w.writerow([fnum(r[c]) if isinstance(r[c], float) else r[c] for c in cols])
    with open(a.cdf, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["variant", "K", "t", "f", "cdf"])
        w.writerows(cdf_rows)
    with open(a.bands, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["variant", "model", "aspect_ratio", "band", "label", "lo", "hi", "x_label",
                    "frac_mean", "frac_sd", "n"])
        for variant, rows in per_variant.items():
            for name, lo, hi in bands:
                fr = [r["frac_" + name] for r in rows if math.isfinite(r["frac_" + name])]
                x_label = (hi / math.sqrt(10) if lo <= 0 else lo * math.sqrt(10)
                           if not math.isfinite(hi) else math.sqrt(lo * hi))
                w.writerow([variant, rows[0]["model"], rows[0]["aspect_ratio"], name,
                            name.replace("_", " "), fnum(lo),
                            fnum(hi) if math.isfinite(hi) else "inf", fnum(x_label),
                            fnum(statistics.fmean(fr)) if fr else "",
                            fnum(statistics.stdev(fr)) if len(fr) >= 2 else "", len(fr)])
    print(f"{len(stats_rows)} force snapshots from {len(a.summaries)} runs")


if __name__ == "__main__":
    main()
