# The Box2D cross-check (issue 4; crosscheck/, paper/sections/crosscheck.tex).
#
#   simple cases   exitflow-box2d cases scenes/crosscheck -> data/crosscheck/cases.csv
#                  (closed form | exitflow | Box2D per case, both engines in one program)
#   disk silo      the same scene, exit widths and seeds in both engines:
#                  data/crosscheck/silo/engine~<exitflow|box2d>/D~<D/d>/seed~<s>/summary.json
#                  -> data/crosscheck/silo.csv (means), silo_runs.csv -> exitflow-fit per engine
#   paper          figures/out/crosscheck.{pdf,png}, paper/generated/crosscheck_{cases,silo,vars}.tex
#
# Config: the `crosscheck:` section (config/schema.yaml). Engines' settings: the scene file for both,
# crosscheck.box2d for Box2D's step and iterations.
CC = config["crosscheck"]
CC_ENGINES = ["exitflow", "box2d"]
CC_WIDTHS = [sweeps.fmt(x) for x in CC["D_over_d"]]
CC_SEEDS = list(range(1, CC["seeds"] + 1)) if isinstance(CC["seeds"], int) else list(CC["seeds"])
CC_RUNS = expand(
    "data/crosscheck/silo/engine~{engine}/D~{width}/seed~{seed}/summary.json",
    engine=CC_ENGINES,
    width=CC_WIDTHS,
    seed=CC_SEEDS,
)
# The probe: our engine with crosscheck.probe.set (a stiffer k_t) at its widths, same seeds.
CC_PROBE = CC.get("probe") or {"set": {}, "D_over_d": []}
CC_PROBE_RUNS = expand(
    "data/crosscheck/probe/engine~exitflow/D~{width}/seed~{seed}/summary.json",
    width=[sweeps.fmt(x) for x in CC_PROBE["D_over_d"]],
    seed=CC_SEEDS,
)
CC_BOX2D_ARGS = "--dt {dt} --velocity-iterations {velocity_iterations} --position-iterations {position_iterations}".format(
    **CC["box2d"]
)

# The disk silo in both engines at every width and seed (the config's overrides, then the probe's, then the
# exit width D = (D/d) d); the probe: our engine with the probe's overrides.
for sweep, engines, widths, extra in [("silo", CC_ENGINES, CC["D_over_d"], {}),
                                      ("probe", ["exitflow"], CC_PROBE["D_over_d"], CC_PROBE["set"])]:
    for engine in engines:
        for x in widths:
            for s in CC_SEEDS:
                RUNS.add(f"data/crosscheck/{sweep}/engine~{engine}/D~{sweeps.fmt(x)}/seed~{s}", Run(
                    CC["scene"], {**(CC.get("set") or {}), **extra, "bunker.exit_width": float(x) * float(CC["d"])},
                    s, program=engine, args=CC_BOX2D_ARGS if engine == "box2d" else ""))

CROSSCHECK_OUTPUTS = [
    "figures/out/crosscheck.pdf",
    "paper/generated/crosscheck_cases.tex",
    "paper/generated/crosscheck_silo.tex",
    "paper/generated/crosscheck_vars.tex",
]


rule crosscheck_cases:
    input:
        tool=rules.build.output.box2d,
        scenes=sorted(glob.glob(f"{CC['cases']}/*.yaml")),
    output:
        "data/crosscheck/cases.csv",
    params:
        dir=lambda w: CC["cases"],
        box2d=CC_BOX2D_ARGS,
    log:
        "logs/crosscheck/cases.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{input.tool} cases {params.dir} --out {output} {params.box2d} > {log} 2>&1"


