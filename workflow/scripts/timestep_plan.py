"""Which flow-rate experiments take their time step from the time-step study, and what that study runs
(used by the rules and by timestep_choice.py; stdlib + PyYAML).

The config's `numerics.timestep` block (config/schema.yaml) names the study's scenes (`models`) and
which model stands for which experiment (`experiments`: an experiment -> a model name, or its values
-> model names). An experiment, or one value of it, is *auto* (its runs read their steps per t_c from
data/timestep_choice.json) when
  - `numerics.timestep.mode` is `auto`,
  - `numerics.timestep.experiments` maps it (or that value) to a model, and
  - neither its scene file nor its overrides set `integration.steps_per_tc` or `integration.dt`
    (an explicit step is an opt-out).
Every other run keeps the engine's default (params.hpp). The study runs each model at the narrowest and
widest exit width (in metres) of the auto experiments it stands for (for an experiment of one width,
that width), at the candidates, the reference and the coarse steps of `extrapolate.ladder`:
data/runs/numerics/timestep/<model>/W~<width>/spt~<steps>/seed~<seed>/.
"""


from pipeline import sweeps
from pipeline.runs import Run, scene_keys  # noqa: E402  (workflow/pipeline, on the path from sweeps)

EXPLICIT_STEP = ("integration.steps_per_tc", "integration.dt")


def block(config):
    return config["numerics"]["timestep"]


def resolved(config, exp, value, kind, width):
    """The scene keys of one run of an experiment: its scene file's keys with its overrides applied."""
    keys = scene_keys(sweeps.scene_of(config, exp, value))
    keys.update(sweeps.overrides(config, exp, value, kind, width))
    return keys


def model_of(config, exp, value):
    """The study model that stands for one value of an experiment, or None (not mapped)."""
    m = (block(config).get("experiments") or {}).get(exp)
    if isinstance(m, dict):
        m = m.get(value)
    return m


def explicit_step(config, exp, value):
    """True when the runs of this value set their own time step (scene file or overrides)."""
    e = sweeps.experiment(config, exp)
    return any(k in resolved(config, exp, value, kind, w) for kind, w in sweeps.widths(e) for k in EXPLICIT_STEP)


def is_auto(config, exp, value):
    """Do the runs of this value of the experiment read their steps per t_c from the choice?"""
    b = block(config)
    return b.get("mode", "auto") == "auto" and model_of(config, exp, value) is not None \
        and not explicit_step(config, exp, value)


def width_m(exp, kind, width):
    """An exit width in metres."""
    return float(width) * float(exp["d"]) if kind == "D" else float(width)


def mapped_values(config):
    """(experiment, value, model) of every value mapped to a model (auto or not: the choice is
    reported for all of them, and used for the auto ones)."""
    out = []
    for name in sweeps.experiment_names(config):
        for v in sweeps.param_values(sweeps.experiment(config, name)):
            m = model_of(config, name, v)
            if m is not None:
                out.append((name, v, m))
    return out


def check_config(config):
    """Errors of the block that the schema cannot see: unknown experiments, values and models."""
    b = block(config)
    models = b["models"]
    for name, m in (b.get("experiments") or {}).items():
        where = f"numerics.timestep.experiments.{name}"
        if name not in config["experiments"]:
            raise ValueError(f"{where}: {name!r} is not an experiment of this config "
                             f"(allowed: {sweeps.experiment_names(config)})")
        vals = sweeps.param_values(sweeps.experiment(config, name))
        pairs = m.items() if isinstance(m, dict) else [(v, m) for v in vals]
        for v, mod in pairs:
            if v not in vals:
                raise ValueError(f"{where}.{v}: not a value of {name} (allowed: {vals})")
            if mod not in models:
                raise ValueError(f"{where}: model {mod!r} is not in numerics.timestep.models "
                                 f"(allowed: {sorted(models)})")
    steps = [float(s) for s in b["steps_per_tc"]]
    if float(b["default"]) not in steps:
        raise ValueError(f"numerics.timestep.default = {b['default']}: must be one of "
                         f"numerics.timestep.steps_per_tc {b['steps_per_tc']}")
    ex = b.get("extrapolate") or {}
    if any(s >= float(b["default"]) for s in ladder(b)):
        raise ValueError(f"numerics.timestep.extrapolate.ladder = {ex['ladder']}: its steps must be coarser "
                         f"(smaller) than the default {b['default']}")
    if b.get("reference") is None:
        if not ex:
            raise ValueError("numerics.timestep.reference: required unless numerics.timestep.extrapolate is "
                             "given (without a reference only the fit can measure a bias)")
    elif float(b["reference"]) <= max(steps):
        raise ValueError(f"numerics.timestep.reference = {b['reference']}: must be finer (larger) than "
                         f"every steps_per_tc {b['steps_per_tc']}")


