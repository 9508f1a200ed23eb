"""The workflow's library: what every study of the pipeline shares (stdlib, PyYAML, numpy, scipy).

    config   a profile's config: config/base.yaml under an overlay (ci, quick, full)
    runs     the run table: every simulation by its run directory, read by the one `simulate` rule
    sweeps   the config's experiments (the paper's sweeps) and their runs
    deps     what a script imports from the workflow: the inputs its rule must list
    results  the runs' results: one run reader, CSV writing
    stats    the statistics every verdict uses: Student t intervals, Welch, TOST, Holm
    tex      TeX output: numbers, macro names, escaping, atomic writes
    claims   the paper's claims C1-C8 judged, one module a claim (workflow/scripts/claims.py runs it)

The Snakefile and the scripts put workflow/ on sys.path; every rule that runs a script lists the files
of this package it imports (workflow/rules/common.smk, `lib_of`), so a change here reruns what depends
on it (tests/python/test_deps.py).
"""
