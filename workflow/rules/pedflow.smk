# The pedestrian model against bottleneck experiments with people (issue 15, item 4):
# paper/sections/pedflow.tex.
#
#   compare   data/pedflow.csv (the model's Q/D per point, against the bands), data/pedflow_bands.csv,
#             data/pedflow_exp.csv (the experiments' points and bands), data/pedflow_curves.csv (the
#             straight-line fits), data/pedflow.json, paper/generated/pedflow_{vars,table}.tex
#                                                                   workflow/scripts/pedflow.py
#   figure    figures/out/pedflow.{pdf,png}                         figures/pedflow.gp
# Inputs: the published experiments (config pedflow.reference, reference/bottleneck_experiments.yaml),
# the pedestrian-exponent experiment (pedflow.experiment: its means and fit), the Table 1 pedestrian
# variants, the steady social-repulsion runs (data/social.csv), and the first-seed runs of the first two
# for the particle shape their resolved scenes give. No simulation of its own.
PF = config["pedflow"]
PF_EXP = PF["experiment"]
# resolved scenes (scene.yaml beside each summary): the stadium the model's pedestrians are
PF_SUMMARIES = [
    *sweeps.summaries(config, PF_EXP, seed=sweeps.seeds(sweeps.experiment(config, PF_EXP))[0]),
    *sweeps.summaries(config, TABLE1, seed=sweeps.seeds(T1)[0]),
]

PEDFLOW_OUTPUTS = [
    "data/pedflow.csv",
    "data/pedflow.json",
    "paper/generated/pedflow_vars.tex",
    "paper/generated/pedflow_table.tex",
    "figures/out/pedflow.pdf",
    "figures/out/pedflow.png",
]


rule pedflow:
    input:
        reference=PF["reference"],
        published=PUBLISHED,
        pedexp=f"data/{PF_EXP}.csv",
        fit=f"data/{PF_EXP}_fit.json",
        table1=f"data/{TABLE1}.csv",
        social="data/social.csv",
        summaries=PF_SUMMARIES,
        script=f"{SCRIPTS}/pedflow.py",
        lib=lib_of("pedflow"),  # what it imports from the workflow (pipeline.deps)
    output:
        points="data/pedflow.csv",
        bands="data/pedflow_bands.csv",
        experiments="data/pedflow_exp.csv",
        curves="data/pedflow_curves.csv",
        json="data/pedflow.json",
        vars="paper/generated/pedflow_vars.tex",
        table="paper/generated/pedflow_table.tex",
    params:
        python=PYTHON,
        profile=config["profile"],
        level=PF["level"],
        social_d=config["social"]["d"],
    log:
        "logs/pedflow/pedflow.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} --reference {input.reference} --published {input.published}"
        " --pedexp {input.pedexp} --pedexp-fit {input.fit} --table1 {input.table1} --social {input.social}"
        " --social-d {params.social_d} --level {params.level} --profile {params.profile}"
        " --summaries {input.summaries} --points {output.points} --bands {output.bands}"
        " --experiments {output.experiments} --curves {output.curves} --json {output.json}"
        " --vars {output.vars} --table {output.table} > {log} 2>&1"


# Q/D against D: the model's points with error bars beside the experiments' bands (shaded).
rule pedflow_figure:
    input:
        points="data/pedflow.csv",
        bands="data/pedflow_bands.csv",
        experiments="data/pedflow_exp.csv",
        curves="data/pedflow_curves.csv",
        script="figures/pedflow.gp",
    output:
        pdf="figures/out/pedflow.pdf",
        png="figures/out/pedflow.png",
    params:
        args=lambda w, input, output: gp_args(
            pointsfile=input.points,
            bandsfile=input.bands,
            expfile=input.experiments,
            curvesfile=input.curves,
            aspects=" ".join(sweeps.param_values(sweeps.experiment(config, PF_EXP))),
            plottitle="Specific flow, model and experiments [{} profile, {} seed{} per model point]".format(
                config["profile"], len(sweeps.seeds(sweeps.experiment(config, PF_EXP))),
                "s" if len(sweeps.seeds(sweeps.experiment(config, PF_EXP))) > 1 else "",
            ),
            pdf=output.pdf,
            png=output.png,
        ),
    log:
        "logs/figures/pedflow.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "gnuplot {params.args} {input.script} > {log} 2>&1"
