# The paper: every number in its text comes from paper/generated/*.tex, written by the rules below
# (and by workflow/rules/numerics.smk and the studies of workflow/studies/,
# workflow/rules/studies.smk);
# latexmk builds paper/paper.pdf; workflow/scripts/check_latex_log.py fails it on an overfull box or a scaled table.

# Experiments drawn by the generic figures/sweep.gp get a figure in the paper automatically.
SWEEP_FIGS = [e for e in FITTED if sweeps.experiment(config, e).get("figure", "sweep") == "sweep"]
# The resolved scenes that the paper's table of modelling choices is made from: first seed of every run.
FIRST_SEED_RUNS = [
    s
    for e in EXPERIMENTS
    for s in sweeps.summaries(config, e, seed=sweeps.seeds(sweeps.experiment(config, e))[0])
]
# A scene the simulator reads for the per-key doc, unit and allowed range of the choices table
# (`exitflow show SCENE --json`; they do not depend on the scene).
PARAMETER_SCENE = "scenes/granular_silo.yaml"


rule table1_tex:
    input:
        data=f"data/{TABLE1}.csv",
        published=PUBLISHED,
        script=f"{SCRIPTS}/table1.py",
        lib=lib_of("table1"),  # what it imports from the workflow (pipeline.deps)
    output:
        table="paper/generated/table1.tex",
        vars="paper/generated/table1_vars.tex",
    params:
        python=PYTHON,
    log:
        "logs/paper/table1.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} {input.data} {input.published} {output.table} {output.vars}"
        " > {log} 2>&1"


rule exponents_tex:
    input:
        fits=expand("data/{exp}_fit.json", exp=FITTED),
        means=expand("data/{exp}.csv", exp=FITTED),
        published=PUBLISHED,
        script=f"{SCRIPTS}/exponents.py",
        lib=lib_of("exponents"),  # what it imports from the workflow (pipeline.deps)
    output:
        table="paper/generated/exponents.tex",
        vars="paper/generated/exponents_vars.tex",
    params:
        python=PYTHON,
    log:
        "logs/paper/exponents.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} {input.published} {output.table} {output.vars} {input.fits}"
        " > {log} 2>&1"


rule provenance_tex:
    input:
        means=expand("data/{exp}.csv", exp=EXPERIMENTS),
        summaries=FIRST_SEED_RUNS,
        # the meaning (doc, unit, allowed range) of every scene key: `exitflow show SCENE --json`
        exitflow=rules.build.output.exitflow,
        scene=PARAMETER_SCENE,
        published=PUBLISHED,
        script=f"{SCRIPTS}/provenance.py",
        lib=lib_of("provenance"),  # what it imports from the workflow (pipeline.deps)
    output:
        vars="paper/generated/vars.tex",
        runtime="paper/generated/runtime.tex",
        choices="paper/generated/choices.tex",
        restitution="paper/generated/restitution.tex",
    params:
        python=PYTHON,
        profile=config["profile"],
    log:
        "logs/paper/provenance.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} --profile {params.profile}"
        " --exitflow {input.exitflow} --scene {input.scene}"
        " --published {input.published} --vars {output.vars} --runtime {output.runtime}"
        " --choices {output.choices} --restitution {output.restitution}"
        " --means {input.means} --summaries {input.summaries} > {log} 2>&1"


rule sweep_figures_tex:
    input:
        figs=expand("figures/out/{exp}.pdf", exp=SWEEP_FIGS),
        script=f"{SCRIPTS}/sweep_figures.py",
        lib=lib_of("sweep_figures"),  # what it imports from the workflow (pipeline.deps)
    output:
        "paper/generated/sweep_figures.tex",
    params:
        python=PYTHON,
        specs=" ".join(
            shlex.quote(f"{e}={sweeps.experiment(config, e).get('title', e)}") for e in SWEEP_FIGS
        ),
    log:
        "logs/paper/sweep_figures.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} {output} {params.specs} > {log} 2>&1"


# The conclusions, point by point with their numbers (issue 15, item 5): workflow/scripts/conclusions.py.
rule conclusions_tex:
    input:
        claims="data/claims.json",
        table1=f"data/{TABLE1}.csv",
        published=PUBLISHED,
        fits=expand("data/{exp}_fit.json", exp=FITTED),
        bunker="data/bunker_size.json",
        sensitivity="data/sensitivity.json",
        pedflow="data/pedflow.json",
        timestep=timestep_plan.CHOICE,
        script=f"{SCRIPTS}/conclusions.py",
        lib=lib_of("conclusions"),  # what it imports from the workflow (pipeline.deps)
    output:
        "paper/generated/conclusions.tex",
    params:
        python=PYTHON,
        profile=config["profile"],
    log:
        "logs/paper/conclusions.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} --claims {input.claims} --table1 {input.table1} --published {input.published}"
        " --fits {input.fits} --bunker {input.bunker} --sensitivity {input.sensitivity} --pedflow {input.pedflow}"
        " --timestep {input.timestep} --profile {params.profile} --out {output} > {log} 2>&1"


rule paper:
    input:
        tex="paper/paper.tex",
        sections=sorted(glob.glob("paper/sections/*.tex")),
        generated=[
            "paper/generated/table1.tex",
            "paper/generated/table1_vars.tex",
            "paper/generated/exponents.tex",
            "paper/generated/exponents_vars.tex",
            "paper/generated/local_slopes_vars.tex",
            "paper/generated/claims.tex",
            "paper/generated/claims_vars.tex",
            "paper/generated/scorecard.tex",
            "paper/generated/claims_precision.tex",
            "paper/generated/vars.tex",
            "paper/generated/runtime.tex",
            "paper/generated/choices.tex",
            "paper/generated/restitution.tex",
            "paper/generated/sweep_figures.tex",
            "paper/generated/conclusions.tex",
        ],
        figures=expand(
            "figures/out/{fig}.pdf", fig=["fig1", "fig2d", "local_slopes"] + [figure_name(e) for e in FITTED]
        ),
        numerics=NUMERICS_OUTPUTS,
        studies=STUDY_OUTPUTS,
        check=f"{SCRIPTS}/check_latex_log.py",
        lib=lib_of("check_latex_log"),  # what it imports from the workflow (pipeline.deps)
    output:
        "paper/paper.pdf",
    params:
        python=PYTHON,
    log:
        "logs/paper/latexmk.log",
    conda:
        "../envs/exitflow.yaml"
    # then the paper must read well (issue 30, item 6): an overfull box in paper/paper.log or a table
    # scaled by \resizebox/\scalebox in a source fails the build, each named at the end of the log
    shell:
        "latexmk -pdf -cd -interaction=nonstopmode -halt-on-error {input.tex} > {log} 2>&1"
        " && {params.python} {input.check} --log paper/paper.log"
        " --sources paper/paper.tex paper/sections/*.tex paper/generated/*.tex >> {log} 2>&1"
