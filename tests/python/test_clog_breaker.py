"""Tests of the clog breaker's side of the workflow scripts: aggregate.py's Q (the flowing-state rate
where the run's measure.clog_break > 0, the plain one otherwise) and the clogging statistics' reading of clogs.csv (workflow/pipeline/clogging.py)
(a lapse cut short by a break is censored at the break; the time from the break to the next exit is
dropped).

    python3 -m unittest -v test_clog_breaker    (from tests/python; CTest: tests/python/CMakeLists.txt)
"""

import csv
import json
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

SCRIPTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "workflow", "scripts")
sys.path[:0] = [os.path.join(SCRIPTS, ".."), SCRIPTS]
from pipeline import clogging  # noqa: E402


def write_run(folder, exits, clog_break, summary, clogs=None):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "summary.json"), "w") as fh:
        json.dump(summary, fh)
    with open(os.path.join(folder, "scene.yaml"), "w") as fh:
        fh.write(f"bunker: {{settle_time: 1.0, exit_width: 1.08}}\nmeasure: {{clog_time: 10.0, clog_break: {clog_break}}}\n"
                 "particles: {diameter: 0.36}\nmodel: granular\n")
    with open(os.path.join(folder, "exits.csv"), "w") as fh:
        fh.write("t,id,x\n" + "".join(f"{t},{i},0\n" for i, t in enumerate(exits)))
    if clogs is not None:
        with open(os.path.join(folder, "clogs.csv"), "w") as fh:
            fh.write("start,break,removed\n" + "".join(f"{a},{b},5\n" for a, b in clogs))
    return os.path.join(folder, "summary.json")


def summary(q, qf, status="ok", clogs=0, clogged=0.0):
    return {"status": status, "clogged": status == "clogged", "flow_rate": q, "flow_rate_stderr": 0.1,
            "flow_rate_flowing": qf, "flow_rate_flowing_stderr": 0.2, "clogs_broken": clogs,
            "clogs_in_window": clogs, "clogged_time": clogged, "flowing_time": 10.0 - clogged,
            "exits_in_window": 10, "window_start": 2.0, "window_end": 12.0, "wall_seconds": 1.0,
            "sim_time": 12.1, "particles": 10, "restitution": 0.5, "t_c": 0.01, "dt": 1e-4,
            "version": "v", "scene_sha256": "h"}


class AggregateUsesTheFlowingRate(unittest.TestCase):
    def test_q_is_flowing_with_the_breaker_and_plain_without(self):
        with tempfile.TemporaryDirectory() as tmp:
            runs = os.path.join(tmp, "data", "runs", "e", "mu~0.5", "D~3")
            paths = [write_run(os.path.join(runs, "seed~1"), [3.0], 2.0, summary(4.0, 5.0, clogs=2, clogged=2.0)),
                     write_run(os.path.join(runs, "seed~2"), [3.0], 2.0, summary(6.0, 6.0)),
                     write_run(os.path.join(tmp, "data", "runs", "e", "mu~0.5", "D~4", "seed~1"), [3.0], 0.0,
                               summary(8.0, 9.0))]
            means, per_run = os.path.join(tmp, "m.csv"), os.path.join(tmp, "r.csv")
            subprocess.run([sys.executable, os.path.join(SCRIPTS, "aggregate.py"), "--experiment", "e",
                            "--profile", "t", "--d", "0.36", "--means", means, "--runs", per_run] +
                           [os.path.relpath(p, tmp) for p in paths], cwd=tmp, check=True, capture_output=True)
            with open(per_run) as fh:
                rows = list(csv.DictReader(fh))
            self.assertEqual([float(r["Q"]) for r in rows], [5.0, 6.0, 8.0])
            self.assertEqual([r["Q_kind"] for r in rows], ["flowing", "flowing", "plain"])
            self.assertEqual([float(r["Q_stderr"]) for r in rows], [0.2, 0.2, 0.1])
            with open(means) as fh:
                m = list(csv.DictReader(fh))
            self.assertAlmostEqual(float(m[0]["Q_mean"]), 5.5)
            self.assertEqual(int(m[0]["n_clogs"]), 2)
            self.assertAlmostEqual(float(m[0]["clogged_fraction"]), 0.1)
            self.assertAlmostEqual(float(m[1]["Q_mean"]), 8.0)


class CloggingReadsClogsCsv(unittest.TestCase):
    def test_a_broken_lapse_is_censored_at_its_break(self):
        with tempfile.TemporaryDirectory() as tmp:
            # times from the opening (1 s): exits 1, 1.5, 2 | clog [2, 4.1] broken, exit at 4.4 | 5; then a
            # clog [5, 7.1] broken, a second break at 9.2 without an exit between, exit at 9.5; the run
            # ends at a break 11.6, 2.1 s after the last exit
            exits = [2.0, 2.5, 3.0, 5.4, 6.0, 10.5]
            clogs = [(3.0, 5.1), (6.0, 8.1), (8.1, 10.2), (10.5, 12.6)]
            folder = os.path.join(tmp, "data", "runs", "x", "seed~1")
            r = clogging.read_run(write_run(folder, exits, 2.1, {"status": "ok", "sim_time": 12.6}, clogs))
            np.testing.assert_allclose(r["lapses"], [0.5, 0.5, 0.6])  # 2.5-2, 3-2.5, 6-5.4
            np.testing.assert_allclose(r["broken"], [2.1, 2.1])       # cut at 5.1 - 3 and 8.1 - 6
            self.assertAlmostEqual(r["censored"], 2.1)                # 12.6 - 10.5: the last lapse, broken
            # without clogs.csv the same exits are read as before
            os.remove(os.path.join(folder, "clogs.csv"))
            r0 = clogging.read_run(os.path.join(folder, "summary.json"))
            np.testing.assert_allclose(r0["lapses"], np.diff(np.array(exits) - 1.0))
            self.assertEqual(len(r0["broken"]), 0)
            res, _ = clogging.analyse("x", [r], 5, 5, 0.95, 1)
            self.assertEqual(res["n_lapses"], 3)
            self.assertEqual(res["n_censored"], 3)


if __name__ == "__main__":
    unittest.main()
