"""The studies of the pipeline, one module each: workflow/studies/<name>.py is the whole study but for its
gnuplot script, its paper section and its config block. workflow/rules/studies.smk makes the rules of every
study whose config block is present; adding a study edits no rule file and not the Snakefile.

A study module defines:
    BLOCK                 the key of its config block (the study is left out when the config lacks it)
    OUTPUTS               {name: path} of every file analyse writes (data/..., paper/generated/...), or
    outputs(config)       the same where the files depend on the config (the movies: one set per movie)
    runs(config)          [(run directory, Run)]: its simulations, made by the one simulate rule
    inputs(config)        {name: path or list of paths}: what else its analysis reads (optional; another
                          study's runs, say)
    programs(config)      {name: {"program": a key of pipeline.config.binaries, "args": [...], "output": path,
                          "inputs": [paths]}}: the other programs it runs (optional; a study program of study/,
                          the Box2D cases), each a job of its own; analyse finds their files as inputs.<name>,
                          and a figure may draw them
    analyse(config, inputs, out)
                          aggregate, judge and write its TeX: inputs.summaries are its runs' summary.json
                          in the order runs() gives them, inputs.published the path of
                          config/published.yaml, inputs.<name> those of inputs(config); out the outputs
                          by name (out.means, ...)
    figures(config)       {figure name: (gnuplot script, {gnuplot variable: a name of OUTPUTS or programs},
                          {variable: value})}: figures/out/<name>.pdf and .png, drawn with those variables
                          (the rule also lists the files the script loads, figures/lib/*.gp)
and its paper section is paper/sections/<name>.tex, which paper/generated/studies.tex inputs (among the
studies' sections of the paper) unless the module sets LISTED = False (paper/paper.tex then inputs it
where it belongs). A study of several parts is a package,
workflow/studies/<name>/, whose __init__.py defines the above.
"""

import importlib
import os
import pkgutil

HERE = os.path.dirname(os.path.abspath(__file__))


def path(name):
    """The file of study `name` (a module, or a package's __init__.py), relative to the repository."""
    package = os.path.join(HERE, name, "__init__.py")
    return os.path.relpath(package if os.path.isfile(package) else os.path.join(HERE, f"{name}.py"))


def names():
    return sorted(m.name for m in pkgutil.iter_modules([HERE]) if not m.name.startswith("_"))


def load(config):
    """{name: module} of the studies whose config block the config has, in name order."""
    out = {}
    for name in names():
        module = importlib.import_module(f"studies.{name}")
        if module.BLOCK in config:
            out[name] = module
    return out