def study_widths(config):
    """model -> sorted exit widths (m, as path texts) at which the study runs it: the narrowest and
    widest exit of every experiment value mapped to it."""
    out = {}
    for name, v, m in mapped_values(config):
        e = sweeps.experiment(config, name)
        ws = [width_m(e, kind, w) for kind, w in sweeps.widths(e)]
        out.setdefault(m, set()).update({round(min(ws), 9), round(max(ws), 9)})
    return {m: [sweeps.fmt(w) for w in sorted(ws)] for m, ws in out.items()}


def ladder(block_):
    """The extrapolation's coarse steps per t_c (floats; none without `extrapolate`)."""
    return [float(s) for s in (block_.get("extrapolate") or {}).get("ladder") or []]


def study_steps(config):
    """The steps the study runs: the candidates, the reference and the extrapolation's coarse ladder."""
    b = block(config)
    ref = {b["reference"]} if b.get("reference") is not None else set()
    return [sweeps.fmt(s) for s in sorted(set(b["steps_per_tc"]) | ref | set(ladder(b)))]


def study_seeds(config, spt=None):
    """The seeds of the study at one step: `seeds`, or the ladder's `seeds` where larger (a ladder
    step's runs are short)."""
    b = block(config)
    n = int(b["seeds"])
    if spt is not None and float(spt) in ladder(b):
        n = max(n, int(b["extrapolate"]["seeds"]))
    return list(range(1, n + 1))


def study_runs(config):
    """Every summary.json of the study."""
    return [d + "/summary.json" for d, _ in runs(config) if "/timestep/" in d]


def runs(config):
    """(run directory, Run) of the study (every model at its exit widths, steps and seeds) and of the
    floor (the dense extreme scenes at every candidate step, with the extreme cases' measurement). An
    unstable run is a result: it fails the equivalence test at its step."""
    b, e = block(config), config["numerics"]["extreme"]
    out = [(f"data/runs/numerics/timestep/{m}/W~{w}/spt~{s}/seed~{seed}",
            Run(b["models"][m]["scene"], study_sets(config, m, w, s), seed, unstable_is_result=True))
           for m, ws in study_widths(config).items() for w in ws
           for s in study_steps(config) for seed in study_seeds(config, s)]
    out += [(f"data/runs/numerics/floor/{c}/spt~{sweeps.fmt(s)}",
             Run(f"scenes/numerics/{c}.yaml", {"integration.steps_per_tc": s, "measure.transient": e["transient"],
                                               "measure.window": e["window"]}, unstable_is_result=True))
            for c in b["floor"]["cases"] for s in sorted(b["steps_per_tc"])]
    return out


def study_sets(config, model, width, spt):
    """The --set overrides of one study run: the model's `set`, then its exit width, the study's
    measurement and the step."""
    b = block(config)
    sets = dict(b["models"][model].get("set") or {})
    sets.update({"bunker.exit_width": float(width), "measure.transient": b["transient"],
                 "measure.window": b["window"], "measure.blocks": b["blocks"],
                 "integration.steps_per_tc": float(spt)})
    return sets


def floor_runs(config):
    return [d + "/summary.json" for d, _ in runs(config) if "/floor/" in d]


def experiment_plan(config):
    """What timestep_choice.py needs to know of each mapped experiment value: its model, whether it is
    auto, whether its result is a fitted exponent, and per exit width (m) its seeds and simulated
    times (s)."""
    plan = []
    for name, v, m in mapped_values(config):
        e = sweeps.experiment(config, name)
        runs = []
        for kind, w in sweeps.widths(e):
            keys = resolved(config, name, v, kind, w)
            runs.append({"width": width_m(e, kind, w), "seeds": len(sweeps.seeds(e)),
                         "transient": float(keys["measure.transient"]), "window": float(keys["measure.window"])})
        plan.append({"experiment": name, "value": v, "model": m, "auto": is_auto(config, name, v),
                     "fitted": bool(sweeps.fitted(config, name)) and len(runs) >= 2,
                     "title": e.get("title", name), "widths": runs})
    return plan


# -- the simulate rule's hook ------------------------------------------------------------------------

CHOICE = "data/timestep_choice.json"
GETTER = "workflow/scripts/timestep_get.py"


def choice_inputs(config, exp, value):
    """simulate's inputs for the time step: the choice and its reader for an auto value, else none."""
    return [CHOICE, GETTER] if is_auto(config, exp, value) else []


def step_shell(python, inputs, exp, value):
    """The start of simulate's shell command: `ts` holds the --set argument of the chosen step (an
    assignment, so that a failing reader stops the job), or nothing."""
    import shlex

    if not inputs:
        return "ts='';"
    choice, getter = inputs
    return f"ts=$({python} {getter} {choice} {shlex.quote(exp)} {shlex.quote(value)});"


def step_source_of(config, step):
    """Where the time step of a run whose `step` is (experiment, value) comes from: its study model when
    auto, else None (the engine's); part of a run's identity (pipeline.runs: two runs are the same
    simulation only when they take their step from the same place)."""
    return model_of(config, *step) if step and is_auto(config, *step) else None
