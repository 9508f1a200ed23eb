"""Every simulation of the workflow, by its run directory: the table the one `simulate` rule reads.

A study adds its runs with `RUNS.add(directory, Run(...))` (directory: data/runs/<study>/... or
data/crosscheck/...); rule simulate (workflow/rules/simulate.smk) makes `<directory>/summary.json` of any
of them: it resumes a stopped run from its checkpoint, copies a run that an earlier one already
simulates (same program, scene keys with their overrides, seed and step source), and starts the costly
ones (stadia, polygons) first.
"""

import json
import math
import shlex
from dataclasses import dataclass, field

import yaml


def fmt(v):
    """The text of a value in a path or on the command line: 0.25 -> '0.25', 6.0 -> '6'."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isinf(v):
            return ".inf" if v > 0 else "-.inf"
        return "%.12g" % v
    if isinstance(v, (list, tuple)):
        return "[" + ",".join(fmt(x) for x in v) + "]"
    if isinstance(v, dict):  # a YAML flow mapping, e.g. an obstacle: {shape: disk,h: 1.5,radius: 0.4}
        return "{" + ",".join(f"{k}: {fmt(x)}" for k, x in v.items()) + "}"
    return str(v)


def set_args(sets):
    """The `--set key=value` arguments of an ordered dict of overrides, quoted for the shell."""
    return " ".join("--set " + shlex.quote(f"{k}={fmt(v)}") for k, v in sets.items())


def flat(d, prefix=""):
    """A scene's nested keys as a flat dict key.path -> value."""
    out = {}
    for k, v in d.items():
        if isinstance(v, dict):
            out.update(flat(v, f"{prefix}{k}."))
        else:
            out[f"{prefix}{k}"] = v
    return out


def norm(v):
    """Numbers as floats (6 and 6.0 are the same value), recursively; booleans and strings as they are."""
    if isinstance(v, bool) or isinstance(v, str) or v is None:
        return v
    if isinstance(v, (int, float)):
        return float(v)
    if isinstance(v, (list, tuple)):
        return [norm(x) for x in v]
    if isinstance(v, dict):
        return {k: norm(x) for k, x in v.items()}
    return v


_scenes = {}


def scene_keys(path):
    """The flat keys of a scene file (read once)."""
    if path not in _scenes:
        with open(path) as f:
            _scenes[path] = flat(yaml.safe_load(f) or {})
    return dict(_scenes[path])


@dataclass(frozen=True)
class Run:
    """One simulation: `program run SCENE --out DIR [--set k=v ...] [--seed S] ARGS --quiet`."""

    scene: str
    sets: dict = field(default_factory=dict)  # ordered overrides, later ones winning
    seed: object = None  # None: the scene's own seed
    program: str = "exitflow"  # exitflow | box2d (the cross-check's engine)
    args: str = ""  # the program's own options (box2d: its solver settings)
    unstable_is_result: bool = False  # exit code 3 (went unstable) ends the job well: its summary says so
    step: object = None  # (experiment, value) whose time step the time-step study chooses at run time

    def keys(self):
        """What the run simulates: the scene file's keys with the overrides applied."""
        k = scene_keys(self.scene)
        k.update(self.sets)
        return k

    def identity(self, step_source=None):
        """Equal identities are the same simulation. Keys are compared as written, not resolved against
        the engine's defaults: a key given in one run and left at its default in another keeps them apart,
        so a copy is never made of a different simulation."""
        return json.dumps([self.program, self.args, norm(self.keys()), self.seed, step_source], sort_keys=True)

    def shaped(self):
        """Whether it simulates stadia or polygons, which cost several times a disk run."""
        k = self.keys()
        return float(k.get("particles.aspect_ratio", 1.0)) != 1.0 or int(k.get("particles.sides", 0) or 0) >= 3

    def options(self):
        """The command line's options after the overrides: the seed and the program's own."""
        seed = f"--seed {self.seed}" if self.seed is not None else ""
        return f"{seed} {self.args}".strip()


class Runs(dict):
    """run directory -> Run, in the order the studies add them (the first of equal runs is simulated)."""

    def __init__(self):
        super().__init__()
        self._same = None
        self._step_source = lambda run: None

    @property
    def step_source(self):
        """run -> where its time step comes from (part of its identity); the workflow sets it from the
        time-step study (workflow/rules/simulate.smk)."""
        return self._step_source

    @step_source.setter
    def step_source(self, f):
        self._step_source = f
        self._same = None

    def add(self, directory, run):
        if self.get(directory, run) != run:
            raise ValueError(f"{directory}: two different runs use this directory:\n  {self[directory]}\n  {run}")
        self[directory] = run
        self._same = None

    def same(self, directory):
        """The directory of the first run that simulates what `directory` does; None when that is itself."""
        if self._same is None:
            first, self._same = {}, {}
            for d, r in self.items():
                self._same[d] = first.setdefault(r.identity(self.step_source(r)), d)
        d = self._same.get(directory)
        return None if d is None or d == directory else d

    def long_directories(self):
        return [d for d, r in self.items() if r.shaped()]


RUNS = Runs()