rule crosscheck_aggregate:
    input:
        summaries=lambda w: CC_RUNS if w.sweep == "silo" else CC_PROBE_RUNS,
        script=f"{SCRIPTS}/crosscheck_aggregate.py",
        lib=lib_of("crosscheck_aggregate"),  # what it imports from the workflow (pipeline.deps)
    output:
        means="data/crosscheck/{sweep}.csv",
        runs="data/crosscheck/{sweep}_runs.csv",
    wildcard_constraints:
        sweep="silo|probe",
    params:
        python=PYTHON,
        d=CC["d"],
    log:
        "logs/crosscheck/aggregate_{sweep}.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} --d {params.d} --means {output.means} --runs {output.runs}"
        " {input.summaries} > {log} 2>&1"


# One fit per engine, on the exit widths where both engines have an open (not clogged) run.
rule crosscheck_fit:
    input:
        runs="data/crosscheck/silo_runs.csv",
        tool=rules.build.output.fit,
    output:
        json="data/crosscheck/silo_fit.json",
        csv="data/crosscheck/silo_fit.csv",
    params:
        boot=config["fit"]["bootstrap"],
        seed=config["fit"]["seed"],
    log:
        "logs/crosscheck/fit.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{input.tool} --in {input.runs} --json {output.json} --csv {output.csv} --group value"
        " --status-col fit_status --keep ok --bootstrap {params.boot} --seed {params.seed} > {log} 2>&1"


rule crosscheck_fitcurves:
    input:
        fit="data/crosscheck/silo_fit.csv",
        script=f"{SCRIPTS}/fit_curves.py",
        lib=lib_of("fit_curves"),  # what it imports from the workflow (pipeline.deps)
    output:
        "data/crosscheck/silo_fitcurves.csv",
    params:
        python=PYTHON,
    log:
        "logs/crosscheck/fitcurves.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} {input.fit} {output} > {log} 2>&1"


rule crosscheck_figure:
    input:
        data="data/crosscheck/silo.csv",
        curves="data/crosscheck/silo_fitcurves.csv",
        script="figures/crosscheck.gp",
        lib="figures/lib/qvsd.gp",
    output:
        pdf="figures/out/crosscheck.pdf",
        png="figures/out/crosscheck.png",
    params:
        args=lambda w, input, output: gp_args(
            datafile=input.data,
            curvefile=input.curves,
            series=" ".join(CC_ENGINES),
            label="engine",
            plottitle="Disk silo in both engines [{} profile, {} seed{} per point]".format(
                config["profile"], len(CC_SEEDS), "s" if len(CC_SEEDS) > 1 else ""
            ),
            pdf=output.pdf,
            png=output.png,
        ),
    log:
        "logs/figures/crosscheck.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "gnuplot {params.args} {input.script} > {log} 2>&1"


rule crosscheck_tex:
    input:
        cases="data/crosscheck/cases.csv",
        means="data/crosscheck/silo.csv",
        probe="data/crosscheck/probe.csv" if CC_PROBE_RUNS else [],
        fit="data/crosscheck/silo_fit.json",
        box2d=f"data/crosscheck/silo/engine~box2d/D~{CC_WIDTHS[-1]}/seed~{CC_SEEDS[0]}/summary.json",
        script=f"{SCRIPTS}/crosscheck_tex.py",
        lib=lib_of("crosscheck_tex"),  # what it imports from the workflow (pipeline.deps)
    output:
        cases="paper/generated/crosscheck_cases.tex",
        silo="paper/generated/crosscheck_silo.tex",
        vars="paper/generated/crosscheck_vars.tex",
    params:
        python=PYTHON,
        tol=CC["tolerance"],
        profile=config["profile"],
        probe=shlex.quote(" ".join(f"{k}={sweeps.fmt(v)}" for k, v in CC_PROBE["set"].items())),
    log:
        "logs/crosscheck/tex.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} --cases {input.cases} --means {input.means} --fit {input.fit}"
        " --probe '{input.probe}' --probe-set {params.probe}"
        " --box2d-summary {input.box2d} --tolerance {params.tol} --profile {params.profile}"
        " --cases-tex {output.cases} --silo-tex {output.silo} --vars {output.vars} > {log} 2>&1"
