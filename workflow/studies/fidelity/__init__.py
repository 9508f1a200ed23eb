"""The reproduction's own choices under test (issue 15, items 1 and 2): a study of the house (workflow/studies/),
paper/sections/fidelity.tex (paper/paper.tex inputs it among the paper's own sections: LISTED = False).

    design.py        the runs of both parts: data/runs/fidelity/<run>/seed~<s>/ (made by rule simulate)
    bunker_size.py   Q against the fill (particles.count) and the bunker width, the fitted deep/wide limit, the
                     proposed defaults: data/bunker_size.csv|json, data/bunker_size_{points,curves}.csv,
                     paper/generated/bunker_size_{vars,table}.tex; figure figures/out/bunker_size (gnuplot
                     figures/bunker_size.gp)
    sensitivity.py   the change of each Table 1 value when one choice changes, claim C5 per choice:
                     data/sensitivity.csv|json, paper/generated/sensitivity_{vars,table}.tex
Config: the `bunker_size:` and `sensitivity:` blocks (config/base.yaml, config/schema.yaml).
"""

from types import SimpleNamespace

from pipeline import sweeps
from studies.fidelity import bunker_size, design, sensitivity

BLOCK = "bunker_size"
LISTED = False
OUTPUTS = {
    "csv": "data/bunker_size.csv",
    "points": "data/bunker_size_points.csv",
    "curves": "data/bunker_size_curves.csv",
    "json": "data/bunker_size.json",
    "vars": "paper/generated/bunker_size_vars.tex",
    "table": "paper/generated/bunker_size_table.tex",
    "s_csv": "data/sensitivity.csv",
    "s_json": "data/sensitivity.json",
    "s_vars": "paper/generated/sensitivity_vars.tex",
    "s_table": "paper/generated/sensitivity_table.tex",
}


def runs(config):
    return design.runs(config)


def analyse(config, inputs, out):
    b, table1 = config["bunker_size"], config["table1"]["experiment"]
    # the models whose series set the proposed defaults (those of the table1 experiment), and the height every
    # Table 1 scene needs at the proposed count and width
    bunker_size.analyse(SimpleNamespace(
        tolerance=float(b["tolerance"]), profile=config["profile"], csv=out.csv, points=out.points, curves=out.curves,
        json=out.json, vars=out.vars, table=out.table,
        table1_models=[m for m, s in b["models"].items() if s["experiment"] == table1],
        height_scene={v: sweeps.scene_of(config, table1, v) for v in sweeps.param_values(sweeps.experiment(config, table1))}),
        design.bunker_runs(config))
    sensitivity.analyse(SimpleNamespace(
        published=inputs.published, sigmas=float(config["claims"]["sigmas"]), profile=config["profile"], csv=out.s_csv,
        json=out.s_json, vars=out.s_vars, table=out.s_table), design.sensitivity_runs(config))


def figures(config):
    seeds = len(design.seeds(config["bunker_size"]))
    return {"bunker_size": ("figures/bunker_size.gp", {"points": "points", "curves": "curves"},
                            {"models": " ".join(config["bunker_size"]["models"]),
                             "plottitle": f"Bunker size [{config['profile']} profile, {seeds} seed(s) per point]"})}
