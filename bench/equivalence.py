#!/usr/bin/env python3
"""The equivalence test of a bit-changing engine commit (issue 29, "the rule for changing bits"): the previous and
the new engine run the same scenes and seeds, and Q must be equivalent within +-margin by TOST (two one-sided
Welch tests, pipeline.stats.tost), and the new build's closed-form tests must pass at their present tolerances.

    /usr/bin/python3 bench/equivalence.py --old OLD/build/exitflow --new build/exitflow \\
        [--seeds 20] [--max-seeds N] [--first-seed 1] [--margin 0.01] [--alpha 0.05] [--jobs 2]
        [--out docs/equivalence/NAME.md] [--raw NAME.csv] [--label TEXT]

Scenes (SCENES below): the 600-disk silo, the aspect-2 pedestrian room and the rounded-square polygon silo,
each with its windows (the polygon silo's shortened: its narrow phase is slow). Each (scene, seed) runs once per
engine in a scratch directory; Q is summary.json's flow_rate. A run the engine stops as unstable (exit code 3, e.g.
at measure.max_overlap) has no Q: each engine's count of them is in the table, and the counts must not differ
(Fisher's exact test at alpha); any other failure stops the test at once. A scene whose exits.csv is the same file in both
engines for every seed is "identical" (its trajectories did not change: it passes without a test). Otherwise,
with --max-seeds above --seeds, the first --seeds are a pilot: a scene it leaves undecided gets the seeds that
bring the interval's half-width to 0.8 of the margin at the pilot's scatter (at most --max-seeds), and is judged
on all of them (the table gives both counts). --first-seed starts the seeds elsewhere: a test repeated after an
undecided one is then judged on a fresh sample, sized beforehand, not on the old seeds plus more (which would
let one stop when the interval happens to fit). --raw writes every run's Q, wall time and exits.csv hash. The table (Markdown, for docs/performance.md)
gives per scene: the seeds, both means +- SE, the relative difference with its 90 % interval (TOST's), p of
equivalence, the verdict, and each engine's mean wall time (its speed, on this machine, as the runs interleave).
The closed forms: the new build's unit_tests with the collision, restitution, incline, conservation, driving,
Helbing- and Hertz-law suites (--unit-tests; default: beside --new, tests/unit_tests). Exit status 0 when every
scene is equivalent and the closed forms pass, 1 otherwise.
"""

import argparse
import concurrent.futures as cf
import hashlib
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "workflow"))
from pipeline.claims.precision import tost_halfwidth  # noqa: E402
from pipeline.stats import tost  # noqa: E402

SCENES = {  # name -> (scene file, overrides)
    "disk silo (600)": ("scenes/granular_silo.yaml", {}),
    "pedestrian room (aspect 2)": ("scenes/pedestrian_room_aspect2.yaml", {"measure.transient": 5.0, "measure.window": 20.0}),
    "polygon silo (squares)": ("scenes/granular_silo_squares.yaml", {"measure.transient": 3.0, "measure.window": 8.0,
                                                                      "measure.blocks": 4}),
}
CLOSED_FORMS = "Collision.*:Restitution.*:DampingMass.*:Incline.*:Conservation.*:Driving.*:HelbingLaw.*:HertzMindlin.*"


UNSTABLE = 3  # exitflow's exit code for a run it stopped as unstable (measure.max_overlap and the like)


