"""The runs of the fidelity studies (issue 15, items 1 and 2): the bunker-size study and the sensitivity of
Table 1 to the reproduction's own choices. Used by the study (workflow/studies/fidelity/) and by its two
analyses (stdlib + PyYAML + sweeps.py only).

A run is a model (a variant of an experiment of the config at one of its exit widths, e.g. table1's
granular-1.1 at 2.73 m, or fig2a's mu = 0.5 at D/d = 12) with that experiment's overrides
(sweeps.overrides: config `defaults` < experiment `set` < value or variant < exit width), then the study's
own `set` (short windows, no force files), then what the study changes. Its directory:

    data/runs/fidelity/<run>/seed~<seed>/

with <run> = <model>.N<count>.W<width> for the bunker-size study (particles.count, bunker.width in m)
and <model>.<choice> for a row of the sensitivity table. Two entries of the studies that simulate the
same (same scene file, overrides and seed) share the first one's directory, bunker-size entries first:
the sensitivity's baseline is the bunker-size study's point at the scene's own count and width.

The bunker height: a fill that does not fit (the engine refuses it, bunker.cpp fill_lattice) gets
bunker.height = the height that the lattice and the re-injection band need (fill_height()) plus the
study's `headroom`, rounded up to a whole metre; a fill that fits keeps the scene's height.
"""

import json
import math


from pipeline import sweeps
from pipeline.runs import Run, norm, scene_keys  # noqa: E402  (workflow/pipeline, on the path from sweeps)

RUNS = "data/runs/fidelity"


def model_of(config, spec):
    """(scene file, ordered overrides) of a model spec {experiment, value, exit_width | D_over_d}."""
    name, value = spec["experiment"], str(spec["value"])
    if name not in config["experiments"]:
        raise ValueError(f"fidelity model {spec}: no experiment {name!r} in the config")
    exp = sweeps.experiment(config, name)
    if value not in sweeps.param_values(exp):
        raise ValueError(f"fidelity model {spec}: {value!r} is not a value of experiment {name} "
                         f"({sweeps.param_values(exp)})")
    if "exit_width" in spec:
        kind, width = "W", sweeps.fmt(spec["exit_width"])
    else:
        kind, width = "D", sweeps.fmt(spec["D_over_d"])
        if "d" not in exp:
            raise ValueError(f"fidelity model {spec}: experiment {name} has no reference diameter d")
    return sweeps.scene_of(config, name, value), dict(sweeps.overrides(config, name, value, kind, width))


def resolved(scene, sets):
    """The scene file's keys with the overrides applied (flat key.path -> value)."""
    keys = dict(scene_keys(scene))
    keys.update(sets)
    return keys


# Engine defaults of the keys fill_height() reads when neither the scene nor the overrides give them
# (sim/include/exitflow/params.hpp; tests/python/test_bunker_size.py checks them against `exitflow show`).
ENGINE_DEFAULTS = {
    "particles.count": 600, "particles.diameter": 0.36, "particles.diameter_min": 0.0,
    "particles.diameter_max": 0.0, "particles.aspect_ratio": 1.0, "particles.size_rule": "equal_area",
    "particles.sides": 0, "bunker.width": 12.0, "bunker.height": 14.0, "bunker.hopper_angle": 0.0,
    "bunker.exit_width": 2.73, "bunker.reinject_height": 0.0,
}


def key(keys, k):
    return keys.get(k, ENGINE_DEFAULTS[k])


