# The time-step study (issue 14; workflow/scripts/timestep_plan.py expands numerics.timestep): its runs, the
# choice of every auto simulation's step (an input of each: workflow/rules/simulate.smk reads it at run time)
# and its account in the paper. The rest of the numerics study (issue 5) is workflow/studies/numerics.py.
import json  # noqa: E402
import timestep_plan  # noqa: E402  (workflow/scripts/timestep_plan.py)

timestep_plan.check_config(config)
TS = timestep_plan.block(config)
for d, r in timestep_plan.runs(config):
    RUNS.add(d, r)


# The choice: an input of every auto simulation (workflow/rules/simulate.smk reads it at run time).
rule timestep_choice:
    input:
        study=timestep_plan.study_runs(config),
        floor=timestep_plan.floor_runs(config),
        stability="data/numerics_stability.csv",
        script=f"{SCRIPTS}/timestep_choice.py",
        lib=lib_of("timestep_choice"),  # what it imports from the workflow (pipeline.deps)
    output:
        timestep_plan.CHOICE,
    params:
        python=PYTHON,
        plan=json.dumps({"settings": TS, "experiments": timestep_plan.experiment_plan(config)}),
    log:
        "logs/numerics/timestep_choice.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} --plan {params.plan:q} --stability {input.stability}"
        " --out {output} --study {input.study} --floor {input.floor} > {log} 2>&1"


# The paper's account of the choice (a rule of its own: editing the text reruns no simulation).
rule timestep_tex:
    input:
        choice=timestep_plan.CHOICE,
        script=f"{SCRIPTS}/timestep_tex.py",
        lib=lib_of("timestep_tex"),  # what it imports from the workflow (pipeline.deps)
    output:
        vars="paper/generated/timestep_vars.tex",
        table="paper/generated/timestep_table.tex",
        fits="paper/generated/timestep_fits.tex",
    params:
        python=PYTHON,
        profile=config["profile"],
    log:
        "logs/numerics/timestep_tex.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} --choice {input.choice} --profile {params.profile}"
        " --vars {output.vars} --table {output.table} --fits {output.fits} > {log} 2>&1"


NUMERICS_OUTPUTS = ["paper/generated/timestep_vars.tex", "paper/generated/timestep_table.tex",
                    "paper/generated/timestep_fits.tex"]
