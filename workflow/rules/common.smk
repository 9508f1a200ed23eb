# Shared definitions: the sweep expansion, the Python that runs the scripts, the target lists.
import glob
import os
import re
import shlex
import sys

import yaml

# workflow/scripts/, found from this file (workflow/rules/common.smk), not from the Snakefile.
sys.path.insert(0, os.path.normpath(os.path.join(workflow.current_basedir, "..", "scripts")))
from pipeline import sweeps  # noqa: E402  (workflow/pipeline/sweeps.py)
from pipeline.runs import RUNS, Run  # noqa: E402  (the run table that simulate.smk reads: workflow/pipeline/runs.py)
from pipeline import deps  # noqa: E402

# The scripts run with the interpreter that runs Snakemake: it has PyYAML (a Snakemake dependency).
PYTHON = sys.executable
SCRIPTS = "workflow/scripts"


def lib_of(name):
    """The workflow's files that workflow/scripts/<name>.py imports (workflow/pipeline/deps.py): an input of
    every rule that runs it, so that an edit of any of them reruns the rule (tests/python/test_deps.py)."""
    return deps.imports(f"{SCRIPTS}/{name}.py")
EXPERIMENTS = sweeps.experiment_names(config)
FITTED = [e for e in EXPERIMENTS if sweeps.fitted(config, e)]
TABLE1 = config["table1"]["experiment"]
PUBLISHED = config["published"]


wildcard_constraints:
    exp="[A-Za-z][A-Za-z0-9_]*",
    param="[A-Za-z][A-Za-z0-9_]*",
    value="[A-Za-z0-9][A-Za-z0-9._-]*",
    wkind="D|W",
    width="[0-9][0-9.e+-]*",
    seed="[0-9]+",


# The sweeps' runs, first in the run table: of two equal runs, the first in the config's order is simulated.
for _e in EXPERIMENTS:
    for _d, _r in sweeps.runs(config, _e):
        RUNS.add(_d, _r)


def figure_name(exp):
    name = sweeps.experiment(config, exp).get("figure", "sweep")
    return exp if name == "sweep" else name


ALL_DATA = [
    *expand("data/{exp}.csv", exp=EXPERIMENTS),
    *expand("data/{exp}_fit.json", exp=FITTED),
    "data/claims.json",
    "data/forces.csv",
]
ALL_FIGURES = expand(
    "figures/out/{fig}.{ext}",
    fig=[*[figure_name(e) for e in FITTED], "fig1", "fig2d"],
    ext=["pdf", "png"],
)

# Build (workflow/rules/build.smk): one CMake tree; where its CMakeLists.txt files put each binary.
BUILD = config["build"]["dir"]
_BIN = pipeline.config.binaries(config)
EXITFLOW, EXITFLOW_FIT, EXITFLOW_BOX2D = _BIN["exitflow"], _BIN["fit"], _BIN["box2d"]
NUMERICS_COLLISIONS, NUMERICS_STABILITY = _BIN["collisions"], _BIN["stability"]
PROGRAMS = {"exitflow": EXITFLOW, "box2d": EXITFLOW_BOX2D}  # a Run's `program` (workflow/pipeline/runs.py)


# The run table's side of rule simulate (workflow/rules/simulate.smk).
import timestep_plan  # noqa: E402  (workflow/scripts/timestep_plan.py)

RUNS.step_source = lambda r: timestep_plan.step_source_of(config, r.step)


def run_of(w):
    try:
        return RUNS[f"data/{w.run}"]
    except KeyError:
        raise ValueError(f"data/{w.run}: not a run of this config (workflow/pipeline/runs.py, RUNS)") from None


def same_summary(w):
    d = RUNS.same(f"data/{w.run}")
    return [f"{d}/summary.json"] if d else []


def timestep_inputs(w):
    r = run_of(w)
    return timestep_plan.choice_inputs(config, *r.step) if r.step else []


def cmake_generator(build):
    """The shell words that pick CMake's generator for the tree `build`: Ninja for a new tree where it
    is installed, else nothing (CMake's default; a tree that exists keeps the generator it was made
    with). Ninja compiles a target's sources while the libraries it links are still being built, which
    the Makefiles do not: a fresh build of the workflow's binaries took 34 s instead of 50 on 2 cores
    with the same CPU time (docs/performance.md, round two, part eight)."""
    return f"$([ -f {build}/CMakeCache.txt ] || ! command -v ninja >/dev/null || echo '-G Ninja')"


def sources(*dirs):
    """The files the build is made from: the top-level CMakeLists.txt and every file in dirs, except
    those in a tests/ folder (tests are built, but no binary of the workflow is made from them)."""
    files = ["CMakeLists.txt"]
    for d in dirs:
        files.extend(
            p
            for p in glob.glob(os.path.join(d, "**", "*"), recursive=True)
            if os.path.isfile(p)
            and not p.endswith("~")
            and "tests" not in os.path.normpath(p).split(os.sep)
        )
    return sorted(files)


# Figures (workflow/rules/figures.smk).


# Q vs D/d figures: figure name -> experiment (fig2a, fig2b, fig2c from the config; an experiment
# with `figure: sweep` gets figures/out/<experiment>.* drawn by figures/sweep.gp).
QVSD = {figure_name(e): e for e in FITTED}
T1 = sweeps.experiment(config, TABLE1)


def qvsd_script(fig):
    name = sweeps.experiment(config, QVSD[fig]).get("figure", "sweep")
    return f"figures/{name}.gp"


def gp_args(**kw):
    """-e 'a="..."; b="..."' for gnuplot, every value a string."""
    body = "; ".join('{}="{}"'.format(k, str(v).replace('"', "'")) for k, v in kw.items())
    return f"-e {shlex.quote(body)}"


def qvsd_args(w, input, output):
    exp = sweeps.experiment(config, QVSD[w.fig])
    n_seeds = len(sweeps.seeds(exp))
    return gp_args(
        datafile=input.data,
        curvefile=input.curves,
        series=" ".join(sweeps.param_values(exp)),
        label=exp.get("label", exp["param"]),
        plottitle="{} [{} profile, {} seed{} per point]".format(
            exp.get("title", QVSD[w.fig]), config["profile"], n_seeds, "s" if n_seeds > 1 else ""
        ),
        pdf=output.pdf,
        png=output.png,
    )



