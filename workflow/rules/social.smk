# The paper's model with social repulsion, clogging statistics and the C8 verdict (issue 11, items 5-7).
# paper/sections/social.tex.
#
#   runs      the config's social.scene (the paper's pedestrian model, stadia) per model x D/d x v0 x
#             seed, steady (re-injection) and evac (a finite crowd):
#             data/runs/social/<kind>/a~<aspect>/mu~<mu>/rep~<none|social>/<paper|helbing>/D~<D>/v0~<v0>/seed~<s>/
#             and the granular silo at narrow exits: data/runs/social/silo/mu~<mu>/D~<D>/seed~<s>/
#             (paths and --set arguments: workflow/scripts/social_design.py)
#   aggregate data/social.csv (per model, D/d, v0: Q and the escape times), data/social_runs.csv
#                                                                   workflow/scripts/social_aggregate.py
#   verdict   data/social_verdict.json (faster-is-slower per model), paper/generated/social_{vars,table}.tex
#                                                                   workflow/scripts/social_verdict.py
#   clogging  data/clogging.csv|json, data/clogging_ccdf.csv, paper/generated/clogging_{vars,table}.tex:
#             lapses, their CCDF, the tail exponent alpha, bursts, clogged runs, for Helbing's room, the
#             paper's model, the silo at narrow exits and fig2a's narrowest widths
#                                                                   workflow/scripts/clogging.py
#   figures   figures/out/social_q, social_evac, clogging .{pdf,png}  figures/social.gp, clogging.gp
# Claim C8 is judged by workflow/scripts/claims.py from data/social_verdict.json and
# data/helbing_verdict.json (rule claims, workflow/rules/analyse.smk).
import social_design  # noqa: E402  (workflow/scripts/social_design.py, on the path from common.smk)

SO = config["social"]
for d, r in [*social_design.runs(SO, "steady"), *social_design.runs(SO, "evac"), *social_design.silo_runs(SO)]:
    RUNS.add(d, r)
SO_STEADY = social_design.summaries(SO, "steady")
SO_EVAC = social_design.summaries(SO, "evac")
SO_SILO = social_design.silo_summaries(SO)
SO_CLOG = SO["clogging"]
# fig2a's runs at its narrowest widths, analysed as they are (rule simulate writes them)
SO_FIG2A = social_design.fig2a_summaries(config, SO_CLOG["fig2a"])

SOCIAL_OUTPUTS = [
    "data/social.csv",
    "data/social_verdict.json",
    "data/clogging.csv",
    "data/clogging.json",
    "paper/generated/social_vars.tex",
    "paper/generated/social_table.tex",
    "paper/generated/clogging_vars.tex",
    "paper/generated/clogging_table.tex",
    *expand("figures/out/{fig}.{ext}", fig=["social_q", "social_evac", "clogging"], ext=["pdf", "png"]),
]


rule social_aggregate:
    input:
        steady=SO_STEADY,
        evac=SO_EVAC,
        script=f"{SCRIPTS}/social_aggregate.py",
        lib=lib_of("social_aggregate"),  # what it imports from the workflow (pipeline.deps)
    output:
        means="data/social.csv",
        runs="data/social_runs.csv",
    params:
        python=PYTHON,
        profile=config["profile"],
        fraction=SO["fraction"],
    log:
        "logs/social/aggregate.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} --profile {params.profile} --fraction {params.fraction}"
        " --means {output.means} --runs {output.runs} {input.steady} {input.evac} > {log} 2>&1"


