#!/usr/bin/env python3
"""How long a profile's simulations would take on this machine, estimated from a random sample of them.

Lists every job of the profile (`snakemake --dry-run --printshellcmds --forceall`), takes at random a
fraction of each rule's simulation jobs (those that run `exitflow run` or `exitflow-box2d run`; at
least --min of a rule, or all of a smaller one), runs them --jobs at a time into a temporary folder,
and prints per rule: its jobs, how many were sampled, the sampled jobs' mean and longest time, and the
estimated job time of the rule (mean x jobs) with its standard error (over the sample, with the
finite-population correction); then the sum and the wall time it implies on --cores cores (job time /
cores, as a profile that keeps every core busy: tools/profile_times.py shows 98-100 % for the quick
and full profiles). Not included: the build, and the rules that run no simulation (analyses, fits,
figures, the paper, the numerics programs); they are listed with their job counts.

Two simplifications, both printed with the table:
- a run that copies an identical run of an earlier experiment (simulate's `same` input) costs nothing;
- a run that takes its step from data/timestep_choice.json (numerics.timestep.mode: auto) runs at the
  engine's default step here, so where the study chooses a coarser step the estimate is an upper bound.

The sampled runs are the profile's own commands (scene, overrides, seed), with --out a temporary
folder and the log discarded. The build must exist (the binaries the commands name, e.g.
build/exitflow: `bash tools/regenerate.sh` or the workflow's build rule makes them).

    /usr/bin/python3 tools/estimate_profile.py full [--fraction 0.05] [--min 3] [--jobs 2] [--cores 2] [--seed 1]
"""
import argparse
import concurrent.futures
import math
import os
import random
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

RULE = re.compile(r"^(?:local)?rule (\w+):$")
STAMP = re.compile(r"^\[\w{3} \w{3} +\d+ \d\d:\d\d:\d\d \d{4}\]$")
# One simulation in a job's shell command: the binary, the scene and the arguments up to the log.
RUN = re.compile(r"(?P<bin>\S*exitflow(?:-box2d)?) run (?P<args>.*?)\s+>>?\s*\S+ 2>&1")
COPY = re.compile(r"^if \[ -n '([^']*)' \]")  # simulate's copy of an identical run (empty: none)


OUT = re.compile(r" --out data/(?:runs/)?([^/\s]+)/")


def study_of(rule, command):
    """One rule (simulate, simulate_long) runs every simulation: its jobs are told apart by the study
    their run directory names (data/runs/<study>/..., data/crosscheck/...): 'simulate fig2a'."""
    m = OUT.search(command) if rule in ("simulate", "simulate_long") else None
    return f"simulate {m.group(1)}" if m else rule


def parse_dry_run(text):
    """[(rule, command)] of every job in `snakemake -n -p` output; command is '' for a job without one."""
    jobs, rule, lines, in_cmd = [], None, [], False

    def close():
        if rule is not None:
            command = " ".join(l.strip() for l in lines).strip()
            jobs.append((study_of(rule, command), command))

    for raw in text.splitlines():
        line = raw.rstrip("\n")
        m = RULE.match(line)
        if m:
            close()
            rule, lines, in_cmd = m.group(1), [], False
            continue
        if rule is None:
            continue
        if STAMP.match(line) or line.startswith("Job stats:") or line.startswith("This was a dry-run"):
            close()
            rule, lines, in_cmd = None, [], False
            continue
        if not in_cmd:
            if line.strip() == "":
                in_cmd = True  # the properties end with a blank line; the command follows
            continue
        if line.strip():
            lines.append(line)
    close()
    return jobs


def simulation(command):
    """The command that reruns the job's simulation into a folder (its `--out` replaced by {out}), or
    None when the job runs none, or 'copy' when it copies an identical run."""
    m = COPY.match(command)
    if m and m.group(1):
        return "copy"
    runs = [r for r in RUN.finditer(command) if "--resume" not in r.group("args")]
    if not runs:
        return None
    r = runs[-1]
    words = shlex.split(r.group("args").replace("$ts", ""))
    out = []
    k = 0
    while k < len(words):
        if words[k] == "--out" and k + 1 < len(words):
            k += 2
            continue
        out.append(words[k])
        k += 1
    return [r.group("bin"), "run", *out, "--out", "{out}"]


def estimate(times, population):
    """(estimated sum over the population, its standard error) from the sampled times."""
    k = len(times)
    mean = sum(times) / k
    if k < 2:
        return population * mean, float("nan")
    var = sum((t - mean) ** 2 for t in times) / (k - 1)
    fpc = (population - k) / (population - 1) if population > 1 else 0.0
    return population * mean, population * math.sqrt(var / k * fpc)


def draw_sample(by_rule, fraction, least, seed):
    """[(rule, command)] drawn at random, a fraction of each rule's simulations (at least `least`, or
    all of a smaller rule), in a shuffled order. The same seed draws the same runs: each rule's commands
    are sorted first, because Snakemake's dry run lists its jobs in another order at every call."""
    rng = random.Random(seed)
    sample = []
    for rule in sorted(by_rule):
        sims = sorted(by_rule[rule])
        k = min(len(sims), max(least, math.ceil(fraction * len(sims))))
        sample += [(rule, s) for s in rng.sample(sims, k)]
    rng.shuffle(sample)  # long and short rules mixed over the workers
    return sample


