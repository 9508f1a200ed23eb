"""The runs of the config's `obstacles:` block (the study workflow/studies/obstacles/), stdlib only.

A model is a value of a sweep experiment (`experiment`, `value`: fig2a's mu = 0.5 disks, pedexp's aspect-2
stadia), its scene and overrides as that sweep's run at the same exit width (the config's `defaults:` <
the experiment's `set` < the value < the exit width), then the model's own `set` (the social repulsion),
then the obstacle: a disk of diameter size x D centred h x D above the exit's centre,

    obstacles: [{shape: disk, h: h D, radius: size D / 2}]      (D = D/d x the experiment's d, in m)

The obstacle-free point ("none", h = infinity) sets no obstacle: it is the sweep's own run where the sweep
has that width and seed (the simulate rule copies it). Run directories:

    data/runs/obstacles/<model>/D~<D/d>/none/seed~<s>
    data/runs/obstacles/<model>/D~<D/d>/s~<size>/h~<h>/seed~<s>

Each model may narrow the block's grid (D_over_d, sizes, heights, seeds) with keys of its own.
"""


from pipeline import sweeps
from pipeline.runs import Run, fmt


def grid(block, model):
    """The model's exit widths, sizes, heights and seeds: its own keys, else the block's."""
    m = block["models"][model]
    return {k: m.get(k, block[k]) for k in ("D_over_d", "sizes", "heights", "seeds")}


def disk(size, h, D):
    """The obstacle at size (diameter / D) and height h (centre / D) for an exit of D metres."""
    return {"shape": "disk", "h": h * D, "radius": size * D / 2}


def points(config):
    """[{model, D_over_d, size, h, seed, dir, run}] of every run, in config order; size and h are None
    for the obstacle-free point."""
    block, out = config["obstacles"], []
    for name, m in block["models"].items():
        exp, value = m["experiment"], str(m["value"])
        g = grid(block, name)
        for D in g["D_over_d"]:
            base = {**sweeps.overrides(config, exp, value, "D", fmt(D)), **(m.get("set") or {})}
            metres = float(D) * float(sweeps.experiment(config, exp)["d"])
            obstacles = [(None, None)] + [(s, h) for s in g["sizes"] for h in g["heights"]]
            for size, h in obstacles:
                where = "none" if size is None else f"s~{fmt(size)}/h~{fmt(h)}"
                sets = dict(base) if size is None else {**base, "obstacles": [disk(size, h, metres)]}
                for seed in sweeps.seeds(g):
                    out.append({"model": name, "D_over_d": float(D), "size": size, "h": h, "seed": seed,
                                "dir": f"data/runs/obstacles/{name}/D~{fmt(D)}/{where}/seed~{seed}",
                                "run": Run(sweeps.scene_of(config, exp, value), sets, seed, step=(exp, value))})
    return out