def fill_height(keys):
    """The height (m) a bunker needs for its lattice filling and the re-injection band, as the engine
    computes it (bunker.cpp fill_lattice): pitch s = 1.05 * 2 R_max (R = bounding radius of the largest
    particle), cols = floor(W / s), rows = ceil(N / cols), fill top = rise + rows s, band bottom =
    reinject_height or fill top + s, need = max(fill top, band bottom + 2 s). Stadia and disks only."""
    if int(key(keys, "particles.sides")) >= 3:
        raise ValueError("fill_height: polygons (particles.sides >= 3) are not handled")
    dmax = float(key(keys, "particles.diameter_max")) or float(key(keys, "particles.diameter"))
    a1 = float(key(keys, "particles.aspect_ratio")) - 1.0
    r = 0.5 * dmax
    if key(keys, "particles.size_rule") == "equal_area":
        r = 0.5 * dmax * math.sqrt(math.pi / (math.pi + 4.0 * a1))
    pitch = 1.05 * 2.0 * (r + r * a1)
    width = float(key(keys, "bunker.width"))
    cols = math.floor(width / pitch)
    if cols < 1:
        raise ValueError(f"fill_height: bunker.width {width} m holds no particle (pitch {pitch} m)")
    rows = -(-int(key(keys, "particles.count")) // cols)
    hw, he = 0.5 * width, 0.5 * float(key(keys, "bunker.exit_width"))
    rise = (hw - he) * math.tan(math.radians(float(key(keys, "bunker.hopper_angle"))))
    top = rise + rows * pitch
    band = float(key(keys, "bunker.reinject_height")) or top + pitch
    return max(top, band + 2.0 * pitch)


def fit_height(keys, headroom):
    """bunker.height for these keys: the scene's when the fill fits, else the need + headroom rounded up."""
    need = fill_height(keys)
    height = float(key(keys, "bunker.height"))
    return height if need <= height else float(math.ceil(need + headroom))


def _identity(scene, sets):
    """What a run simulates: its scene file's keys with the overrides applied (numbers as floats)."""
    return json.dumps(norm(resolved(scene, sets)), sort_keys=True)


def _entry(config, spec, study_set, change, headroom):
    """(scene, overrides) of one run: the model's, the study's `set`, the change, and a height that fits."""
    scene, sets = model_of(config, spec)
    sets.update(study_set or {})
    sets.update(change)
    keys = resolved(scene, sets)
    h = fit_height(keys, headroom)
    if h != float(key(keys, "bunker.height")):
        sets["bunker.height"] = h
    return scene, sets


def _num(x):
    return sweeps.fmt(float(x)) if isinstance(x, (int, float)) and not isinstance(x, bool) else sweeps.fmt(x)


def bunker_entries(config):
    """[(model, series, count, width, run name, scene, sets)] of the bunker-size study, config order:
    series 'count' (particles.count at the scene's width) and 'width' (bunker.width, with the count
    scaled by width / the scene's width, rounded, so the fill height stays the scene's)."""
    b = config["bunker_size"]
    out = []
    for model in b["models"]:
        scene, sets = model_of(config, b["models"][model])
        base = resolved(scene, {**sets, **(b.get("set") or {})})
        n0, w0 = int(key(base, "particles.count")), float(key(base, "bunker.width"))
        for n in b["counts"]:
            out.append((model, "count", int(n), w0, {"particles.count": int(n), "bunker.width": w0}))
        for w in b["widths"]:
            n = int(round(n0 * float(w) / w0))
            out.append((model, "width", n, float(w), {"particles.count": n, "bunker.width": float(w)}))
    return [(m, s, n, w, f"{m}.N{n}.W{_num(w)}",
             *_entry(config, b["models"][m], b.get("set"), ch, b["headroom"]))
            for m, s, n, w, ch in out]


def sensitivity_entries(config):
    """[(model, choice, run name, scene, sets)] of the sensitivity table; choice 'default' is the
    baseline (the model's run with the study's `set` and nothing changed)."""
    s = config["sensitivity"]
    for choice, c in s["choices"].items():
        extra = set(c.get("models", [])) - set(s["models"])
        if extra:
            raise ValueError(f"sensitivity.choices.{choice}.models: {sorted(extra)} are not in sensitivity.models "
                             f"({s['models']})")
    out = []
    for model in s["models"]:
        out.append((model, "default", {}))
        for choice, c in s["choices"].items():
            if model in c.get("models", s["models"]):
                out.append((model, choice, dict(c["set"])))
    return [(m, ch, f"{m}.{ch}", *_entry(config, _t1_spec(config, m), s.get("set"), change, s["headroom"]))
            for m, ch, change in out]


def _t1_spec(config, variant):
    """A Table 1 model: a variant of the table1 experiment at its (first) exit width."""
    exp = sweeps.experiment(config, config["table1"]["experiment"])
    kind, width = sweeps.widths(exp)[0]
    spec = {"experiment": config["table1"]["experiment"], "value": variant}
    spec["exit_width" if kind == "W" else "D_over_d"] = float(width)
    return spec


def seeds(block):
    return sweeps.seeds(block)


_design = {}


def design(config):
    """{'runs': {run name: (scene, sets)}, 'bunker': [...], 'sensitivity': [...]} with shared runs
    merged (the first name of an identical simulation wins, bunker-size entries first)."""
    if id(config) in _design and _design[id(config)][0] is config:
        return _design[id(config)][1]
    runs, first = {}, {}

    def add(name, scene, sets):
        ident = _identity(scene, sets)
        name = first.setdefault(ident, name)
        if name in runs and _identity(*runs[name]) != ident:
            raise ValueError(f"fidelity: two different runs are both named {name}")
        runs[name] = (scene, sets)
        return name

    bunker = [(m, s, n, w, add(name, sc, st), st.get("bunker.height"))
              for m, s, n, w, name, sc, st in bunker_entries(config)]
    sens = [(m, ch, add(name, sc, st)) for m, ch, name, sc, st in sensitivity_entries(config)]
    d = {"runs": runs, "bunker": bunker, "sensitivity": sens}
    _design[id(config)] = (config, d)
    return d


def summaries(config, names, block):
    return [f"{RUNS}/{n}/seed~{s}/summary.json" for n in dict.fromkeys(names) for s in seeds(block)]


def bunker_summaries(config):
    return summaries(config, [e[4] for e in design(config)["bunker"]], config["bunker_size"])


def sensitivity_summaries(config):
    return summaries(config, [e[2] for e in design(config)["sensitivity"]], config["sensitivity"])


def runs(config):
    """(run directory, Run) of both studies, each shared run once. A run that went unstable (exit code 3)
    is a result: the analyses count it."""
    named = design(config)["runs"]
    out = {}
    for summary in bunker_summaries(config) + sensitivity_summaries(config):
        d = summary[: -len("/summary.json")]
        name, seed = d.split("/")[-2], int(d.rsplit("~", 1)[1])
        out[d] = Run(*named[name], seed, unstable_is_result=True)
    return list(out.items())


def bunker_runs(config):
    """The bunker-size analysis's runs: (model, series, count, width, summary.json), one per point and seed."""
    return [(m, s, int(n), float(w), f"{RUNS}/{run}/seed~{k}/summary.json")
            for m, s, n, w, run, _ in design(config)["bunker"] for k in seeds(config["bunker_size"])]


def sensitivity_runs(config):
    """The sensitivity analysis's runs: (model, choice, summary.json), one per cell and seed."""
    return [(m, ch, f"{RUNS}/{run}/seed~{k}/summary.json")
            for m, ch, run in design(config)["sensitivity"] for k in seeds(config["sensitivity"])]
