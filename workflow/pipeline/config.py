"""A profile's config: config/base.yaml under an overlay.

config/ci.yaml, quick.yaml and full.yaml hold only what differs from config/base.yaml. An overlay's
mapping is merged into the base's key by key (recursively); any other value (a number, a string, a
list) replaces the base's; `~` (null) removes the base's key. Keys keep the base's order, and keys the
base lacks follow in the overlay's order, so a merged config lists experiments, variants and choices in
the order the base gives them. A profile may name a design overlay (`design_overlay: config/design/X.yaml`,
written by tools/design.py from a pilot): it is merged last, so the seeds and windows it sizes win.
"""

import copy

import yaml

BASE = "config/base.yaml"


def merge(base, overlay):
    """The base with the overlay merged in (neither is changed)."""
    out = copy.deepcopy(base)
    for k, v in overlay.items():
        if v is None:
            out.pop(k, None)
        elif isinstance(v, dict):
            out[k] = merge(out[k] if isinstance(out.get(k), dict) else {}, v)
        else:
            out[k] = copy.deepcopy(v)
    return out


def with_design(config):
    """The config with the design overlay it names (`design_overlay:`, written by tools/design.py) merged on
    top: the seeds and windows the design step sized from a pilot. A missing file is an error."""
    path = config.get("design_overlay")
    if not path:
        return config
    try:
        with open(path) as fh:
            return merge(config, yaml.safe_load(fh) or {})
    except FileNotFoundError:
        raise SystemExit(f"config: design_overlay = {path}: no such file (write it with tools/design.py --pilot DIR)")


def load(path, base=BASE):
    """The config of the overlay file `path` (e.g. config/full.yaml) on the base, and its design overlay."""
    with open(base) as fb, open(path) as fo:
        return with_design(merge(yaml.safe_load(fb) or {}, yaml.safe_load(fo) or {}))


def apply_base(config, base=BASE):
    """Snakemake's `config` (the overlay from --configfile, and --config's values) put on the base, in
    place: the Snakefile calls this once before validating."""
    with open(base) as fb:
        merged = with_design(merge(yaml.safe_load(fb) or {}, config))
    config.clear()
    config.update(merged)


def binaries(config):
    """{name: path} of the programs the workflow runs, in the one CMake tree (config build.dir) where their
    CMakeLists.txt files put them (workflow/rules/build.smk builds them)."""
    b = config["build"]["dir"]
    return {"exitflow": f"{b}/exitflow", "fit": f"{b}/analysis/exitflow-fit", "box2d": f"{b}/exitflow-box2d",
            "collisions": f"{b}/study/numerics_collisions", "stability": f"{b}/study/numerics_stability_map",
            "render": f"{b}-render/render/exitflow-render"}  # its own tree: an edit of render/ reruns the movies only
