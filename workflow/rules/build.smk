# The one build: configure the one CMake tree (Release) once and build the workflow's binaries in it. Its
# outputs are all the binaries the workflow runs; each rule that runs one takes it from this rule's
# outputs (rules.build.output.<name>), so Snakemake orders every run after the build and only one
# job ever configures the tree. An edit of any input reruns this rule (CMake recompiles only what
# the edit touches) and with it every job downstream of any of the binaries: with one rule,
# Snakemake cannot tell which binary an edit changed.
# Inputs: the top-level CMakeLists.txt and cmake/, and every file of sim/, analysis/, crosscheck/ and
# study/ except their tests/ folders. Only the binaries below are built (each output's file name is
# its CMake target): the tests and benchmarks are not needed by any job, and leaving them to
# `tools/test.sh` (same tree) takes 26 s off a fresh build on 2 cores (91 s instead of 117 s,
# measured at 56e35e5), on the path of every job. tests/ and bench/ are not inputs either, so editing
# a test or a benchmark does not rerun the simulations. A new tree is made with Ninja where it is
# installed (cmake_generator). (BUILD, the binaries' paths, sources() and cmake_generator() are in
# workflow/rules/common.smk.)


rule build:
    input:
        sources("sim", "analysis", "crosscheck", "study", "cmake"),
    output:
        exitflow=EXITFLOW,
        fit=EXITFLOW_FIT,
        box2d=EXITFLOW_BOX2D,
        collisions=NUMERICS_COLLISIONS,
        stability=NUMERICS_STABILITY,
    params:
        build=lambda w: BUILD,
        generator=lambda w: cmake_generator(BUILD),
        type=config["build"]["type"],
        targets=lambda w, output: " ".join(os.path.basename(f) for f in output),
    threads: config["build"]["jobs"]
    resources:
        mem_mb=4000,
        runtime=60,
    log:
        "logs/build/cmake.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "(cmake -S . -B {params.build} {params.generator} -DCMAKE_BUILD_TYPE={params.type}"
        " && cmake --build {params.build} -j{threads} --target {params.targets}) > {log} 2>&1"
        # CMake leaves a binary that the edit did not change as it was; older than the edited
        # input, it would make Snakemake rerun this rule every time.
        " && touch {output}"


# The movies' renderer (workflow/studies/movies.py) in its own tree, {build.dir}-render: an edit of render/
# then reruns the movies only (one tree with the simulator would rerun every simulation).
rule build_render:
    input:
        sources("render", "cmake"),
    output:
        pipeline.config.binaries(config)["render"],
    params:
        build=lambda w: f"{BUILD}-render",
        generator=lambda w: cmake_generator(f"{BUILD}-render"),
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
