# The numerics study (issue 5): integrator work-precision at the contact level, the stability map,
# result-level work-precision of the flow rate (dt and window), and the extreme scenes. Settings:
# the `numerics:` section of the config (config/schema.yaml). The study programs are built from
# study/ by the one build rule (workflow/rules/build.smk).
NUM = config["numerics"]
NUM_RES = NUM["result"]
NUM_MODELS = list(NUM_RES["scenes"])
NUM_SPT = sorted(set(NUM_RES["steps_per_tc"] + [NUM_RES["reference"]]))
NUM_SEEDS = list(range(1, NUM_RES["seeds"] + 1))
NUM_CASES = NUM["extreme"]["cases"]
# Time-step study (issue 14): workflow/scripts/timestep_plan.py expands numerics.timestep.
import json  # noqa: E402
import timestep_plan  # noqa: E402  (workflow/scripts/timestep_plan.py)

timestep_plan.check_config(config)
TS = timestep_plan.block(config)

# Result level: the Table 1 aspect-1.1 scenes at several steps per t_c (Verlet), and a fine reference.
for m in NUM_MODELS:
    for spt in NUM_SPT:
        for s in NUM_SEEDS:
            RUNS.add(f"data/runs/numerics/result/{m}/spt~{spt}/seed~{s}", Run(NUM_RES["scenes"][m], {
                "integration.steps_per_tc": spt, "measure.transient": NUM_RES["transient"],
                "measure.window": NUM_RES["window"], "measure.blocks": NUM_RES["blocks"]}, s))
# Extreme scenes: a run that stops unstable (exit code 3) is a result here, with its summary.json.
for c in NUM_CASES:
    RUNS.add(f"data/runs/numerics/extreme/{c}", Run(f"scenes/numerics/{c}.yaml", {
        "measure.transient": NUM["extreme"]["transient"], "measure.window": NUM["extreme"]["window"]},
        unstable_is_result=True))
# The time-step study (issue 14) and its floor (workflow/scripts/timestep_plan.py).
for d, r in timestep_plan.runs(config):
    RUNS.add(d, r)


rule numerics_collisions:
    input:
        rules.build.output.collisions,
    output:
        "data/numerics_collisions.csv",
    params:
        steps=num_list(NUM["collisions"]["steps"]),
        phases=NUM["collisions"]["phases"],
        ref=NUM["collisions"]["ref_steps"],
    log:
        "logs/numerics/collisions.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{input} out={output} steps={params.steps} phases={params.phases} ref_steps={params.ref}"
        " > {log} 2>&1"


rule numerics_stability:
    input:
        rules.build.output.stability,
    output:
        "data/numerics_stability.csv",
    params:
        kn=num_list(NUM["stability"]["kn"]),
        zeta=num_list(NUM["stability"]["zeta"]),
        s=NUM["stability"],
    log:
        "logs/numerics/stability.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{input} out={output} kn={params.kn} zeta={params.zeta} count={params.s[count]}"
        " tc={params.s[tc]} min_time={params.s[min_time]} iters={params.s[iters]} > {log} 2>&1"


rule numerics_tables:
    input:
        collisions="data/numerics_collisions.csv",
        stability="data/numerics_stability.csv",
        result=expand(
            "data/runs/numerics/result/{model}/spt~{spt}/seed~{seed}/summary.json",
            model=NUM_MODELS, spt=NUM_SPT, seed=NUM_SEEDS,
        ),
        extreme=expand("data/runs/numerics/extreme/{case}/summary.json", case=NUM_CASES),
        table1=f"data/{TABLE1}.csv",
        published=PUBLISHED,
        script=f"{SCRIPTS}/numerics_tables.py",
        lib=lib_of("numerics_tables"),  # what it imports from the workflow (pipeline.deps)
    output:
        result="data/numerics_result.csv",
        vars="paper/generated/numerics_vars.tex",
        orders="paper/generated/numerics_orders.tex",
        extreme="paper/generated/numerics_extreme.tex",
        comparisons="paper/generated/numerics_comparisons.tex",
    params:
        python=PYTHON,
        reference=NUM_RES["reference"],
        default=NUM_RES["default"],
        profile=config["profile"],
    log:
        "logs/numerics/tables.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} --collisions {input.collisions} --stability {input.stability}"
        " --table1 {input.table1} --published {input.published} --reference {params.reference}"
        " --default {params.default} --profile {params.profile} --result-out {output.result}"
        " --vars {output.vars} --orders {output.orders} --extreme-out {output.extreme}"
        " --comparisons {output.comparisons} --result {input.result} --extreme {input.extreme}"
        " > {log} 2>&1"


rule numerics_figure:
    input:
        data=lambda w: {
            "contact_steps": "data/numerics_collisions.csv",
            "contact_wall": "data/numerics_collisions.csv",
            "stability": "data/numerics_stability.csv",
            "result": "data/numerics_result.csv",
        }[w.name],
        script=lambda w: "figures/numerics_{}.gp".format(
            "contact" if w.name.startswith("contact") else w.name
        ),
    output:
        pdf="figures/out/numerics_{name}.pdf",
        png="figures/out/numerics_{name}.png",
    wildcard_constraints:
        name="contact_steps|contact_wall|stability|result",
    params:
        args=lambda w, input, output: gp_args(
            datafile=input.data,
            xaxis="wall" if w.name == "contact_wall" else "steps",
            profile=config["profile"],
            pdf=output.pdf,
            png=output.png,
        ),
    log:
        "logs/figures/numerics_{name}.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "gnuplot {params.args} {input.script} > {log} 2>&1"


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
    params:
        python=PYTHON,
        profile=config["profile"],
    log:
        "logs/numerics/timestep_tex.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} --choice {input.choice} --profile {params.profile}"
        " --vars {output.vars} --table {output.table} > {log} 2>&1"


NUMERICS_OUTPUTS = expand(
    "figures/out/numerics_{name}.pdf", name=["contact_steps", "contact_wall", "stability", "result"]
) + [
    "paper/generated/numerics_vars.tex",
    "paper/generated/numerics_orders.tex",
    "paper/generated/numerics_extreme.tex",
    "paper/generated/numerics_comparisons.tex",
    "paper/generated/timestep_vars.tex",
    "paper/generated/timestep_table.tex",
]
