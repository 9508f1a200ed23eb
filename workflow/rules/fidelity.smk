# The reproduction's own choices under test (issue 15, items 1 and 2). paper/sections/fidelity.tex.
#
#   runs         one job per run of the bunker-size study and of the sensitivity table:
#                data/runs/fidelity/<run>/seed~<s>/ (names and --set arguments: workflow/scripts/fidelity_design.py;
#                added to the run table RUNS, made by rule simulate: exitflow run SCENE --out DIR --set ... --seed S)
#   bunker size  Q against the fill (particles.count) and the bunker width, the fitted deep/wide limit, the
#                proposed defaults: data/bunker_size.csv|json, data/bunker_size_{points,curves}.csv,
#                paper/generated/bunker_size_{vars,table}.tex          workflow/scripts/bunker_size.py
#   sensitivity  the change of each Table 1 value when one choice changes, claim C5 per choice:
#                data/sensitivity.csv|json, paper/generated/sensitivity_{vars,table}.tex
#                                                                       workflow/scripts/sensitivity.py
#   figure       figures/out/bunker_size.{pdf,png}                      figures/bunker_size.gp
import fidelity_design  # noqa: E402  (workflow/scripts/fidelity_design.py, on the path from common.smk)

FD_BUNKER = fidelity_design.bunker_summaries(config)
FD_SENS = fidelity_design.sensitivity_summaries(config)
for d, r in fidelity_design.runs(config):
    RUNS.add(d, r)

FIDELITY_OUTPUTS = [
    "data/bunker_size.csv",
    "data/bunker_size.json",
    "data/sensitivity.csv",
    "data/sensitivity.json",
    "paper/generated/bunker_size_vars.tex",
    "paper/generated/bunker_size_table.tex",
    "paper/generated/sensitivity_vars.tex",
    "paper/generated/sensitivity_table.tex",
    "figures/out/bunker_size.pdf",
    "figures/out/bunker_size.png",
]


rule bunker_size:
    input:
        summaries=FD_BUNKER,
        script=f"{SCRIPTS}/bunker_size.py",
        lib=lib_of("bunker_size"),  # what it imports from the workflow (pipeline.deps)
    output:
        csv="data/bunker_size.csv",
        points="data/bunker_size_points.csv",
        curves="data/bunker_size_curves.csv",
        json="data/bunker_size.json",
        vars="paper/generated/bunker_size_vars.tex",
        table="paper/generated/bunker_size_table.tex",
    params:
        python=PYTHON,
        runs=fidelity_design.bunker_args(config),
        tolerance=config["bunker_size"]["tolerance"],
        profile=config["profile"],
        # the models whose series set the proposed defaults: those of the table1 experiment
        t1models=" ".join(
            m for m, s in config["bunker_size"]["models"].items() if s["experiment"] == TABLE1
        ),
        # the height every Table 1 scene needs at the proposed count and width
        heights=" ".join(
            f"--height-scene {v}={sweeps.scene_of(config, TABLE1, v)}" for v in sweeps.param_values(T1)
        ),
    log:
        "logs/fidelity/bunker_size.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} --tolerance {params.tolerance} --profile {params.profile}"
        " --csv {output.csv} --points {output.points} --curves {output.curves} --json {output.json}"
        " --vars {output.vars}"
        " --table {output.table} --table1-models '{params.t1models}' {params.heights} {params.runs}"
        " > {log} 2>&1"


rule sensitivity:
    input:
        summaries=FD_SENS,
        published=PUBLISHED,
        script=f"{SCRIPTS}/sensitivity.py",
        lib=lib_of("sensitivity"),  # what it imports from the workflow (pipeline.deps)
    output:
        csv="data/sensitivity.csv",
        json="data/sensitivity.json",
        vars="paper/generated/sensitivity_vars.tex",
        table="paper/generated/sensitivity_table.tex",
    params:
        python=PYTHON,
        runs=fidelity_design.sensitivity_args(config),
        sigmas=config["claims"]["sigmas"],
        profile=config["profile"],
    log:
        "logs/fidelity/sensitivity.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} --published {input.published} --sigmas {params.sigmas}"
        " --profile {params.profile} --csv {output.csv} --json {output.json} --vars {output.vars}"
        " --table {output.table} {params.runs} > {log} 2>&1"


rule figure_bunker_size:
    input:
        points="data/bunker_size_points.csv",
        curves="data/bunker_size_curves.csv",
        script="figures/bunker_size.gp",
    output:
        pdf="figures/out/bunker_size.pdf",
        png="figures/out/bunker_size.png",
    params:
        args=lambda w, input, output: gp_args(
            points=input.points,
            curves=input.curves,
            models=" ".join(config["bunker_size"]["models"]),
            plottitle="Bunker size [{} profile, {} seed(s) per point]".format(
                config["profile"], len(fidelity_design.seeds(config["bunker_size"]))
            ),
            pdf=output.pdf,
            png=output.png,
        ),
    log:
        "logs/figures/bunker_size.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "gnuplot {params.args} {input.script} > {log} 2>&1"
