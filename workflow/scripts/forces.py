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
    particles, and the Gini coefficient of f_sum (0 = all equal, 1 = one particle carries all).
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

import yaml

RUN_RE = re.compile(r"/(?P<param>[^/~]+)~(?P<value>[^/]+)/[DW]~[^/]+/seed~(?P<seed>\d+)/summary\.json$")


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
        m = RUN_RE.search(summary.replace(os.sep, "/"))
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
            top = sorted(f_sum, reverse=True)[: max(1, n // 10)] if n else []
            total = sum(f_sum)
            row["top10_share"] = sum(top) / total if total > 0 else float("nan")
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
