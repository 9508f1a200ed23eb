"""tools/estimate_profile.py: the jobs of a dry run, the simulations rewritten to rerun, the estimate,
and a whole run on a synthetic dry run whose simulations are a stand-in binary."""
import contextlib
import io
import math
import os
import stat
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tools"))
import estimate_profile as ep  # noqa: E402

# Three jobs as `snakemake -n -p` prints them: a simulation with the resume branch and the chosen step,
# the same rule copying an identical run, and a rule without a simulation.
DRY = """Building DAG of jobs...
Job stats:
job        count
-------  -------
all            1

[Thu Dec 24 09:29:43 2026]
rule simulate:
    input: {bin}, scenes/granular_silo.yaml
    output: data/runs/fig2a/mu~0/D~3/seed~1/summary.json
    jobid: 7
    wildcards: exp=fig2a

if [ -n '' ]; then src=$(dirname ); exit 0; fi; ts=$(/usr/bin/python3 get.py data/timestep_choice.json fig2a 0); rc=2; if [ -f data/x/checkpoint.bin ]; then rc=0; {bin} run scenes/granular_silo.yaml --resume data/x --set contact.mu=0 $ts --seed 1 --quiet > logs/x.log 2>&1 || rc=$?; fi; if [ $rc -ne 2 ]; then exit $rc; fi; rm -f data/x/checkpoint.bin; {bin} run scenes/granular_silo.yaml --out data/x --set contact.mu=0 --set 'forces=[]' $ts --seed 1 --quiet >> logs/x.log 2>&1

[Thu Dec 24 09:29:43 2026]
rule simulate:
    output: data/runs/fig2b/size~mono/D~3/seed~1/summary.json
    jobid: 8

if [ -n 'data/runs/fig2a/mu~0.5/D~3/seed~1/summary.json' ]; then src=$(dirname data/runs/fig2a/mu~0.5/D~3/seed~1/summary.json); exit 0; fi; ts=''; {bin} run scenes/granular_silo.yaml --out data/y --seed 1 --quiet >> logs/y.log 2>&1

[Thu Dec 24 09:29:43 2026]
localrule paper:
    output: paper/paper.pdf
    jobid: 9

latexmk -pdf paper.tex > logs/paper.log 2>&1

[Thu Dec 24 09:29:43 2026]
rule helbing_run:
    output: data/runs/helbing/v0~1/seed~1/summary.json
    jobid: 10

rc=0; {bin} run scenes/helbing_room.yaml --out data/runs/helbing/v0~1/seed~1 --set driving.v0=1 --seed 1 --quiet > logs/h.log 2>&1 || rc=$?; test $rc -eq 0 -o $rc -eq 3

This was a dry-run (flag -n). The order of jobs does not reflect the order of execution.
"""


