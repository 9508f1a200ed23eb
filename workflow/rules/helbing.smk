# Helbing, Farkas & Vicsek's escape-panic room (Nature 407, 487, 2000), the external anchor of the
# pipeline: "faster is slower". paper/sections/helbing.tex.
#
#   runs      one evacuation per (v0, seed) of the config's helbing.scene, with driving.v0 = v0 and
#             driving.g = v0 / tau: data/runs/helbing/v0~<v0>/seed~<s>/summary.json (+ exits.csv)
#   aggregate data/helbing.csv (per v0: runs, full evacuations, mean and 95 % t-interval of T_all
#             and T_k) and data/helbing_runs.csv (one row per run)      workflow/scripts/helbing_aggregate.py
#   verdict   data/helbing_verdict.json and paper/generated/helbing_{vars,table}.tex
#                                                                       workflow/scripts/helbing_verdict.py
#   figure    figures/out/helbing.{pdf,png}                             figures/helbing.gp
#
# Config: the `helbing:` section (config/schema.yaml); Helbing's published statement:
# config/published.yaml, helbing_escape_panic. (HB, HB_V0, HB_SEEDS, helbing_set_args() and
# helbing_published_v0() are in workflow/rules/common.smk.)
# One evacuation per (v0, seed); a run that went unstable (exit code 3) is a result: the aggregate counts it.
HB_RUNS = []
for v0 in HB_V0:
    for s in HB_SEEDS:
        RUNS.add(f"data/runs/helbing/v0~{v0}/seed~{s}", Run(HB["scene"], helbing_sets(v0), s, unstable_is_result=True))
        HB_RUNS.append(f"data/runs/helbing/v0~{v0}/seed~{s}/summary.json")

HELBING_OUTPUTS = [
    "data/helbing.csv",
    "data/helbing_verdict.json",
    "figures/out/helbing.pdf",
    "figures/out/helbing.png",
    "paper/generated/helbing_vars.tex",
    "paper/generated/helbing_table.tex",
]


rule helbing_aggregate:
    input:
        summaries=HB_RUNS,
        script=f"{SCRIPTS}/helbing_aggregate.py",
        lib=lib_of("helbing_aggregate"),  # what it imports from the workflow (pipeline.deps)
    output:
        means="data/helbing.csv",
        runs="data/helbing_runs.csv",
    params:
        python=PYTHON,
        profile=config["profile"],
        tau=HB["tau"],
        fraction=HB["fraction"],
    log:
        "logs/helbing/aggregate.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} --profile {params.profile} --tau {params.tau}"
        " --fraction {params.fraction} --means {output.means} --runs {output.runs}"
        " {input.summaries} > {log} 2>&1"


rule helbing_verdict:
    input:
        means="data/helbing.csv",
        runs="data/helbing_runs.csv",
        # the resolved scene of the first run (scene.yaml beside it) describes the setup in the paper
        first=HB_RUNS[0],
        published=PUBLISHED,
        script=f"{SCRIPTS}/helbing_verdict.py",
        lib=lib_of("helbing_verdict"),  # what it imports from the workflow (pipeline.deps)
    output:
        json="data/helbing_verdict.json",
        vars="paper/generated/helbing_vars.tex",
        table="paper/generated/helbing_table.tex",
    params:
        python=PYTHON,
        profile=config["profile"],
        alpha=HB["alpha"],
        tau=HB["tau"],
        fraction=HB["fraction"],
        seeds=len(HB_SEEDS),
    log:
        "logs/helbing/verdict.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} --means {input.means} --runs {input.runs}"
        " --first-summary {input.first} --published {input.published} --alpha {params.alpha}"
        " --tau {params.tau} --fraction {params.fraction} --seeds {params.seeds} --profile {params.profile}"
        " --json {output.json} --vars {output.vars} --table {output.table} > {log} 2>&1"


rule helbing_figure:
    input:
        data="data/helbing.csv",
        runs="data/helbing_runs.csv",
        published=PUBLISHED,
        script="figures/helbing.gp",
    output:
        pdf="figures/out/helbing.pdf",
        png="figures/out/helbing.png",
    params:
        args=lambda w, input, output: gp_args(
            datafile=input.data,
            runsfile=input.runs,
            published_v0=helbing_published_v0(),
            plottitle="Escape time vs desired speed, tau = {} s [{} profile, {} seed{} per point]".format(
                sweeps.fmt(HB["tau"]), config["profile"], len(HB_SEEDS), "s" if len(HB_SEEDS) > 1 else ""
            ),
            pdf=output.pdf,
            png=output.png,
        ),
    log:
        "logs/figures/helbing.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "gnuplot {params.args} {input.script} > {log} 2>&1"
