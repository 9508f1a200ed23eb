# Movies of the flow (issue 12): paper/sections/movies.tex, the README's first picture.
#
#   build     the renderer in its own tree, {build.dir}-render: an edit of render/ then reruns the
#             movies only (one tree with the simulator would rerun every simulation, build.smk)
#   run       one short run per movie with frames every 1/fps s: data/runs/movies/<name>/ (frames/,
#             and frames.pvd for ParaView for the movies in movies.paraview)
#   render    figures/out/movies/<name>.{mp4,gif,png} and <name>.json (frames, ms per frame, sizes)
#   paper     paper/generated/movies_vars.tex (numbers) and movies_figure.tex (the posters)
#                                                                     workflow/scripts/movies_tex.py
#
# The movies: every variant of the table1 experiment in movies.table1 (its scene, its first exit
# width, the config's defaults and the variant's set, as in workflow/pipeline/sweeps.py, without its
# force and snapshot times) and, with movies.helbing, Helbing's room at desired speed v0 (the helbing
# block's scene and set, driving.g = v0 / tau). Config: the `movies:` block (config/schema.yaml);
# MV, MOVIE_BUILD, EXITFLOW_RENDER and movie_runs() are in workflow/rules/common.smk.
MOVIES = movie_runs()
for name, (scene, sets) in MOVIES.items():
    RUNS.add(f"data/runs/movies/{name}", Run(scene, sets, MV["seed"]))
MOVIE_OUTPUTS = [
    *expand("figures/out/movies/{movie}.{ext}", movie=list(MOVIES), ext=["mp4", "gif", "png"]),
    "paper/generated/movies_vars.tex",
    "paper/generated/movies_figure.tex",
]


wildcard_constraints:
    movie="|".join(re.escape(m) for m in MOVIES) or "(?!)",


rule build_render:
    input:
        sources("render", "cmake"),
    output:
        EXITFLOW_RENDER,
    params:
        build=lambda w: MOVIE_BUILD,
        generator=lambda w: cmake_generator(MOVIE_BUILD),
        type=config["build"]["type"],
    threads: config["build"]["jobs"]
    resources:
        mem_mb=2000,
        runtime=30,
    log:
        "logs/build/render.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "(cmake -S . -B {params.build} {params.generator} -DCMAKE_BUILD_TYPE={params.type} -DEXITFLOW_PARTS=render"
        " && cmake --build {params.build} -j{threads} --target exitflow-render) > {log} 2>&1 && touch {output}"


rule movie_render:
    input:
        run="data/runs/movies/{movie}/summary.json",
        render=EXITFLOW_RENDER,
    output:
        mp4="figures/out/movies/{movie}.mp4",
        gif="figures/out/movies/{movie}.gif",
        poster="figures/out/movies/{movie}.png",
        stats="figures/out/movies/{movie}.json",
    params:
        dir=lambda w, input: os.path.dirname(input.run),
        args=" ".join(
            [
                f"--start exit --duration {sweeps.fmt(MV['duration'])} --fps {sweeps.fmt(MV['fps'])}",
                f"--size {MV['size']} --color {MV['color']} --poster-at {sweeps.fmt(MV['poster'])}",
                f"--gif-frames {MV['gif']['frames']} --gif-size {MV['gif']['size']}",
                f"--gif-fps {sweeps.fmt(MV['gif']['fps'])}",
            ]
        ),
    threads: 1
    log:
        "logs/movies/{movie}/render.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{input.render} {params.dir} --mp4 {output.mp4} --gif {output.gif} --poster {output.poster}"
        " --stats {output.stats} {params.args} --title {wildcards.movie:q} > {log} 2>&1"


rule movies_tex:
    input:
        stats=expand("figures/out/movies/{movie}.json", movie=list(MOVIES)),
        script=f"{SCRIPTS}/movies_tex.py",
        lib=lib_of("movies_tex"),  # what it imports from the workflow (pipeline.deps)
    output:
        vars="paper/generated/movies_vars.tex",
        figure="paper/generated/movies_figure.tex",
    params:
        python=PYTHON,
        profile=config["profile"],
    log:
        "logs/movies/tex.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "{params.python} {input.script} --profile {params.profile} --vars {output.vars}"
        " --figure {output.figure} {input.stats} > {log} 2>&1"
