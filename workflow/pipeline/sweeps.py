"""Expansion of the config's experiments into simulation runs (used by the rules, stdlib only).

A run directory names its parameters:

    data/runs/<experiment>/<param>~<value>/<D|W>~<width>/seed~<seed>/

`D~6` is an exit width of 6 reference diameters (D/d = 6, exit width = 6 d), `W~2.73` an exit
width in metres. `<value>` is one of the experiment's `values` (set at the scene key `key`) or the
name of one of its `variants` (a scene and/or a set of overrides).

The `--set` overrides of one run, later ones winning:
    config `defaults` < experiment `set` < value or variant < exit width.

runs() gives each run directory its Run (workflow/pipeline/runs.py), in the config's order: two runs of
different experiments may be the same simulation (the original Fig. 2c's v0 = 6 is the default of Fig.
2b's monodisperse series), and the simulate rule copies the first one's result instead of computing it
again (RUNS.same).
"""

from pipeline.runs import Run, fmt, set_args  # noqa: F401  (fmt, set_args: used by the rules as sweeps.*)


def experiment(config, name):
    return config["experiments"][name]


def experiment_names(config):
    return list(config["experiments"])


def param_values(exp):
    """The `<value>` texts of an experiment, in config order."""
    if "variants" in exp:
        return [str(k) for k in exp["variants"]]
    return [fmt(v) for v in exp["values"]]


def widths(exp):
    """(kind, text) of every exit width: ('D', '6') or ('W', '2.73')."""
    if "D_over_d" in exp:
        return [("D", fmt(w)) for w in exp["D_over_d"]]
    return [("W", fmt(w)) for w in exp["exit_width"]]


def seeds(exp):
    s = exp["seeds"]
    return list(range(1, s + 1)) if isinstance(s, int) else list(s)


def _points(config, name):
    """(run directory, value text, width kind, width text, seed) of every run of experiment `name`."""
    exp = experiment(config, name)
    for v in param_values(exp):
        for kind, w in widths(exp):
            for s in seeds(exp):
                yield f"data/runs/{name}/{exp['param']}~{v}/{kind}~{w}/seed~{s}", v, kind, w, s


def run_dirs(config, name, value=None, seed=None):
    """Every run directory of experiment `name` (optionally only one value or one seed)."""
    return [d for d, v, _, _, s in _points(config, name) if value in (None, v) and seed in (None, s)]


def summaries(config, name, **kw):
    return [d + "/summary.json" for d in run_dirs(config, name, **kw)]


def _value_of(exp, text):
    for v in exp["values"]:
        if fmt(v) == text:
            return v
    raise ValueError(f"{text!r} is not one of the values {exp['values']}")


def scene_of(config, name, value, param=None):
    exp = experiment(config, name)
    if param is not None and param != exp["param"]:
        raise ValueError(f"experiment {name} sweeps {exp['param']!r}, not {param!r}")
    if "variants" in exp:
        return exp["variants"][value].get("scene", exp.get("scene"))
    return exp["scene"]


def overrides(config, name, value, kind, width):
    """The ordered dict of scene key -> value that one run sets on top of its scene file."""
    exp = experiment(config, name)
    sets = {}
    sets.update(config.get("defaults", {}) or {})
    sets.update(exp.get("set", {}) or {})
    if "variants" in exp:
        sets.update(exp["variants"][value].get("set", {}) or {})
    else:
        sets[exp["key"]] = _value_of(exp, value)
    w = float(width)
    sets["bunker.exit_width"] = w * float(exp["d"]) if kind == "D" else w
    return sets


def fitted(config, name):
    exp = experiment(config, name)
    return exp.get("fit", len(widths(exp)) >= 3)


def runs(config, name):
    """(run directory, Run) of every run of experiment `name`; the time step of each value is the
    time-step study's when numerics.timestep maps it (Run.step)."""
    return [(d, Run(scene_of(config, name, v), overrides(config, name, v, kind, w), s, step=(name, v)))
            for d, v, kind, w, s in _points(config, name)]