def run(engine, scene, sets, seed, scratch):
    """(Q, wall seconds, sha256 of exits.csv, stable) of one run. A run the engine stops as unstable is a result
    (Q = nan, stable False): counted per engine, not averaged; any other failure stops the test."""
    out = tempfile.mkdtemp(dir=scratch)
    cmd = [engine, "run", os.path.join(ROOT, scene), "--out", out, "--seed", str(seed), "--quiet"]
    for k, v in sets.items():
        cmd += ["--set", f"{k}={v}"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode not in (0, UNSTABLE):
        raise RuntimeError(f"equivalence: {' '.join(cmd)} failed ({r.returncode}): {r.stderr.strip()[-400:]}")
    with open(os.path.join(out, "summary.json")) as fh:
        s = json.load(fh)
    with open(os.path.join(out, "exits.csv"), "rb") as fh:
        exits = hashlib.sha256(fh.read()).hexdigest()
    stable = r.returncode == 0
    return (float(s["flow_rate"]) if stable else math.nan), float(s.get("wall_seconds") or math.nan), exits, stable


def compare(old, new, margin, alpha):
    """One scene's row: means, SEs, the relative difference and its (1 - 2 alpha) interval, TOST's p."""
    a, b = np.asarray(new), np.asarray(old)
    a, b = a[np.isfinite(a)], b[np.isfinite(b)]  # the stable runs (run())
    m = 0.5 * (a.mean() + b.mean())
    p_eq, p_diff = tost(a, b, margin * m)
    va, vb = a.var(ddof=1) / len(a), b.var(ddof=1) / len(b)
    hw = tost_halfwidth(a, b, alpha)   # TOST's (1 - 2 alpha) interval, over the mean m
    d = a.mean() - b.mean()
    return {"n": len(a), "old": b.mean(), "old_se": math.sqrt(vb), "new": a.mean(), "new_se": math.sqrt(va),
            "rel": d / m, "lo": d / m - hw, "hi": d / m + hw, "p_eq": p_eq, "p_diff": p_diff,
            "equivalent": bool(p_eq < alpha) or (va + vb == 0 and d == 0), "hw": hw}


def seeds_needed(n, hw, margin, cap):
    """The seeds a side that bring TOST's half-width hw (at n seeds) to 0.8 of the margin, within [n, cap]."""
    if not math.isfinite(hw) or hw <= 0:
        return n
    return max(n, min(cap, math.ceil(n * (hw / (0.8 * margin)) ** 2)))


def instability_differs(unstable, n, alpha):
    """Whether the engines' counts of unstable runs ({engine: count} of n runs each) differ: Fisher's exact test,
    two-sided, at alpha. (scipy, as pipeline.stats.)"""
    from scipy.stats import fisher_exact
    table = [[unstable["old"], n - unstable["old"]], [unstable["new"], n - unstable["new"]]]
    return unstable["old"] != unstable["new"] and fisher_exact(table)[1] < alpha


def verdict(r):
    if r["identical"]:
        return "identical"
    if r["instability_differs"]:
        return "NOT equivalent (unstable runs)"
    return "equivalent" if r["equivalent"] else "NOT shown equivalent"


def passes(r):
    return r["identical"] or (r["equivalent"] and not r["instability_differs"])


def closed_forms(unit_tests):
    r = subprocess.run([unit_tests, f"--gtest_filter={CLOSED_FORMS}", "--gtest_brief=1"], cwd=ROOT,
                       capture_output=True, text=True)
    tail = [line for line in r.stdout.splitlines() if "PASSED" in line or "FAILED" in line]
    return r.returncode == 0, (tail[-1] if tail else r.stdout.strip()[-200:])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--old", required=True, help="the previous engine's exitflow binary")
    ap.add_argument("--new", required=True, help="the new engine's exitflow binary")
    ap.add_argument("--seeds", type=int, default=20, help="seeds a scene (the pilot, with --max-seeds)")
    ap.add_argument("--max-seeds", type=int, default=None, help="extend an undecided scene up to this many seeds")
    ap.add_argument("--first-seed", type=int, default=1, help="the first seed (a fresh sample for a repeated test)")
    ap.add_argument("--margin", type=float, default=0.01, help="relative equivalence margin of Q")
    ap.add_argument("--alpha", type=float, default=0.05)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--scenes", default=",".join(SCENES), help="comma-separated names of SCENES")
    ap.add_argument("--set", action="append", default=[], help="key=value for every run (e.g. a shorter window)")
    ap.add_argument("--unit-tests", default=None, help="the new build's unit_tests (default: beside --new)")
    ap.add_argument("--out", default=None, help="write the Markdown table here too")
    ap.add_argument("--raw", default=None, help="write every run (scene, seed, engine, Q, wall, exits hash) as CSV")
    ap.add_argument("--label", default="", help="what is compared (commits), for the table's heading")
    a = ap.parse_args()
    if a.seeds < 2:
        raise SystemExit("equivalence: --seeds must be at least 2 (a Welch test needs two values a side)")
    extra = dict(kv.split("=", 1) for kv in a.set)
    names = [n for n in a.scenes.split(",") if n]
    for n in names:
        if n not in SCENES:
            raise SystemExit(f"equivalence: --scenes: unknown scene {n!r}; one of {', '.join(SCENES)}")
    rows = {}
    # Every run is appended to the raw CSV's .tmp as it finishes (a stopped test keeps what ran, under a name
    # no reader takes for a result); the whole file is renamed at the end.
    raw = open(a.raw + ".tmp", "w") if a.raw else None
    if raw:
        raw.write("scene,seed,engine,flow_rate,wall_seconds,exits_sha256,stable\n")
    pool = cf.ThreadPoolExecutor(a.jobs)
    with tempfile.TemporaryDirectory() as scratch:
        for name in names:
            scene, sets = SCENES[name]
            sets = {**sets, **extra}
            res, n, pilot = {}, a.seeds, a.seeds
            while True:
                seeds = range(a.first_seed, a.first_seed + n)
                jobs = {pool.submit(run, path, scene, sets, s, scratch): (eng, s)
                        for s in seeds if ("old", s) not in res
                        for eng, path in (("old", a.old), ("new", a.new))}
                for f in cf.as_completed(jobs):
                    try:
                        res[jobs[f]] = f.result()
                    except RuntimeError as e:  # stop now: the queued runs are cancelled, not run first
                        pool.shutdown(wait=True, cancel_futures=True)
                        raise SystemExit(str(e))
                    if raw:
                        eng, s = jobs[f]
                        q, w, h, ok = res[jobs[f]]
                        raw.write(f"{name},{s},{eng},{q!r},{w!r},{h},{int(ok)}\n")
                        raw.flush()
                q = {e: [res[(e, s)][0] for s in seeds] for e in ("old", "new")}
                r = compare(q["old"], q["new"], a.margin, a.alpha)
                r["identical"] = all(res[("old", s)][2] == res[("new", s)][2] and res[("old", s)][3] == res[("new", s)][3]
                                     for s in seeds)
                r["unstable"] = {e: sum(not res[(e, s)][3] for s in seeds) for e in ("old", "new")}
                r["instability_differs"] = instability_differs(r["unstable"], n, a.alpha)
                more = seeds_needed(n, r["hw"], a.margin, a.max_seeds or n)
                if passes(r) or more == n:
                    break
                print(f"{name}: {n} seeds leave it undecided (half-width {100 * r['hw']:.2f} %): running {more}",
                      file=sys.stderr)
                n = more
            w = {e: float(np.mean([res[(e, s)][1] for s in seeds])) for e in ("old", "new")}
            rows[name] = {**r, "seeds": n, "pilot": pilot, "wall_old": w["old"], "wall_new": w["new"]}
    pool.shutdown()
    unit = a.unit_tests or os.path.join(os.path.dirname(os.path.abspath(a.new)), "tests", "unit_tests")
    ok_cf, cf_text = closed_forms(unit) if os.path.exists(unit) else (False, f"{unit} not found")
    sized = (f"{a.seeds} seeds a scene" + (f" from seed {a.first_seed}" if a.first_seed != 1 else "")
             + (f", up to {a.max_seeds} where undecided" if a.max_seeds else ""))
    lines = [f"Equivalence of Q {a.label} (bench/equivalence.py, {sized}, margin +-{100 * a.margin:g} %, "
             f"TOST at alpha = {a.alpha:g})", "",
             "| scene | seeds | unstable old / new | Q old (1/s) | Q new (1/s) | new/old - 1 [90 % interval] | p (equivalent) "
             "| verdict | wall old / new (s) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for name, r in rows.items():
        seeds = f"{r['seeds']}" + (f" ({r['pilot']} pilot)" if r["seeds"] > r["pilot"] else "")
        lines.append(f"| {name} | {seeds} | {r['unstable']['old']} / {r['unstable']['new']} | "
                     f"{r['old']:.4g} +- {r['old_se']:.2g} | {r['new']:.4g} +- {r['new_se']:.2g} | "
                     f"{100 * r['rel']:+.2f} % [{100 * r['lo']:+.2f}, {100 * r['hi']:+.2f}] | {r['p_eq']:.2g} | "
                     f"{verdict(r)} | {r['wall_old']:.3g} / {r['wall_new']:.3g} |")
    lines += ["", "Q over each engine's stable runs (a run the engine stopped as unstable has no Q); their counts must "
              "not differ (Fisher's exact test at alpha).", "",
              f"Closed forms ({CLOSED_FORMS}): {'pass' if ok_cf else 'FAIL'} ({cf_text})"]
    text = "\n".join(lines) + "\n"
    print(text)
    if raw:
        raw.close()
        os.replace(a.raw + ".tmp", a.raw)
    if a.out:
        os.makedirs(os.path.dirname(a.out) or ".", exist_ok=True)
        with open(a.out + ".tmp", "w") as fh:
            fh.write(text)
        os.replace(a.out + ".tmp", a.out)
    sys.exit(0 if ok_cf and all(passes(r) for r in rows.values()) else 1)


if __name__ == "__main__":
    main()
