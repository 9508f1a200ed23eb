"""The runs of the config's `social:` block (the study workflow/studies/social/), stdlib only.

The paper's pedestrian model with and without Helbing's social repulsion, crossed over
    kind      steady (re-injection: the flow rate Q) or evac (a finite crowd: the evacuation time)
    aspect    the stadia's aspect ratio               particles.aspect_ratio
    mu        Coulomb friction                        contact.mu
    rep       none (forces: []) or social (forces: [social], the scene's A and B)
    desire    paper: driving.g fixed (the block's g), drag g/v0 -- setting v0 alone does that;
              helbing: tau fixed, driving.g = v0 / tau
    D         exit width in diameters d               bunker.exit_width = D d
    v0        desired speed                           driving.v0
    seed
one run each:

    data/runs/social/<kind>/a~<aspect>/mu~<mu>/rep~<rep>/<desire>/D~<D>/v0~<v0>/seed~<s>/summary.json

and the granular silo at narrow exits, for the clogging statistics only:

    data/runs/social/silo/mu~<mu>/D~<D>/seed~<s>/summary.json

The `--set` overrides of a run, later ones winning: the block's `set` < the kind's `set` (steady or
evacuation) < aspect, mu, forces, v0, g, exit width (and bunker.reinject: false for evac). The
config's `defaults:` do not apply (their window is the paper experiments').
"""

import itertools

from pipeline import sweeps  # the sweeps' run directories, for fig2a's
from pipeline.runs import Run

KINDS = ("steady", "evac")
DESIRES = ("paper", "helbing")
REPULSIONS = {"none": [], "social": ["social"]}  # rep~<name> -> the scene's forces list


seeds = sweeps.seeds  # a block's seeds: n (1..n) or a list


def texts(values):
    return [sweeps.fmt(v) for v in values]


def models(block):
    """(aspect, mu, rep, desire) texts of every model, in config order."""
    return list(itertools.product(texts(block["aspects"]), texts(block["mu"]), block["repulsion"],
                                  block["desire"]))


def model_dir(aspect, mu, rep, desire):
    return f"a~{aspect}/mu~{mu}/rep~{rep}/{desire}"


def runs(block, kind):
    """(run directory, Run) of every run of the paper's model (kind steady or evac), in config order."""
    return [(f"data/runs/social/{kind}/{model_dir(*m)}/D~{D}/v0~{v0}/seed~{s}",
             Run(block["scene"], sets(block, kind, *m, D, v0), s, unstable_is_result=True))
            for m in models(block) for D in texts(block["D_over_d"]) for v0 in texts(block["v0"])
            for s in seeds(block)]


def silo_runs(block):
    """(run directory, Run) of every run of the granular silo below fig2a's widths."""
    silo = block["silo"]
    return [(f"data/runs/social/silo/mu~{mu}/D~{D}/seed~{s}",
             Run(silo["scene"], silo_sets(block, mu, D), s, unstable_is_result=True))
            for mu in texts(silo["mu"]) for D in texts(silo["D_over_d"]) for s in seeds(silo)]


def summaries(block, kind):
    return [d + "/summary.json" for d, _ in runs(block, kind)]


def silo_summaries(block):
    return [d + "/summary.json" for d, _ in silo_runs(block)]


def fig2a_summaries(config, fig2a):
    """The runs of the experiment fig2a["experiment"] at the exit widths fig2a["D_over_d"]."""
    widths = {f"D~{sweeps.fmt(w)}" for w in fig2a["D_over_d"]}
    return [s for s in sweeps.summaries(config, fig2a["experiment"]) if s.split("/")[-3] in widths]


def _value(values, text):
    return next(v for v in values if sweeps.fmt(v) == text)


def sets(block, kind, aspect, mu, rep, desire, D, v0):
    """The overrides of one run of the paper's model."""
    v = float(_value(block["v0"], v0))
    out = {**(block.get("set") or {}), **(block[{"steady": "steady", "evac": "evacuation"}[kind]].get("set") or {})}
    out.update({
        "particles.aspect_ratio": _value(block["aspects"], aspect),
        "contact.mu": _value(block["mu"], mu),
        "forces": REPULSIONS[rep],
        "driving.v0": v,
        # paper: g fixed, the drag g/v0 follows from v0; helbing: tau fixed
        "driving.g": float(block["g"]) if desire == "paper" else v / float(block["tau"]),
        "bunker.exit_width": float(_value(block["D_over_d"], D)) * float(block["d"]),
    })
    if kind == "evac":
        out["bunker.reinject"] = False
    return out


def silo_sets(block, mu, D):
    silo = block["silo"]
    return {**(silo.get("set") or {}), "contact.mu": _value(silo["mu"], mu),
            "bunker.exit_width": float(_value(silo["D_over_d"], D)) * float(block["d"])}


def clogging_panels(block, helbing_v0, fig2a, exp):
    """The sets of the three panels of figures/clogging.gp (at most 10 each) and their labels (no
    spaces): Helbing's room at every v0; the paper's model, steady runs at the first aspect, mu and
    width and the largest v0, every repulsion and desire; the granular silo sets and those of the
    experiment `exp` (fig2a) at the widths fig2a["D_over_d"]. A label is one gnuplot word: no spaces,
    so no enhanced-text markup such as {/Symbol m} (its space split a label in two)."""
    a, mu, D = texts(block["aspects"])[0], texts(block["mu"])[0], texts(block["D_over_d"])[0]
    v0 = texts([max(block["v0"])])[0]
    model = [(f"social/steady/{model_dir(a, mu, rep, de)}/D~{D}/v0~{v0}",
              f"{'repulsion' if rep == 'social' else 'contacts'},{de}")
             for rep in block["repulsion"] for de in block["desire"]]
    silo = [(f"social/silo/mu~{m}/D~{w}", f"silo,μ={m},D/d={w}")
            for m in texts(block["silo"]["mu"]) for w in texts(block["silo"]["D_over_d"])]
    silo += [(f"{fig2a['experiment']}/{exp['param']}~{m}/D~{w}", f"{fig2a['experiment']},{exp['param']}={m},D/d={w}")
             for m in sweeps.param_values(exp) for w in texts(fig2a["D_over_d"])]
    panels = [[(f"helbing/v0~{v}", f"v_0={v}") for v in helbing_v0], model, silo]
    titles = ["Helbing's room (evacuations)",
              f"paper's model, steady, a={a}, {{/Symbol m}}={mu}, D/d={D}, v_0={v0}",
              "granular silo (narrow exits)"]
    out = {}
    for i, (sets, title) in enumerate(zip(panels, titles), start=1):
        out[f"sets{i}"] = " ".join(s for s, _ in sets[:10])
        out[f"labels{i}"] = " ".join(lab for _, lab in sets[:10])
        out[f"title{i}"] = title
    return out
