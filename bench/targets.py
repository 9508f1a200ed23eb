#!/usr/bin/env python3
"""Issue 29's performance targets, measured side by side in one run on one machine, each the best of
--repeat rounds, with its margin (measured over target, oriented so that >= 1 means met).

    /usr/bin/python3 bench/targets.py [--build build] [--repeat 3] [--lammps] [--quick-min M] [--full-min M]
                                      [--out FILE.md]

Rows (the target, then how it is measured here):
    600-disk silo >= 5x LAMMPS     bench/lammps/compare.py --seeds 1-2: its wall-time ratio (with --lammps and
                                   Debian's lmp; the Q test is compare.py's)
    stadia <= 2x disks             exitflow-bench silo_stadia_2 over silo_disks, CPU ns per particle-step
    polygons <= 8x disks           `exitflow run` of scenes/granular_silo_squares.yaml over scenes/granular_silo.yaml
                                   with the same short window, summary.json's particle-steps per second
    10^6 disks <= 1.3x 10^3        exitflow-bench wide_silo_1e6 over wide_silo_1e3, CPU ns per particle-step
    2 threads >= 1.8x at 10^5      exitflow-bench wide_silo_1e5 at --threads 2 over --threads 1, wall throughput
    quick profile <= 8 min         --quick-min, the README command's snakemake minutes from a fresh clone (not
    full profile <= 30 min         --full-min   run here: a profile takes minutes to hours)
Rounds interleave the cases, so that a machine that slows down slows every case alike; the best of the rounds
is kept per case. A shared machine still makes a ratio noisy: run it on an idle one, and compare the CPU
columns. Prints a Markdown table (and writes it to --out).
"""

import argparse
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def bench(build, case, threads, tmp, quick=False):
    """(CPU ns per particle-step, wall particle-steps per second) of one exitflow-bench case."""
    out = os.path.join(tmp, f"{case}.{threads}.csv")
    if os.path.exists(out):
        os.remove(out)
    subprocess.run([os.path.join(build, "exitflow-bench"), "--only", case, "--threads", str(threads), "--csv", out]
                   + (["--quick"] if quick else []), check=True, stdout=subprocess.DEVNULL, cwd=ROOT)
    with open(out) as fh:
        row = next(r for r in csv.DictReader(fh) if r["case"] == case)
    return float(row["ns_per_pstep_cpu"]), float(row["psteps_per_s_wall"])


def run_scene(build, scene, tmp, sets):
    """summary.json's particle-steps per second of one short `exitflow run`."""
    d = tempfile.mkdtemp(dir=tmp)
    cmd = [os.path.join(build, "exitflow"), "run", os.path.join(ROOT, scene), "--out", d, "--seed", "1"]
    for k, v in sets.items():
        cmd += ["--set", f"{k}={v}"]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(d, "summary.json")) as fh:
        return float(json.load(fh)["particle_steps_per_second"])


def lammps_ratio(build):
    """compare.py's wall ratio (LAMMPS time over exitflow's), or None without lmp."""
    if not shutil.which("lmp"):
        return None
    p = subprocess.run([sys.executable, os.path.join(ROOT, "bench", "lammps", "compare.py"), "--exitflow",
                        os.path.join(build, "exitflow"), "--seeds", "1-2"], check=True, capture_output=True, text=True)
    for line in p.stdout.splitlines():
        if line.startswith("ratio"):
            return float(line.split()[1])
    return None


def rows(best, lam, quick_min, full_min, big):
    """[(target, measured text, margin or None)]: margin >= 1 when the target is met."""
    out = []
    if lam is not None:
        out.append(("600-disk silo >= 5x LAMMPS (wall)", f"{lam:.2f}x", lam / 5))
    else:
        out.append(("600-disk silo >= 5x LAMMPS (wall)", "not run (--lammps, needs lmp)", None))
    r = best["silo_stadia_2"][0] / best["silo_disks"][0]
    out.append(("stadia <= 2x the disks' cost per particle-step", f"{r:.2f}x", 2 / r))
    r = best["poly_disks"] / best["poly_squares"]
    out.append(("regular polygons <= 8x the disks' cost", f"{r:.2f}x", 8 / r))
    r = best[big][0] / best["wide_silo_1e3"][0]
    out.append((f"10^6 disks <= 1.3x 10^3 per particle-step{'' if big.endswith('6') else ' (--quick: 10^5)'}",
                f"{r:.2f}x ({best[big][0]:.1f} against {best['wide_silo_1e3'][0]:.1f} ns)", 1.3 / r))
    r = best["threads2"] / best["threads1"]
    out.append(("2 threads >= 1.8x at 10^5", f"{r:.2f}x", r / 1.8))
    for name, m, target in (("quick", quick_min, 8), ("full", full_min, 30)):
        out.append((f"{name} profile <= {target} min from a fresh clone", f"{m:g} min" if m else "not given",
                    target / m if m else None))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--repeat", type=int, default=3, help="rounds; the best of them is kept per case")
    ap.add_argument("--lammps", action="store_true", help="also run bench/lammps/compare.py (needs Debian's lmp)")
    ap.add_argument("--quick-min", type=float, help="the quick profile's measured minutes (fresh clone)")
    ap.add_argument("--full-min", type=float, help="the full profile's measured minutes (fresh clone)")
    ap.add_argument("--window", type=float, default=2.0, help="s, the polygon and disk runs' measurement window")
    ap.add_argument("--out", help="also write the table here (Markdown)")
    ap.add_argument("--quick", action="store_true", help="exitflow-bench --quick (fewer steps; 10^5 for 10^6): a trial")
    a = ap.parse_args()
    short = {"measure.transient": 1.0, "measure.window": a.window}
    best, big = {}, "wide_silo_1e5" if a.quick else "wide_silo_1e6"
    keep = lambda k, v, better: best.__setitem__(k, v if k not in best or better(v, best[k]) else best[k])  # noqa: E731
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(a.repeat):
            for case in ("silo_disks", "silo_stadia_2", "wide_silo_1e3", big):
                keep(case, bench(a.build, case, 1, tmp, a.quick), lambda x, y: x[0] < y[0])
            keep("threads1", bench(a.build, "wide_silo_1e5", 1, tmp, a.quick)[1], lambda x, y: x > y)
            keep("threads2", bench(a.build, "wide_silo_1e5", 2, tmp, a.quick)[1], lambda x, y: x > y)
            keep("poly_disks", run_scene(a.build, "scenes/granular_silo.yaml", tmp, short), lambda x, y: x > y)
            keep("poly_squares", run_scene(a.build, "scenes/granular_silo_squares.yaml", tmp, short), lambda x, y: x > y)
            print(f"round {i + 1} of {a.repeat} done", file=sys.stderr)
        lam = lammps_ratio(a.build) if a.lammps else None
    table = ["| target | measured | margin | met |", "|---|---|---|---|"]
    for target, text, margin in rows(best, lam, a.quick_min, a.full_min, big):
        table.append(f"| {target} | {text} | " + (f"{margin:.2f} | {'yes' if margin >= 1 else 'no'} |"
                                                  if margin is not None else "-- | -- |"))
    commit = subprocess.run(["git", "describe", "--always", "--dirty"], cwd=ROOT, capture_output=True, text=True).stdout.strip()
    text = "\n".join([f"Targets at {commit}, best of {a.repeat} interleaved rounds (margin >= 1: met):", ""] + table) + "\n"
    print(text)
    if a.out:
        with open(a.out + ".tmp", "w") as fh:
            fh.write(text)
        os.replace(a.out + ".tmp", a.out)


if __name__ == "__main__":
    main()
