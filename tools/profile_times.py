#!/usr/bin/env python3
"""Where a profile's time went: reads Snakemake's log of one run of the workflow (what
`tools/regenerate.sh PROFILE` writes to logs/regenerate-PROFILE.log) and prints, per rule, the jobs,
their summed and longest wall time, and their share; then the run's wall time, the cores, how much of
cores x wall the jobs kept busy, and how long the end of the run had fewer jobs running than cores.
Busy core time and the tail count a job's threads (its `threads:` line; 1 when there is none): the
two-thread build keeps both cores busy.

    /usr/bin/python3 tools/profile_times.py logs/regenerate-full.log [--markdown] [--top N]

A job's time is from the log line that starts it to the one that finishes it (one-second
resolution). Only finished jobs count; a log of a run that was stopped gives what ran until then,
and the jobs still running are listed.

A profile run in segments (stopped, then resumed by the same command: `--rerun-incomplete` reruns the
jobs the stop interrupted, and `simulate` resumes them from their checkpoints) is given as its logs in
order: the walls, job times and core-seconds add up, the tail is the last segment's, and the jobs a stop
interrupted are counted (their time until the stop is in their segment's wall, not in the job times).

    /usr/bin/python3 tools/profile_times.py logs/full-1.log logs/full-2.log
"""
import argparse
import datetime
import re
import sys

STAMP = re.compile(r"^\[(\w{3} \w{3} +\d+ \d\d:\d\d:\d\d \d{4})\]$")
RULE = re.compile(r"^(?:local)?rule (\w+):$")
JOBID = re.compile(r"^\s+jobid: (\d+)$")
FINISHED = re.compile(r"^Finished job (\d+)\.$")
CORES = re.compile(r"^Provided cores: (\d+)")
THREADS = re.compile(r"^\s+threads: (\d+)$")
# One rule (simulate, simulate_long) runs every simulation: its jobs are told apart by their study
STUDY = re.compile(r"^\s+wildcards: run=(?:runs/)?([^/,]+)/")


def parse(lines):
    """(jobs, cores): jobs maps jobid -> {"rule", "start", "end", "threads"} (end None while running)."""
    jobs, cores = {}, None
    stamp, rule, last = None, None, None
    for raw in lines:
        line = raw.rstrip("\n")
        m = STAMP.match(line)
        if m:
            stamp = datetime.datetime.strptime(" ".join(m.group(1).split()), "%a %b %d %H:%M:%S %Y")
            rule, last = None, None
            continue
        m = CORES.match(line)
        if m:
            cores = int(m.group(1))
            continue
        m = RULE.match(line)
        if m:
            rule = m.group(1)
            continue
        m = JOBID.match(line)
        if m and rule is not None and stamp is not None:
            last = int(m.group(1))
            jobs[last] = {"rule": rule, "start": stamp, "end": None, "threads": 1}
            rule = None
            continue
        m = STUDY.match(line)
        if m and last is not None and jobs[last]["rule"] in ("simulate", "simulate_long"):
            jobs[last]["rule"] = f"simulate {m.group(1)}"
            continue
        m = THREADS.match(line)
        if m and last is not None:
            jobs[last]["threads"] = int(m.group(1))
            continue
        m = FINISHED.match(line)
        if m and stamp is not None and int(m.group(1)) in jobs:
            jobs[int(m.group(1))]["end"] = stamp
    return jobs, cores


def summarise(jobs, cores):
    done = [j for j in jobs.values() if j["end"] is not None]
    if not done:
        raise ValueError("no finished job in the log")
    t0 = min(j["start"] for j in jobs.values())
    t1 = max(j["end"] for j in done)
    wall = (t1 - t0).total_seconds()
    per_rule = {}
    for j in done:
        s = (j["end"] - j["start"]).total_seconds()
        r = per_rule.setdefault(j["rule"], {"jobs": 0, "seconds": 0.0, "longest": 0.0})
        r["jobs"] += 1
        r["seconds"] += s
        r["longest"] = max(r["longest"], s)
    busy = sum(r["seconds"] for r in per_rule.values())
    core_seconds = sum((j["end"] - j["start"]).total_seconds() * j["threads"] for j in done)
    # The tail: from the moment the running jobs' threads fell below the cores for the last time to
    # the end.
    tail = None
    if cores:
        events = sorted([(j["start"], j["threads"]) for j in done] + [(j["end"], -j["threads"]) for j in done])
        running, fell = 0, t0
        for t, d in events:
            was = running
            running += d
            if was >= cores > running:
                fell = t
        tail = (t1 - fell).total_seconds()
    running = sorted(j["rule"] for j in jobs.values() if j["end"] is None)
    return {"wall": wall, "cores": cores, "busy": busy, "core_seconds": core_seconds, "per_rule": per_rule, "tail": tail,
            "running": running, "finished": len(done)}