def run_one(argv, workdir, index):
    out = os.path.join(workdir, f"job{index}")
    cmd = [a.replace("{out}", out) for a in argv]
    start = time.monotonic()
    res = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    seconds = time.monotonic() - start
    shutil.rmtree(out, ignore_errors=True)
    # exit 3: the run ended clogged, a result like any other (the rules accept it)
    if res.returncode not in (0, 3):
        raise RuntimeError(f"{' '.join(shlex.quote(c) for c in cmd)} failed ({res.returncode}): {res.stderr[-500:]}")
    return seconds


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("profile", help="quick | full | ci (config/PROFILE.yaml), or a path to a config file")
    ap.add_argument("--fraction", type=float, default=0.05, help="share of each rule's simulations sampled (0, 1]")
    ap.add_argument("--min", type=int, default=3, help="at least this many per rule (all of a smaller rule)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="sampled runs at a time")
    ap.add_argument("--cores", type=int, default=os.cpu_count() or 1, help="cores of the machine the wall time is for")
    ap.add_argument("--seed", type=int, default=1, help="seed of the sample: the same seed draws the same runs")
    ap.add_argument("--dry-run-file", help="read this `snakemake -n -p --forceall` output instead of running it")
    a = ap.parse_args(argv)
    if not 0 < a.fraction <= 1:
        ap.error(f"--fraction {a.fraction}: must lie in (0, 1]")
    if a.min < 1 or a.jobs < 1 or a.cores < 1:
        ap.error("--min, --jobs and --cores must be at least 1")
    config = a.profile if os.path.exists(a.profile) else f"config/{a.profile}.yaml"
    if a.dry_run_file:
        text = open(a.dry_run_file).read()
    else:
        if not os.path.exists(config):
            ap.error(f"{config}: no such config file (profiles: config/quick.yaml, config/full.yaml, config/ci.yaml)")
        text = subprocess.run(["snakemake", "--dry-run", "--printshellcmds", "--forceall", "--cores", "1",
                               "--configfile", config], capture_output=True, text=True, check=True).stdout
    jobs = parse_dry_run(text)
    if not jobs:
        sys.exit("estimate_profile: the dry run listed no jobs")
    by_rule, copies, other = {}, {}, {}
    for rule, command in jobs:
        sim = simulation(command)
        if sim == "copy":
            copies[rule] = copies.get(rule, 0) + 1
        elif sim is None:
            other[rule] = other.get(rule, 0) + 1
        else:
            by_rule.setdefault(rule, []).append(sim)
    for argv0 in {s[0] for sims in by_rule.values() for s in sims}:
        if not os.access(argv0, os.X_OK):
            sys.exit(f"estimate_profile: {argv0} is not built (bash tools/regenerate.sh builds it, or "
                     f"snakemake --cores 2 {argv0} --configfile {config})")
    sample = draw_sample(by_rule, a.fraction, a.min, a.seed)
    print(f"estimate_profile: {config}: {len(jobs)} jobs, {sum(map(len, by_rule.values()))} simulations; "
          f"running a sample of {len(sample)}, {a.jobs} at a time", file=sys.stderr)
    times = {}
    with tempfile.TemporaryDirectory(prefix="exitflow-estimate-") as work:
        with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
            futures = {pool.submit(run_one, s, work, n): rule for n, (rule, s) in enumerate(sample)}
            for done, f in enumerate(concurrent.futures.as_completed(futures), 1):
                times.setdefault(futures[f], []).append(f.result())
                if done % 10 == 0 or done == len(sample):
                    print(f"estimate_profile: {done}/{len(sample)} sampled runs done", file=sys.stderr)
    rows, total, var = [], 0.0, 0.0
    for rule in sorted(by_rule, key=lambda r: -estimate(times[r], len(by_rule[r]))[0]):
        est, se = estimate(times[rule], len(by_rule[rule]))
        total += est
        var += 0.0 if math.isnan(se) else se * se
        rows.append((rule, len(by_rule[rule]), len(times[rule]), sum(times[rule]) / len(times[rule]),
                     max(times[rule]), est, se))
    print(f"{'rule':<24} {'jobs':>5} {'sampled':>7} {'mean, s':>8} {'longest, s':>10} {'job time, s':>12} "
          f"{'+-':>6} {'share':>6}")
    for rule, n, k, mean, longest, est, se in rows:
        print(f"{rule:<24} {n:>5} {k:>7} {mean:>8.2f} {longest:>10.2f} {est:>12.0f} {se:>6.0f} "
              f"{100 * est / total:>5.1f}%")
    se_total = math.sqrt(var)
    print(f"simulations: {total:.0f} +- {se_total:.0f} s of job time; on {a.cores} cores about "
          f"{total / a.cores / 60:.1f} +- {se_total / a.cores / 60:.1f} min (job time / cores)")
    if copies:
        print("copies of identical runs, counted as 0 s: "
              + ", ".join(f"{r} {n}" for r, n in sorted(copies.items())))
    print("not included (no simulation; not timed): "
          + ", ".join(f"{r} {n}" for r, n in sorted(other.items(), key=lambda x: -x[1])))
    print("runs whose step comes from data/timestep_choice.json ran at the default step: an upper bound "
          "where the time-step study chooses a coarser one")


if __name__ == "__main__":
    main()
