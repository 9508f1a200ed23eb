# Aggregation of each experiment, power-law fits, force statistics and the claims C1-C8.
import json  # noqa: E402  (the claims rule passes config `precision:` as JSON)

# the full profile's design overlay (tools/design.py), if config/full.yaml names one: the claims table says
# what the full profile spends on each claim
with open("config/full.yaml") as _fh:
    FULL_DESIGN = (yaml.safe_load(_fh) or {}).get("design_overlay") or ""



rule aggregate:
    input:
        summaries=lambda w: sweeps.summaries(config, w.exp),
        script=f"{SCRIPTS}/aggregate.py",
        lib=lib_of("aggregate"),  # what it imports from the workflow (pipeline.deps)
    output:
        means="data/{exp}.csv",
        runs="data/{exp}_runs.csv",
    params:
        python=PYTHON,
        profile=config["profile"],
        d=lambda w: sweeps.experiment(config, w.exp).get("d", 0),
    log:
        "logs/aggregate/{exp}.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} --experiment {wildcards.exp} --profile {params.profile}"
        " --d {params.d} --means {output.means} --runs {output.runs} {input.summaries} > {log} 2>&1"


rule fit:
    input:
        runs="data/{exp}_runs.csv",
        tool=rules.build.output.fit,
    output:
        json="data/{exp}_fit.json",
        csv="data/{exp}_fit.csv",
    params:
        boot=config["fit"]["bootstrap"],
        seed=config["fit"]["seed"],
        fixed_beta=config["fit"]["fixed_beta"],
    log:
        "logs/fit/{exp}.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{input.tool} --in {input.runs} --json {output.json} --csv {output.csv} --y Q --yerr Q_stderr"
        " --bootstrap {params.boot} --seed {params.seed} --fixed-beta {params.fixed_beta} > {log} 2>&1"


rule forces:
    input:
        summaries=sweeps.summaries(config, TABLE1),
        published=PUBLISHED,
        script=f"{SCRIPTS}/forces.py",
        lib=lib_of("forces"),  # what it imports from the workflow (pipeline.deps)
    output:
        stats="data/forces.csv",
        cdf="data/forces_cdf.csv",
        bands="data/forces_bands.csv",
    params:
        python=PYTHON,
        seed=config["fig2d"]["seed"],
    log:
        "logs/forces.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} --published {input.published} --cdf-seed {params.seed}"
        " --stats {output.stats} --cdf {output.cdf} --bands {output.bands}"
        " {input.summaries} > {log} 2>&1"


rule claims:
    input:
        friction="data/{}.csv".format(config["claims"]["friction"]),
        friction_runs="data/{}_runs.csv".format(config["claims"]["friction"]),
        poly="data/{}.csv".format(config["claims"]["polydispersity"]),
        speed="data/{}.csv".format(config["claims"]["speed"]),
        speed_runs="data/{}_runs.csv".format(config["claims"]["speed"]),
        table1=f"data/{TABLE1}.csv",
        forces="data/forces.csv",
        # C8: faster-is-slower (workflow/studies/helbing.py, workflow/studies/social/)
        helbing_verdict="data/helbing_verdict.json",
        helbing_means="data/helbing.csv",
        social_verdict="data/social_verdict.json",
        fits=expand("data/{exp}_fit.json", exp=FITTED),
        means=expand("data/{exp}.csv", exp=FITTED),
        published=PUBLISHED,
        # what the full profile spends on each claim (its design overlay, tools/design.py), where it has one
        full_design=[p for p in [FULL_DESIGN] if p and os.path.exists(p)],
        script=f"{SCRIPTS}/claims.py",
        lib=lib_of("claims"),  # what it imports from the workflow (pipeline.deps)
    output:
        json="data/claims.json",
        tex="paper/generated/claims.tex",
        vars="paper/generated/claims_vars.tex",
        scorecard="paper/generated/scorecard.tex",
        precision="paper/generated/claims_precision.tex",
    params:
        python=PYTHON,
        pedestrian=config["claims"]["pedestrian"],
        sigmas=config["claims"]["sigmas"],
        majority=config["claims"]["majority"],
        similar=config["claims"]["similar"],
        max_interval=config["claims"]["max_interval"],
        alpha=config["claims"]["alpha"],
        precision=json.dumps(config["precision"]),  # the claims' precision targets (config `precision:`)
        design=json.dumps(config.get("design") or {}),  # where this profile's seeds come from (tools/design.py)
    log:
        "logs/claims.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} --friction {input.friction} --poly {input.poly}"
        " --friction-runs {input.friction_runs} --speed-runs {input.speed_runs}"
        " --speed {input.speed} --table1 {input.table1} --forces {input.forces}"
        " --helbing-verdict {input.helbing_verdict} --social-verdict {input.social_verdict}"
        " --helbing-means {input.helbing_means} --precision {params.precision:q} --design {params.design:q}"
        " --full-design '{input.full_design}'"
        " --pedestrian {params.pedestrian} --published {input.published}"
        " --sigmas {params.sigmas} --majority {params.majority} --similar {params.similar}"
        " --max-interval {params.max_interval} --alpha {params.alpha}"
        " --json {output.json} --tex {output.tex} --vars {output.vars}"
        " --scorecard {output.scorecard} --precision-table {output.precision}"
        " {input.fits} > {log} 2>&1"