def combine(parts):
    """One summary of a run in segments (summarise's of each log, in order): see the module's text."""
    if len(parts) == 1:
        return parts[0]
    per_rule = {}
    for part in parts:
        for name, r in part["per_rule"].items():
            t = per_rule.setdefault(name, {"jobs": 0, "seconds": 0.0, "longest": 0.0})
            t["jobs"] += r["jobs"]
            t["seconds"] += r["seconds"]
            t["longest"] = max(t["longest"], r["longest"])
    cores = {p["cores"] for p in parts}
    if len(cores) != 1:
        raise ValueError(f"the segments ran on different cores: {sorted(cores, key=str)}")
    return {"wall": sum(p["wall"] for p in parts), "cores": parts[0]["cores"], "busy": sum(p["busy"] for p in parts),
            "core_seconds": sum(p["core_seconds"] for p in parts), "per_rule": per_rule, "tail": parts[-1]["tail"],
            "running": parts[-1]["running"], "finished": sum(p["finished"] for p in parts),
            "segments": [p["wall"] for p in parts], "interrupted": sum(len(p["running"]) for p in parts[:-1])}


def report(s, markdown=False, top=None):
    rows = sorted(s["per_rule"].items(), key=lambda kv: -kv[1]["seconds"])
    if top is not None and len(rows) > top:
        rest = rows[top:]
        rows = rows[:top] + [(f"({len(rest)} other rules)", {"jobs": sum(r["jobs"] for _, r in rest),
                                                             "seconds": sum(r["seconds"] for _, r in rest),
                                                             "longest": max(r["longest"] for _, r in rest)})]
    out = []
    if markdown:
        out.append("| rule | jobs | job time, s | share | longest job, s |")
        out.append("|---|---|---|---|---|")
        for name, r in rows:
            out.append(f"| {name} | {r['jobs']} | {r['seconds']:.0f} | {100 * r['seconds'] / s['busy']:.1f} % "
                       f"| {r['longest']:.0f} |")
    else:
        out.append(f"{'rule':<24}{'jobs':>6}{'job time, s':>13}{'share':>8}{'longest, s':>12}")
        for name, r in rows:
            out.append(f"{name:<24}{r['jobs']:>6}{r['seconds']:>13.0f}{100 * r['seconds'] / s['busy']:>7.1f}%"
                       f"{r['longest']:>12.0f}")
    out.append("")
    span = "each segment's first start to last finish, summed" if s.get("segments") else "first start to last finish"
    out.append(f"finished jobs: {s['finished']}; wall time ({span}): {s['wall']:.0f} s "
               f"({s['wall'] / 60:.1f} min); job time summed: {s['busy']:.0f} s")
    if s.get("segments"):
        out.append(f"segments: {len(s['segments'])}, walls {', '.join(f'{w:.0f}' for w in s['segments'])} s; "
                   f"jobs interrupted by a stop (rerun in the next segment): {s['interrupted']}")
    if s["cores"]:
        use = s["core_seconds"] / (s["cores"] * s["wall"]) if s["wall"] > 0 else float("nan")
        out.append(f"cores: {s['cores']}; busy: {100 * use:.0f} % of cores x wall (jobs x their threads); "
                   f"fewer threads running than cores for the last {s['tail']:.0f} s")
    if s["running"]:
        out.append(f"still running when the log ends: {len(s['running'])} ({', '.join(sorted(set(s['running'])))})")
    return "\n".join(out)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("log", nargs="+", help="Snakemake's log, e.g. logs/regenerate-full.log; several: the segments "
                   "of one run, in order")
    p.add_argument("--markdown", action="store_true", help="the per-rule table as Markdown")
    p.add_argument("--top", type=int, default=None, help="the N rules of most job time, the others in one row")
    a = p.parse_args(argv)
    parts = []
    for log in a.log:
        try:
            with open(log, encoding="utf-8", errors="replace") as f:
                parts.append(summarise(*parse(f)))
        except (OSError, ValueError) as e:
            sys.exit(f"profile_times.py: {log}: {e}")
    try:
        print(report(combine(parts), a.markdown, a.top))
    except ValueError as e:
        sys.exit(f"profile_times.py: {' '.join(a.log)}: {e}")


if __name__ == "__main__":
    main()
