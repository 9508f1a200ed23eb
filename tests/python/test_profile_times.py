"""tools/profile_times.py: per-rule job times, busy share and tail, on a synthetic Snakemake log."""
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tools"))
import profile_times as pt  # noqa: E402

LOG = """Building DAG of jobs...
Using shell: /usr/bin/bash
Provided cores: 2
Select jobs to execute...

[Thu Dec 17 00:00:00 2026]
rule build:
    output: build/exitflow
    jobid: 3
    threads: 2

[Thu Dec 17 00:01:00 2026]
Finished job 3.
1 of 5 steps (20%) done
Select jobs to execute...

[Thu Dec 17 00:01:00 2026]
rule simulate:
    output: data/runs/a/summary.json
    jobid: 7
    wildcards: exp=a

[Thu Dec 17 00:01:00 2026]
rule simulate:
    output: data/runs/b/summary.json
    jobid: 8

[Thu Dec 17 00:01:30 2026]
Finished job 7.
2 of 5 steps (40%) done

[Thu Dec 17 00:01:40 2026]
Finished job 8.
3 of 5 steps (60%) done

[Thu Dec 17 00:01:40 2026]
localrule aggregate:
    jobid: 2

[Thu Dec 17 00:01:50 2026]
Finished job 2.
4 of 5 steps (80%) done

[Thu Dec 17 00:01:50 2026]
rule simulate:
    output: data/runs/c/summary.json
    jobid: 9
"""


class ProfileTimes(unittest.TestCase):
    def setUp(self):
        jobs, cores = pt.parse(LOG.splitlines(True))
        self.s = pt.summarise(jobs, cores)

    def test_per_rule_times(self):
        r = self.s["per_rule"]
        self.assertEqual(r["build"], {"jobs": 1, "seconds": 60.0, "longest": 60.0})
        self.assertEqual(r["simulate"], {"jobs": 2, "seconds": 70.0, "longest": 40.0})
        self.assertEqual(r["aggregate"], {"jobs": 1, "seconds": 10.0, "longest": 10.0})  # a localrule

    def test_wall_busy_and_tail(self):
        s = self.s
        self.assertEqual(s["cores"], 2)
        self.assertEqual(s["wall"], 110.0)  # 00:00:00 to the last finish, 00:01:50
        self.assertEqual(s["busy"], 140.0)  # job time: the build's 60 s once
        self.assertEqual(s["core_seconds"], 200.0)  # the build's two threads: 120 core-seconds
        self.assertIn("busy: 91 % of cores x wall", pt.report(s))  # 200 / (2 x 110)
        # The two-thread build, then two jobs at once (both cores busy) until 00:01:30, one after: a tail
        # of 20 s.
        self.assertEqual(s["tail"], 20.0)
        self.assertEqual(s["finished"], 4)
        self.assertEqual(s["running"], ["simulate"])  # job 9 never finished: listed, not counted

    def test_report_names_every_rule_and_the_running_job(self):
        text = pt.report(self.s, markdown=True)
        for name in ("build", "simulate", "aggregate"):
            self.assertIn(f"| {name} |", text)
        self.assertIn("still running when the log ends: 1 (simulate)", text)

    def test_top_folds_the_other_rules_into_one_row(self):
        text = pt.report(self.s, top=1)
        self.assertIn("simulate", text)
        self.assertIn("(2 other rules)", text)
        self.assertNotIn("aggregate ", text)

    def test_segments_add_up(self):
        # A run stopped while job 9 ran, then resumed: the second segment reruns job 9 (jobids restart).
        resumed = pt.summarise(*pt.parse(LOG.splitlines(True)[:6] + [
            "[Thu Dec 17 01:00:00 2026]\n", "rule simulate:\n", "    output: data/runs/c/summary.json\n",
            "    jobid: 1\n", "\n", "[Thu Dec 17 01:00:45 2026]\n", "Finished job 1.\n"]))
        s = pt.combine([self.s, resumed])
        self.assertEqual(s["wall"], 110.0 + 45.0)
        self.assertEqual(s["segments"], [110.0, 45.0])
        self.assertEqual(s["per_rule"]["simulate"], {"jobs": 3, "seconds": 115.0, "longest": 45.0})
        self.assertEqual(s["interrupted"], 1)
        self.assertEqual(s["running"], [])
        self.assertIn("segments: 2, walls 110, 45 s; jobs interrupted by a stop (rerun in the next segment): 1",
                      pt.report(s))
        other = dict(resumed, cores=4)
        with self.assertRaises(ValueError):
            pt.combine([self.s, other])

    def test_a_log_without_finished_jobs_is_refused(self):
        jobs, cores = pt.parse(LOG.splitlines(True)[:12])
        with self.assertRaises(ValueError):
            pt.summarise(jobs, cores)


if __name__ == "__main__":
    unittest.main()
