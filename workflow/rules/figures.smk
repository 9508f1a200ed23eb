# One gnuplot script per figure (figures/*.gp), given its paths with -e. Each writes a PDF (for
# the paper, pdfcairo) and a PNG (for the README, pngcairo) into figures/out/.
# (QVSD, qvsd_script(), gp_args() and qvsd_args() are defined in workflow/rules/common.smk.)


rule fit_curves:
    input:
        fit="data/{exp}_fit.csv",
        script=f"{SCRIPTS}/fit_curves.py",
        lib=lib_of("fit_curves"),  # what it imports from the workflow (pipeline.deps)
    output:
        "data/{exp}_fitcurves.csv",
    params:
        python=PYTHON,
    log:
        "logs/fit_curves/{exp}.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} {input.fit} {output} > {log} 2>&1"


rule figure_qvsd:
    input:
        data=lambda w: f"data/{QVSD[w.fig]}.csv",
        curves=lambda w: f"data/{QVSD[w.fig]}_fitcurves.csv",
        script=lambda w: qvsd_script(w.fig),
        lib="figures/lib/qvsd.gp",
    output:
        pdf="figures/out/{fig}.pdf",
        png="figures/out/{fig}.png",
    wildcard_constraints:
        fig="|".join(QVSD) if QVSD else "no-such-figure",
    params:
        args=qvsd_args,
    log:
        "logs/figures/{fig}.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "gnuplot {params.args} {input.script} > {log} 2>&1"


rule fig1_data:
    input:
        summary=sweeps.summaries(config, TABLE1, value=config["fig1"]["variant"], seed=config["fig1"]["seed"]),
        script=f"{SCRIPTS}/fig1.py",
        lib=lib_of("fig1"),  # what it imports from the workflow (pipeline.deps)
    output:
        shapes="data/fig1_shapes.dat",
        forces="data/fig1_forces.dat",
        walls="data/fig1_walls.dat",
        info="data/fig1_info.gp",
    params:
        python=PYTHON,
        k=config["fig1"]["snapshot"],
    log:
        "logs/figures/fig1_data.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} --snapshot {params.k} --shapes {output.shapes}"
        " --forces {output.forces} --walls {output.walls} --info {output.info}"
        " {input.summary} > {log} 2>&1"


rule fig1:
    input:
        shapes="data/fig1_shapes.dat",
        forces="data/fig1_forces.dat",
        walls="data/fig1_walls.dat",
        info="data/fig1_info.gp",
        script="figures/fig1.gp",
    output:
        pdf="figures/out/fig1.pdf",
        png="figures/out/fig1.png",
    params:
        args=lambda w, input, output: gp_args(
            shapes=input.shapes,
            forces=input.forces,
            walls=input.walls,
            info=input.info,
            pdf=output.pdf,
            png=output.png,
        ),
    log:
        "logs/figures/fig1.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "gnuplot {params.args} {input.script} > {log} 2>&1"


rule fig2d:
    input:
        cdf="data/forces_cdf.csv",
        bands="data/forces_bands.csv",
        script="figures/fig2d.gp",
    output:
        pdf="figures/out/fig2d.pdf",
        png="figures/out/fig2d.png",
    params:
        args=lambda w, input, output: gp_args(
            cdffile=input.cdf,
            bandfile=input.bands,
            variants=" ".join(sweeps.param_values(T1)),
            times=" ".join(
                sweeps.fmt(t)
                for t in (T1.get("set", {}) or {}).get("measure.force_times", [])
            ),
            profile=config["profile"],
            pdf=output.pdf,
            png=output.png,
        ),
    log:
        "logs/figures/fig2d.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "gnuplot {params.args} {input.script} > {log} 2>&1"


# How the exponent runs with the exit width (issue 30, item 1): the local slope d ln Q / d ln (D/d) of every
# fitted series between neighbouring widths (workflow/scripts/local_slopes.py), and its figure.
rule local_slopes:
    input:
        means=expand("data/{exp}.csv", exp=FITTED),
        fits=expand("data/{exp}_fit.json", exp=FITTED),
        script=f"{SCRIPTS}/local_slopes.py",
        lib=lib_of("local_slopes"),  # what it imports from the workflow (pipeline.deps)
    output:
        csv="data/local_slopes.csv",
        vars="paper/generated/local_slopes_vars.tex",
    params:
        python=PYTHON,
    log:
        "logs/local_slopes.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} --out {output.csv} --summary {output.vars} {input.means} > {log} 2>&1"


rule local_slopes_figure:
    input:
        data="data/local_slopes.csv",
        script="figures/local_slopes.gp",
    output:
        pdf="figures/out/local_slopes.pdf",
        png="figures/out/local_slopes.png",
    params:
        args=lambda w, input, output: gp_args(
            datafile=input.data,
            series=" ".join(f"{e}:{v}" for e in FITTED for v in sweeps.param_values(sweeps.experiment(config, e))),
            profile=config["profile"],
            pdf=output.pdf,
            png=output.png,
        ),
    log:
        "logs/figures/local_slopes.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "gnuplot {params.args} {input.script} > {log} 2>&1"
