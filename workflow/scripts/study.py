"""One study's analysis, run by Snakemake's `script:` directive (workflow/rules/studies.smk): the module
workflow/studies/<params.study>.py, its output to the rule's log."""

import contextlib
import importlib
import sys

sm = snakemake  # noqa: F821  (Snakemake's object, given to a script: directive)
sys.path[:0] = sm.params.path  # workflow/ (the studies, the pipeline package) and workflow/scripts/
study = importlib.import_module(f"studies.{sm.params.study}")
with open(sm.log[0], "w") as log, contextlib.redirect_stdout(log), contextlib.redirect_stderr(log):
    study.analyse(sm.config, sm.input, sm.output)