rule social_verdict:
    input:
        means="data/social.csv",
        runs="data/social_runs.csv",
        first=SO_STEADY[0],
        published=PUBLISHED,
        script=f"{SCRIPTS}/social_verdict.py",
        lib=lib_of("social_verdict"),  # what it imports from the workflow (pipeline.deps)
    output:
        json="data/social_verdict.json",
        vars="paper/generated/social_vars.tex",
        table="paper/generated/social_table.tex",
    params:
        python=PYTHON,
        profile=config["profile"],
        alpha=SO["alpha"],
        tau=SO["tau"],
        g=SO["g"],
        seeds=len(social_design.seeds(SO)),
        fraction=SO["fraction"],
    log:
        "logs/social/verdict.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} --means {input.means} --runs {input.runs}"
        " --first-summary {input.first} --alpha {params.alpha} --tau {params.tau} --g {params.g}"
        " --seeds {params.seeds} --fraction {params.fraction} --published {input.published}"
        " --profile {params.profile}"
        " --json {output.json} --vars {output.vars} --table {output.table} > {log} 2>&1"


# Clogging statistics of every set of runs (a set: the runs that differ only in their seed).
rule clogging:
    input:
        helbing=STUDY_RUNS["helbing"],
        steady=SO_STEADY,
        evac=SO_EVAC,
        silo=SO_SILO,
        fig2a=SO_FIG2A,
        script=f"{SCRIPTS}/clogging.py",
        lib=lib_of("clogging"),  # what it imports from the workflow (pipeline.deps)
    output:
        csv="data/clogging.csv",
        json="data/clogging.json",
        ccdf="data/clogging_ccdf.csv",
        vars="paper/generated/clogging_vars.tex",
        table="paper/generated/clogging_table.tex",
    params:
        python=PYTHON,
        profile=config["profile"],
        tmin=SO_CLOG["tmin_factor"],
        burst=SO_CLOG["burst_factor"],
        level=SO_CLOG["level"],
    log:
        "logs/social/clogging.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} --profile {params.profile} --tmin-factor {params.tmin}"
        " --burst-factor {params.burst} --level {params.level} --csv {output.csv} --json {output.json}"
        " --ccdf {output.ccdf} --vars {output.vars} --table {output.table}"
        " {input.helbing} {input.steady} {input.evac} {input.silo} {input.fig2a} > {log} 2>&1"


# Q (steady runs) and the escape time (evac runs) against v0, one panel per desire mode.
rule social_figure:
    input:
        data="data/social.csv",
        script="figures/social.gp",
    output:
        pdf="figures/out/social_{what}.pdf",
        png="figures/out/social_{what}.png",
    wildcard_constraints:
        what="q|evac",
    params:
        args=lambda w, input, output: gp_args(
            datafile=input.data,
            what=w.what,
            aspects=" ".join(social_design.texts(SO["aspects"])),
            mus=" ".join(social_design.texts(SO["mu"])),
            reps=" ".join(SO["repulsion"]),
            desires=" ".join(SO["desire"]),
            widths=" ".join(social_design.texts(SO["D_over_d"])),
            plottitle="{} [{} profile, {} seed{} per point]".format(
                "Flow rate" if w.what == "q" else "Escape time", config["profile"],
                len(social_design.seeds(SO)), "s" if len(social_design.seeds(SO)) > 1 else "",
            ),
            pdf=output.pdf,
            png=output.png,
        ),
    log:
        "logs/figures/social_{what}.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "gnuplot {params.args} {input.script} > {log} 2>&1"


rule clogging_figure:
    input:
        data="data/clogging.csv",
        ccdf="data/clogging_ccdf.csv",
        script="figures/clogging.gp",
    output:
        pdf="figures/out/clogging.pdf",
        png="figures/out/clogging.png",
    params:
        args=lambda w, input, output: gp_args(
            datafile=input.data,
            ccdffile=input.ccdf,
            **social_design.clogging_panels(
                SO, HB_V0, SO_CLOG["fig2a"], sweeps.experiment(config, SO_CLOG["fig2a"]["experiment"])
            ),
            plottitle=f"Time lapses between exits [{config['profile']} profile]",
            pdf=output.pdf,
            png=output.png,
        ),
    log:
        "logs/figures/clogging.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "gnuplot {params.args} {input.script} > {log} 2>&1"
