"""The workflow's library: what every study of the pipeline shares (stdlib, PyYAML, numpy, scipy).

    config   a profile's config: config/base.yaml under an overlay (ci, quick, full)

The Snakefile puts workflow/ on sys.path; the scripts that import this package list its files as
inputs (workflow/rules/common.smk, `lib_inputs`), so a change here reruns what depends on it.
"""
