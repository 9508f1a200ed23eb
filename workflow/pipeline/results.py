"""Reading a run's results and writing the tables made of them: one run reader for every study.

    read_run_files(summary.json) -> (summary, resolved scene, exit times from the exit's opening, opening)
    get(scene, "a.b.c")           a key of a nested scene (None or a default when absent)
    write_csv(path, cols, rows)   rows (dicts) as CSV, numbers by fnum, written to a temporary file first
    git_commit()                  the work tree's commit, "-dirty" when it has changes (provenance)
"""

import csv
import json
import math
import os
import subprocess

import yaml


def git_commit():
    try:
        head = subprocess.run(
            ["git", "rev-parse", "--short=12", "HEAD"], capture_output=True, text=True, check=True
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no"],
            capture_output=True, text=True, check=True,
        ).stdout.strip()
        return head + ("-dirty" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def get(d, path, default=None):
    for k in path.split("."):
        if not isinstance(d, dict) or k not in d:
            return default
        d = d[k]
    return d


def fnum(x):
    """A number as the CSV files write it (10 significant digits), '' for none or not finite."""
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return ""
    return "%.10g" % x


def read_run_files(summary_path):
    """One run's summary.json, its resolved scene (scene.yaml beside it), its exit times (s, sorted) counted
    from the exit's opening, and that opening time (bunker.settle_time): what the evacuation and clogging
    studies read of a run."""
    folder = os.path.dirname(summary_path)
    with open(summary_path) as fh:
        s = json.load(fh)
    with open(os.path.join(folder, "scene.yaml")) as fh:
        scene = yaml.safe_load(fh) or {}
    opened = float(get(scene, "bunker.settle_time", 0.0))
    with open(os.path.join(folder, "exits.csv"), newline="") as fh:
        times = sorted(float(r["t"]) - opened for r in csv.DictReader(fh))
    return s, scene, times, opened


def write_csv(path, cols, rows):
    """Rows (dicts) as CSV with the columns `cols`: floats and None by fnum, anything else as it is."""
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    with open(path + ".tmp", "w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(cols)
        for r in rows:
            w.writerow([fnum(r[c]) if isinstance(r[c], float) or r[c] is None else r[c] for c in cols])
    os.replace(path + ".tmp", path)
