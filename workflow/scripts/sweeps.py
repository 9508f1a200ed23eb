"""Expansion of the config's experiments into simulation runs (used by the rules, stdlib only).

A run directory names its parameters:

    data/runs/<experiment>/<param>~<value>/<D|W>~<width>/seed~<seed>/

`D~6` is an exit width of 6 reference diameters (D/d = 6, exit width = 6 d), `W~2.73` an exit
width in metres. `<value>` is one of the experiment's `values` (set at the scene key `key`) or the
name of one of its `variants` (a scene and/or a set of overrides).

The `--set` overrides of one run, later ones winning:
    config `defaults` < experiment `set` < value or variant < exit width.
"""

import math
import shlex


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
    return str(v)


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


def run_dirs(config, name, value=None, seed=None):
    """Every run directory of experiment `name` (optionally only one value or one seed)."""
    exp = experiment(config, name)
    out = []
    for v in param_values(exp):
        if value is not None and v != value:
            continue
        for kind, w in widths(exp):
            for s in seeds(exp):
                if seed is not None and s != seed:
                    continue
                out.append(f"data/runs/{name}/{exp['param']}~{v}/{kind}~{w}/seed~{s}")
    return out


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


def set_args(sets):
    """The `--set key=value` arguments, quoted for the shell."""
    return " ".join("--set " + shlex.quote(f"{k}={fmt(v)}") for k, v in sets.items())


def fitted(config, name):
    exp = experiment(config, name)
    return exp.get("fit", len(widths(exp)) >= 3)
