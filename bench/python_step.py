#!/usr/bin/env python3
"""The cost of stepping from Python (issue 33: at most 5 % over the CLI on the 600-disk silo).

    python3 bench/python_step.py [--build build] [--t-end 20] [--repeat 9] [--chunk 1000]

Runs, in turn and --repeat times each (interleaved, as the CPU may be shared), each in a fresh process:
  cli        build/exitflow run scenes/granular_silo.yaml --set integration.t_end=T
  World.step exitflow.World(...) stepped to the same step in chunks of --chunk steps
  run()      exitflow.run(...) (the CLI's run loop, from Python)
and reports the time of the steps alone, by the wall clock (the CLI's and run()'s summary.json
wall_seconds; World.step: its loop's) and in CPU seconds, which a shared CPU disturbs less (the CLI:
its process's CPU time less that of the same command taking one step, the scene's construction and
files; World.step: its loop's; run(): the call's less that of a one-step run()). Prints a Markdown
table (minimum and median of each, and the overheads against the CLI's) and the start of a Python
process with its imports. Every run must give the CLI's exits, bit for bit (checked).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCENE = str(ROOT / "scenes" / "granular_silo.yaml")

PYTHON_CASE = r"""
import json, math, sys, time
import exitflow
scene, t_end, chunk, how, out = sys.argv[1], float(sys.argv[2]), int(sys.argv[3]), sys.argv[4], sys.argv[5]
sets = {"integration.t_end": t_end}
if how == "step":
    w = exitflow.World(scene, set=sets)
    last = math.ceil(t_end / w.dt - 1e-9)  # the run loop's last step
    t0, c0 = time.perf_counter(), time.process_time()
    while w.steps < last:
        w.step(min(chunk, last - w.steps))
    wall, cpu, exits = time.perf_counter() - t0, time.process_time() - c0, w.exits
else:
    c0 = time.process_time()
    exitflow.run(scene, out=out, set={"integration.t_end": 1e-9})  # one step: construction and files
    c1 = time.process_time()
    r = exitflow.run(scene, out=out, set=sets)
    wall, cpu, exits = r.summary["wall_seconds"], time.process_time() - c1 - (c1 - c0), r.exits
print(json.dumps({"wall": wall, "cpu": cpu, "exits": [[float(e["t"]).hex(), int(e["id"]), float(e["x"]).hex()] for e in exits]}))
"""


def read_exits(path):
    rows = Path(path).read_text().splitlines()[1:]
    return [[float(t).hex(), int(i), float(x).hex()] for t, i, x in (r.split(",") for r in rows)]


def child(cmd, env=None):
    """Runs cmd; returns its stdout, wall seconds and CPU seconds (user + system)."""
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, env=env, text=True)
    out = p.stdout.read()
    _, status, usage = os.wait4(p.pid, 0)
    if status != 0:
        sys.exit(f"{cmd[0]} failed ({status})")
    return out, time.perf_counter() - t0, usage.ru_utime + usage.ru_stime


def one(case, args, work):
    """(stepping wall s, stepping CPU s, process wall s, exits) of one run of `case`."""
    out = os.path.join(work, case)
    if case == "cli":
        run = [os.path.join(args.build, "exitflow"), "run", SCENE, "--out", out, "--quiet", "--set"]
        _, _, cpu_one_step = child(run + ["integration.t_end=1e-9"])
        _, process, cpu = child(run + [f"integration.t_end={args.t_end}"])
        with open(os.path.join(out, "summary.json")) as f:
            wall = json.load(f)["wall_seconds"]
        return wall, cpu - cpu_one_step, process, read_exits(os.path.join(out, "exits.csv"))
    env = dict(os.environ, PYTHONPATH=str(Path(args.build).resolve() / "python"))
    how = "step" if case == "World.step" else "run"
    stdout, process, _ = child([sys.executable, "-c", PYTHON_CASE, SCENE, str(args.t_end), str(args.chunk), how, out], env)
    r = json.loads(stdout)
    return r["wall"], r["cpu"], process, r["exits"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build")
    ap.add_argument("--t-end", type=float, default=20.0, help="s of simulated time (20 s: 61 828 steps)")
    ap.add_argument("--repeat", type=int, default=9)
    ap.add_argument("--chunk", type=int, default=1000, help="steps per World.step call")
    args = ap.parse_args()
    cases = ["cli", "World.step", "run()"]
    times = {c: ([], [], []) for c in cases}
    with tempfile.TemporaryDirectory() as work:
        reference = None
        for _ in range(args.repeat):
            for c in cases:
                *measured, exits = one(c, args, work)
                if reference is None:
                    reference = exits
                if exits != reference:
                    sys.exit(f"{c}: its exits are not the CLI's")
                for k, v in enumerate(measured):
                    times[c][k].append(v)
    print(f"600-disk silo (scenes/granular_silo.yaml), integration.t_end = {args.t_end} s, {len(reference)} exits "
          f"(the same bits in every run), {args.repeat} runs each, interleaved; World.step in chunks of {args.chunk}\n")
    print("| case | stepping wall s, min | median | overhead (min; median) | stepping CPU s, min | median | overhead (min; median) |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    base = [(min(v), statistics.median(v)) for v in times["cli"]]
    for c in cases:
        row = [c]
        for k in (0, 1):
            lo, med = min(times[c][k]), statistics.median(times[c][k])
            row += [f"{lo:.3f}", f"{med:.3f}",
                    "" if c == "cli" else f"{100 * (lo / base[k][0] - 1):+.1f} %; {100 * (med / base[k][1] - 1):+.1f} %"]
        print("| " + " | ".join(row) + " |")
    start = statistics.median(times["World.step"][2]) - statistics.median(times["World.step"][0]) - (
        statistics.median(times["cli"][2]) - statistics.median(times["cli"][0]))
    print(f"\nA Python process's start, imports and scene (once per process): {start:.2f} s more than the CLI's "
          "(medians of the process wall time less the stepping)")


if __name__ == "__main__":
    main()
