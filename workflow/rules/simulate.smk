# One rule for every simulation of the workflow: the run table RUNS (workflow/pipeline/runs.py), which
# each study fills with its run directories (the sweeps in common.smk, the other studies in their rule
# files). The simulator writes summary.json last, so summary.json is the output that marks a complete run
# directory.
#
# A run stopped by SIGTERM (SLURM's time limit) or SIGINT leaves DIR/checkpoint.bin and exit code 75,
# and so does a run killed outright once it has written a periodic checkpoint (measure.checkpoint_interval);
# when the job is run again it resumes from there (docs/outputs.md, "Checkpoints"). A checkpoint the
# simulator refuses (another exitflow version, exit code 2) is dropped and the run starts again, with the
# frames of the earlier attempt removed (a movie's renderer reads every frame in frames/).
# A run that an earlier one already simulates (RUNS.same: same program, scene keys with overrides, seed
# and step source) copies that run's files instead (summary.json last).
# A run whose `step` names an experiment value mapped in numerics.timestep runs at the steps per t_c of
# data/timestep_choice.json (`--set integration.steps_per_tc=N` after its other overrides;
# workflow/scripts/timestep_plan.py). A run of a study of stability (`unstable_is_result`) that goes
# unstable (exit code 3) is a result: its summary.json says so.
rule simulate:
    input:
        program=lambda w: PROGRAMS[run_of(w).program],
        scene=lambda w: run_of(w).scene,
        # the same simulation in an earlier run (RUNS.same): copied, not run again
        same=same_summary,
        # the step chosen by the time-step study, read at run time: the choice and its reader, or nothing
        timestep=timestep_inputs,
    output:
        "data/{run}/summary.json",
    wildcard_constraints:
        run="(runs|crosscheck)/.+",
    params:
        out=lambda w: f"data/{w.run}",
        timestep=lambda w, input: timestep_plan.step_shell(PYTHON, input.timestep, *(run_of(w).step or ("", ""))),
        sets=lambda w: sweeps.set_args(run_of(w).sets),
        options=lambda w: run_of(w).options(),
        ok=lambda w: "0 3" if run_of(w).unstable_is_result else "0",
    threads: 1
    resources:
        mem_mb=config["resources"]["simulate_mem_mb"],
        runtime=config["resources"]["simulate_runtime"],
    log:
        "logs/{run}.log",
    conda:
        "../envs/exitflow.yaml"
    shell:
        "if [ -n '{input.same}' ]; then src=$(dirname {input.same}); mkdir -p {params.out};"
        " for f in $src/*; do [ $(basename $f) = summary.json ] || cp -r $f {params.out}/; done;"
        " cp $src/summary.json {output}.tmp && mv {output}.tmp {output};"
        " echo \"the same simulation as $src: its files copied\" > {log}; exit 0; fi;"
        " {params.timestep} rc=2; if [ -f {params.out}/checkpoint.bin ]; then rc=0;"
        " {input.program} run {input.scene} --resume {params.out} {params.sets} $ts {params.options}"
        " --quiet > {log} 2>&1 || rc=$?; fi;"
        " if [ $rc -eq 2 ]; then rm -rf {params.out}/checkpoint.bin {params.out}/frames {params.out}/frames.pvd; rc=0;"
        " {input.program} run {input.scene} --out {params.out} {params.sets} $ts {params.options}"
        " --quiet >> {log} 2>&1 || rc=$?; fi;"
        " for ok in {params.ok}; do [ $rc -eq $ok ] && exit 0; done; exit $rc"


# Longest jobs first (issue 14). Snakemake starts the ready jobs of the highest rule priority first. A
# run of stadia costs about 4x a disk run per particle-step (docs/performance.md), so those runs (and the
# polygons') go first: started last, one long run would keep one core busy while the others idle at the
# end. Rule simulate_long is rule simulate for them; `ruleorder` gives it their runs. Which runs they are
# follows from the scene files and the overrides (Run.shaped), not from a list.
LONG_RUNS = [d[len("data/") :] for d in RUNS.long_directories()]


if LONG_RUNS:

    use rule simulate as simulate_long with:
        wildcard_constraints:
            run="|".join(re.escape(d) for d in LONG_RUNS),
        priority: 10

    ruleorder: simulate_long > simulate
