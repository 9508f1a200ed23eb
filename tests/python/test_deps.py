"""Nothing a rule's script imports from the workflow is hidden from Snakemake: in a dry run of the ci
profile, every job that runs workflow/scripts/X.py lists, among its inputs, every file of the workflow that
X imports (directly or through other modules), found here by the standard library's modulefinder, not by
workflow/pipeline/deps.py, which the rules use. Snakemake reruns a job whose input changed, so an edit of
any module then plans exactly its dependants."""

import modulefinder
import os
import re
import subprocess
import unittest

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
WORKFLOW = os.path.join(ROOT, "workflow")
SCRIPT = re.compile(r"workflow/scripts/(\w+)\.py")


def imported_files(script):
    """The workflow's files that `script` imports, by modulefinder (which follows imports statically)."""
    finder = modulefinder.ModuleFinder(path=[os.path.join(WORKFLOW, "scripts"), WORKFLOW])
    finder.run_script(script)
    out = set()
    for m in finder.modules.values():
        f = m.__file__
        if f and os.path.abspath(f).startswith(WORKFLOW + os.sep) and os.path.abspath(f) != os.path.abspath(script):
            out.add(os.path.relpath(os.path.abspath(f), ROOT))
    return out


def dry_run_jobs(profile="ci"):
    """(rule, inputs, shell commands) of every job of a dry run of the whole workflow."""
    # (not check=True: with a workflow running in this directory the dry run still lists every job, but
    # exits 1 after saying the directory cannot be locked; a broken workflow lists no job, caught below)
    p = subprocess.run(["snakemake", "-n", "-p", "--forceall", "--nolock", "--configfile", f"config/{profile}.yaml"],
                       cwd=ROOT, capture_output=True, text=True)
    text = p.stdout
    jobs, cur = [], None
    for line in text.splitlines():
        m = re.match(r"^(?:local)?rule (\w+):$", line)
        if m:
            cur = {"rule": m.group(1), "inputs": set(), "shell": []}
            jobs.append(cur)
        elif cur is not None and line.startswith("    input: "):
            cur["inputs"] = {x.strip() for x in line[len("    input: "):].split(",")}
        elif cur is not None and line and not line.startswith(" "):
            cur["shell"].append(line)
    return jobs


class HiddenImports(unittest.TestCase):
    def test_every_job_lists_what_its_script_imports(self):
        jobs = dry_run_jobs()
        checked, missing = set(), []
        cache = {}
        for job in jobs:
            for name in SCRIPT.findall(" ".join(job["shell"])):
                script = os.path.join(ROOT, "workflow", "scripts", f"{name}.py")
                if script not in cache:
                    cache[script] = imported_files(script)
                hidden = cache[script] - job["inputs"]
                if f"workflow/scripts/{name}.py" not in job["inputs"]:
                    hidden.add(f"workflow/scripts/{name}.py (the script itself)")
                if hidden:
                    missing.append(f"rule {job['rule']} runs {name}.py but does not list {sorted(hidden)}")
                checked.add(name)
            m = re.fullmatch(r"(\w+)_analyse", job["rule"])  # a study's analysis (workflow/rules/studies.smk)
            module = None
            for cand in (os.path.join(WORKFLOW, "studies", f"{m.group(1)}.py") if m else "",
                         os.path.join(WORKFLOW, "studies", m.group(1), "__init__.py") if m else ""):
                module = cand if os.path.isfile(cand) else module
            if module:
                hidden = (imported_files(module) | {os.path.relpath(module, ROOT)}) - job["inputs"]
                if hidden:
                    missing.append(f"rule {job['rule']} runs studies/{m.group(1)}.py but does not list {sorted(hidden)}")
                checked.add(f"studies.{m.group(1)}")
        self.assertGreater(len(checked), 20, f"only {sorted(checked)} were found in the dry run")
        self.assertIn("studies.helbing", checked)
        self.assertIn("studies.social", checked)
        self.assertEqual(missing, [], "\n".join(sorted(set(missing))))

    def test_the_finder_sees_the_library(self):
        # the check above rests on this: modulefinder follows scripts -> scripts and -> the package
        got = imported_files(os.path.join(WORKFLOW, "studies", "fidelity", "bunker_size.py"))
        self.assertIn("workflow/pipeline/runs.py", got)
        self.assertIn("workflow/pipeline/sweeps.py", got)
        self.assertIn("workflow/studies/fidelity/design.py", got)
        self.assertIn("workflow/pipeline/tex.py", got)


if __name__ == "__main__":
    unittest.main()
