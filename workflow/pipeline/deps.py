"""What a script of the workflow imports from the workflow itself: the files a rule that runs it must
list as inputs, so that changing any of them reruns exactly what depends on it (Snakemake sees only
inputs; a module imported but not listed would be invisible to it)."""

import ast
import os
import re

WORKFLOW = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
PLACES = [os.path.join(WORKFLOW, "scripts"), WORKFLOW]  # `import x` -> scripts/x.py; `import pipeline.x`


def _module_file(name):
    parts = name.split(".")
    for base in PLACES:
        for cand in (os.path.join(base, *parts) + ".py", os.path.join(base, *parts, "__init__.py")):
            if os.path.isfile(cand):
                return cand
    return None


def _imported_names(path):
    with open(path) as f:
        tree = ast.parse(f.read(), path)
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                yield a.name
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            yield node.module
            for a in node.names:  # `from pipeline import runs`: pipeline/runs.py
                yield f"{node.module}.{a.name}"


def imports(script):
    """The workflow's own files that `script` imports, directly or through each other (with a package's
    __init__.py), sorted, relative to the working directory; the script itself is not among them."""
    start = os.path.abspath(script)
    seen, todo = set(), [start]
    while todo:
        path = todo.pop()
        for name in _imported_names(path):
            parts = name.split(".")
            for i in range(1, len(parts) + 1):  # a package's __init__ runs before its module
                f = _module_file(".".join(parts[:i]))
                if f and f not in seen and f != start:
                    seen.add(f)
                    todo.append(f)
    return sorted(os.path.relpath(f) for f in seen)


def gnuplot_loads(script):
    """The files a gnuplot script loads (`load "figures/lib/x.gp"`), for its figure rule's inputs; none for a
    script that is not there (the rule's own input then says so, when the figure is asked for)."""
    if not os.path.isfile(script):
        return []
    with open(script) as f:
        return sorted(set(re.findall(r'^\s*load\s+"([^"]+)"', f.read(), re.M)))
