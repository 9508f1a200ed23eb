"""One study's analysis, run by Snakemake's `script:` directive (workflow/rules/studies.smk): the module
workflow/studies/<params.study>.py, its output to the rule's log."""

import contextlib
import importlib
import sys

sm = snakemake  # noqa: F821  (Snakemake's object, given to a script: directive)
sys.path.insert(0, sm.params.path)  # workflow/: the studies and the pipeline package
study = importlib.import_module(f"studies.{sm.params.study}")
with open(sm.log[0], "w") as log, contextlib.redirect_stdout(log), contextlib.redirect_stderr(log):
    study.analyse(sm.config, list(sm.input.summaries), sm.input.published, sm.output)