class EstimateProfile(unittest.TestCase):
    def test_the_simulate_jobs_are_told_apart_by_study(self):
        self.assertEqual(ep.study_of("simulate", "x run s.yaml --out data/runs/helbing/v0~1/seed~1 --seed 1"),
                         "simulate helbing")
        self.assertEqual(ep.study_of("simulate_long", "x run s.yaml --out data/crosscheck/silo/engine~box2d/D~5 --q"),
                         "simulate crosscheck")
        self.assertEqual(ep.study_of("paper", "latexmk --out data/runs/a/b"), "paper")

    def test_jobs_and_their_commands(self):
        jobs = ep.parse_dry_run(DRY.format(bin="build/exitflow"))
        self.assertEqual([r for r, _ in jobs], ["simulate", "simulate", "paper", "helbing_run"])
        self.assertTrue(jobs[2][1].startswith("latexmk -pdf"))

    def test_simulations_are_rewritten_to_rerun_into_a_folder(self):
        jobs = ep.parse_dry_run(DRY.format(bin="build/exitflow"))
        # the fresh run, not the resume branch; the step's shell variable dropped; quotes resolved
        self.assertEqual(ep.simulation(jobs[0][1]),
                         ["build/exitflow", "run", "scenes/granular_silo.yaml", "--set", "contact.mu=0", "--set",
                          "forces=[]", "--seed", "1", "--quiet", "--out", "{out}"])
        self.assertEqual(ep.simulation(jobs[1][1]), "copy")
        self.assertIsNone(ep.simulation(jobs[2][1]))
        self.assertEqual(ep.simulation(jobs[3][1])[-2:], ["--out", "{out}"])
        self.assertNotIn("data/runs/helbing/v0~1/seed~1", ep.simulation(jobs[3][1]))

    def test_estimate_and_its_error(self):
        est, se = ep.estimate([1.0, 3.0], 10)
        self.assertAlmostEqual(est, 20.0)
        # sd sqrt(2), sqrt(2 / 2 * 8 / 9) per job, x 10
        self.assertAlmostEqual(se, 10 * math.sqrt(2.0 / 2 * 8 / 9))
        self.assertEqual(ep.estimate([2.0, 2.0, 2.0], 3), (6.0, 0.0))  # the whole population: no error
        self.assertTrue(math.isnan(ep.estimate([2.0], 5)[1]))

    def test_the_same_seed_draws_the_same_runs_in_any_listing_order(self):
        # Snakemake's dry run lists the jobs in another order at every call
        by_rule = {"simulate": [["build/exitflow", "run", f"s{k}.yaml"] for k in range(40)],
                   "helbing_run": [["build/exitflow", "run", f"h{k}.yaml"] for k in range(7)]}
        first = ep.draw_sample(by_rule, 0.1, 3, seed=1)
        listed_again = {rule: list(reversed(sims)) for rule, sims in by_rule.items()}
        self.assertEqual(ep.draw_sample(listed_again, 0.1, 3, seed=1), first)
        self.assertEqual(sorted(r for r, _ in first), ["helbing_run"] * 3 + ["simulate"] * 4)
        self.assertNotEqual(ep.draw_sample(by_rule, 0.1, 3, seed=2), first)

    def test_a_whole_estimate_on_a_stand_in_binary(self):
        with tempfile.TemporaryDirectory() as d:
            binary = os.path.join(d, "exitflow")
            with open(binary, "w") as f:  # writes into --out, as the simulator does, and fails on no --out
                f.write('#!/bin/sh\nwhile [ $# -gt 0 ]; do [ "$1" = --out ] && mkdir -p "$2" && exit 0; shift; done\n'
                        'exit 1\n')
            os.chmod(binary, os.stat(binary).st_mode | stat.S_IEXEC)
            dry = os.path.join(d, "dry.txt")
            with open(dry, "w") as f:
                f.write(DRY.format(bin=binary))
            out = io.StringIO()
            with contextlib.redirect_stdout(out), contextlib.redirect_stderr(io.StringIO()):
                ep.main(["full", "--dry-run-file", dry, "--jobs", "1", "--cores", "2"])
            text = out.getvalue()
            self.assertRegex(text, r"\nsimulate\s+1\s+1\s")
            self.assertRegex(text, r"\nhelbing_run\s+1\s+1\s")
            self.assertIn("copies of identical runs, counted as 0 s: simulate 1", text)
            self.assertIn("not included (no simulation; not timed): paper 1", text)
            self.assertIn("on 2 cores about", text)

    def test_a_missing_binary_is_named(self):
        with tempfile.TemporaryDirectory() as d:
            dry = os.path.join(d, "dry.txt")
            with open(dry, "w") as f:
                f.write(DRY.format(bin=os.path.join(d, "nothing/exitflow")))
            with self.assertRaises(SystemExit) as e, contextlib.redirect_stderr(io.StringIO()):
                ep.main(["full", "--dry-run-file", dry])
            self.assertIn("nothing/exitflow is not built", str(e.exception.code))

    def test_bad_options_are_refused(self):
        for args in (["full", "--fraction", "0"], ["full", "--fraction", "1.5"], ["full", "--jobs", "0"]):
            with self.assertRaises(SystemExit), contextlib.redirect_stderr(io.StringIO()):
                ep.main(args)


if __name__ == "__main__":
    unittest.main()
