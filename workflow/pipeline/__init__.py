"""The workflow's library: what every study of the pipeline shares (stdlib, PyYAML, numpy, scipy).

    config   a profile's config: config/base.yaml under an overlay (ci, quick, full)
    runs     the run table: every simulation by its run directory, read by the one `simulate` rule
    deps     what a script imports from the workflow: the inputs its rule must list
    tex      TeX output: numbers, macro names, escaping, atomic writes

The Snakefile and the scripts put workflow/ on sys.path; every rule that runs a script lists the files
of this package it imports (workflow/rules/common.smk, `lib_of`), so a change here reruns what depends
on it (tests/python/test_deps.py).
"""
