"""Reading a run's results and writing the tables made of them: one run reader for every study.

    run_fields(summary.json)     -> the run's coordinates from its path: {key: value text} of every
                                    key~value folder (and of plain folders named by `plain`), the seed as an
                                    int (the run-path codec's reading side; the studies make the paths,
                                    workflow/pipeline/runs.py)
    read_run(summary.json)       -> (its fields, summary, resolved scene or {} where the engine wrote none)
    read_run_files(summary.json) -> (summary, resolved scene, exit times from the exit's opening, opening)
    get(scene, "a.b.c")           a key of a nested scene (None or a default when absent)
    write_csv(path, cols, rows)   rows (dicts) as CSV, numbers by fnum, written to a temporary file first
    git_commit()                  the work tree's commit, "-dirty" when it has changes (provenance)
"""

import csv
import json
import math
import os
import re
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


RUN_PATH = re.compile(r"/seed~(\d+)/summary\.json$")


def run_fields(summary_path, plain=()):
    """{key: value text} of every key~value folder of a run's path, the seed as an int; `plain` names the
    folders without a '~' below data/runs/<study>/, in order (the social study's <steady|evac> and
    <paper|helbing>)."""
    path = summary_path.replace(os.sep, "/")
    m = RUN_PATH.search(path)
    if not m:
        raise SystemExit(f"{summary_path}: not a run's summary, .../seed~S/summary.json")
    parts = path.split("/")[:-2]
    fields = dict(part.split("~", 1) for part in parts if "~" in part)
    fields["seed"] = int(m[1])
    if plain:
        below = parts[parts.index("runs") + 2:] if "runs" in parts else parts
        bare = [p for p in below if "~" not in p]
        if len(bare) != len(plain):
            raise SystemExit(f"{summary_path}: expected the plain folders {', '.join(plain)} below data/runs/<study>/")
        fields.update(zip(plain, bare))
    return fields


def read_run(summary_path):
    with open(summary_path) as fh:
        s = json.load(fh)
    scene_path = os.path.join(os.path.dirname(summary_path), "scene.yaml")
    scene = {}
    if os.path.exists(scene_path):
        with open(scene_path) as fh:
            scene = yaml.safe_load(fh) or {}
    return run_fields(summary_path), s, scene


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
