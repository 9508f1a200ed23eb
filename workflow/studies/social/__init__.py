"""The paper's pedestrian model with Helbing's social repulsion, the clogging statistics and the verdict
behind claim C8 (issue 11, items 5-7), as one study (workflow/studies/__init__.py). Config: the `social:`
block; the paper's section: paper/sections/social.tex; figures: figures/social.gp, figures/clogging.gp.

    design.py     the runs: the paper's model per aspect x mu x repulsion x desire x D/d x v0 x seed, steady
                  (re-injection: Q) and evac (a finite crowd: the escape time), and the granular silo at
                  narrow exits for the clogging statistics
    aggregate.py  data/social.csv (per model, D/d, v0: Q and the escape times), data/social_runs.csv
    verdict.py    data/social_verdict.json (faster-is-slower per model), paper/generated/social_{vars,table}.tex
    clogging.py   data/clogging.csv|json, data/clogging_ccdf.csv, paper/generated/clogging_{vars,table}.tex:
                  lapses, their CCDF, the tail exponent alpha, bursts, clogged runs (the statistics:
                  workflow/pipeline/clogging.py, shared with the other studies), for Helbing's room
                  (its runs: workflow/studies/helbing.py), the paper's model, the silo at narrow exits and
                  fig2a's narrowest widths (their runs: the sweeps')

Claim C8 is judged by workflow/scripts/claims.py from data/social_verdict.json and data/helbing_verdict.json.
"""

from types import SimpleNamespace

from pipeline import sweeps  # the sweeps' experiments (fig2a's values and runs)
from studies import helbing
from studies.social import aggregate, clogging, design, verdict

BLOCK = "social"
OUTPUTS = {
    "means": "data/social.csv",
    "runs": "data/social_runs.csv",
    "json": "data/social_verdict.json",
    "vars": "paper/generated/social_vars.tex",
    "table": "paper/generated/social_table.tex",
    "clogging_csv": "data/clogging.csv",
    "clogging_json": "data/clogging.json",
    "clogging_ccdf": "data/clogging_ccdf.csv",
    "clogging_vars": "paper/generated/clogging_vars.tex",
    "clogging_table": "paper/generated/clogging_table.tex",
}


def runs(config):
    b = config[BLOCK]
    return [*design.runs(b, "steady"), *design.runs(b, "evac"), *design.silo_runs(b)]


def inputs(config):
    """The other studies' runs that the clogging statistics read: Helbing's room, fig2a's narrowest widths."""
    return {"helbing": [d + "/summary.json" for d, _ in helbing.runs(config)],
            "fig2a": design.fig2a_summaries(config, config[BLOCK]["clogging"]["fig2a"])}


def analyse(config, inputs, out):
    b, c, profile = config[BLOCK], config[BLOCK]["clogging"], config["profile"]
    steady, evac, silo = design.summaries(b, "steady"), design.summaries(b, "evac"), design.silo_summaries(b)
    aggregate.run(SimpleNamespace(profile=profile, fraction=float(b["fraction"]), means=out.means, runs=out.runs,
                                  summaries=steady + evac))
    verdict.run(SimpleNamespace(
        means=out.means, runs=out.runs, first_summary=steady[0], alpha=float(b["alpha"]), tau=float(b["tau"]),
        g=float(b["g"]), fraction=float(b["fraction"]), published=inputs.published, seeds=len(design.seeds(b)),
        profile=profile, json=out.json, vars=out.vars, table=out.table))
    clogging.run(SimpleNamespace(
        profile=profile, tmin_factor=float(c["tmin_factor"]), burst_factor=float(c["burst_factor"]),
        level=float(c["level"]), min_tail=int(config["clogging"]["min_tail"]), csv=out.clogging_csv, json=out.clogging_json, ccdf=out.clogging_ccdf,
        vars=out.clogging_vars, table=out.clogging_table,
        summaries=list(inputs.helbing) + steady + evac + silo + list(inputs.fig2a)))


def figures(config):
    b = config[BLOCK]
    n = len(design.seeds(b))
    model = {"aspects": " ".join(design.texts(b["aspects"])), "mus": " ".join(design.texts(b["mu"])),
             "reps": " ".join(b["repulsion"]), "desires": " ".join(b["desire"]),
             "widths": " ".join(design.texts(b["D_over_d"]))}
    out = {}
    for what, title in (("q", "Flow rate"), ("evac", "Escape time")):
        out[f"social_{what}"] = ("figures/social.gp", {"datafile": "means"}, {
            "what": what, **model,
            "plottitle": "{} [{} profile, {} seed{} per point]".format(title, config["profile"], n, "s" if n > 1 else "")})
    fig2a = b["clogging"]["fig2a"]
    panels = design.clogging_panels(b, [helbing.fmt(v) for v in config[helbing.BLOCK]["v0"]], fig2a,
                                    sweeps.experiment(config, fig2a["experiment"]))
    out["clogging"] = ("figures/clogging.gp", {"datafile": "clogging_csv", "ccdffile": "clogging_ccdf"},
                       {**panels, "plottitle": f"Time lapses between exits [{config['profile']} profile]"})
    return out
