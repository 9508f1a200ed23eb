"""Forces on people with a column (workflow/studies/obstacles/loads.py) on synthetic runs: the force bands,
the door's loads, snapshots after a run's end, the Welch tests and the runs' design."""

import json
import math
import os
import sys
import tempfile
import unittest

import numpy as np

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(ROOT, "workflow"))
from studies.obstacles import loads  # noqa: E402

BANDS = {"safe": (0.0, 1e2), "in_danger": (1e2, 1e3), "severely_injured": (1e3, 1e4), "dead": (1e4, math.inf)}


def fake_run(folder, snapshots, sim_time, exits=(), n=None):
    """A run directory: summary.json, scene.yaml, exits.csv and, per snapshot k, [(id, x, y, f_sum)]."""
    os.makedirs(folder, exist_ok=True)
    n = n if n is not None else max(len(s) for s in snapshots)
    with open(os.path.join(folder, "summary.json"), "w") as fh:
        json.dump({"status": "ok", "particles": n, "sim_time": sim_time, "wall_seconds": 1.0}, fh)
    with open(os.path.join(folder, "scene.yaml"), "w") as fh:
        fh.write("bunker: {settle_time: 0.0}\n")
    with open(os.path.join(folder, "exits.csv"), "w") as fh:
        fh.write("t,id\n" + "".join(f"{t},{i}\n" for i, t in enumerate(exits)))
    for k, rows in enumerate(snapshots):
        with open(os.path.join(folder, f"particle_forces_{k}.csv"), "w") as fh:
            fh.write("t,id,f_sum,f_net\n" + "".join(f"1,{i},{f},0\n" for i, _, _, f in rows))
        with open(os.path.join(folder, f"snapshot_{k}.csv"), "w") as fh:
            fh.write("t,id,x,y,theta,r,half_length,sides\n" + "".join(f"1,{i},{x},{y},0,0.2,0,0\n" for i, x, y, _ in rows))
    return os.path.join(folder, "summary.json")


class Bands(unittest.TestCase):
    def test_each_value_falls_in_one_band(self):
        shares = loads.band_shares([0, 50, 100, 999, 1000, 5e4], BANDS)
        self.assertEqual(shares, {"safe": 2 / 6, "in_danger": 2 / 6, "severely_injured": 1 / 6, "dead": 1 / 6})
        self.assertAlmostEqual(sum(shares.values()), 1.0)

    def test_no_particles(self):
        self.assertTrue(all(math.isnan(v) for v in loads.band_shares([], BANDS).values()))


class Snapshots(unittest.TestCase):
    def test_the_door_is_a_radius_around_the_exit_centre(self):
        with tempfile.TemporaryDirectory() as d:
            fake_run(d, [[(1, 0.5, 0.5, 300.0), (2, 3.0, 1.0, 9000.0), (3, -1.0, 0.2, 50.0)]], 10.0)
            values, door = loads.snapshot_loads(d, 0, 1.5)
            self.assertEqual(sorted(values), [50.0, 300.0, 9000.0])
            self.assertEqual(sorted(door), [50.0, 300.0])   # |(3, 1)| > 1.5: not at the door
            self.assertIsNone(loads.snapshot_loads(d, 1, 1.5))

    def point(self, times, D=1.0, column=False, label="s"):
        return {"scene": "s", "label": label, "v0": None, "column": column, "seed": 1, "D": D, "times": times}

    def test_a_run_s_means_over_its_snapshots(self):
        with tempfile.TemporaryDirectory() as d:
            p = fake_run(d, [[(1, 0, 0.5, 50.0), (2, 0, 0.6, 500.0)], [(1, 0, 0.5, 2000.0), (2, 5, 5, 20000.0)]], 10.0)
            [r] = loads.read([self.point([2.0, 4.0])], [p], BANDS, 1.0, 0.9)
            self.assertAlmostEqual(r["share_safe"], 0.25)
            self.assertAlmostEqual(r["share_in_danger"], 0.25)
            self.assertAlmostEqual(r["share_severely_injured"], 0.25)
            self.assertAlmostEqual(r["share_dead"], 0.25)
            self.assertEqual(r["door_max"], 2000.0)   # 20 kN is far from the door
            self.assertEqual(r["snapshots"], 2)
            self.assertAlmostEqual(r["at_door"], 1.5)

    def test_a_snapshot_after_the_run_s_end_is_left_out(self):
        with tempfile.TemporaryDirectory() as d:
            p = fake_run(d, [[(1, 0, 0.5, 50.0)]], 3.0)
            [r] = loads.read([self.point([2.0, 4.0])], [p], BANDS, 1.0, 0.9)
            self.assertEqual(r["snapshots"], 1)

    def test_a_missing_snapshot_inside_the_run_is_an_error(self):
        with tempfile.TemporaryDirectory() as d:
            p = fake_run(d, [[(1, 0, 0.5, 50.0)]], 10.0)
            with self.assertRaises(SystemExit):
                loads.read([self.point([2.0, 4.0])], [p], BANDS, 1.0, 0.9)

    def test_helbing_s_tk_is_the_kth_exit(self):
        with tempfile.TemporaryDirectory() as d:
            p = fake_run(d, [[(i, 0, 0.5, 50.0) for i in range(10)]], 30.0, exits=[float(t) for t in range(1, 11)])
            pt = {**self.point([1.0]), "scene": "helbing"}
            [r] = loads.read([pt], [p], BANDS, 1.0, 0.9)
            self.assertEqual(r["Tk"], 9.0)   # k = ceil(0.9 x 10) = 9


class Summaries(unittest.TestCase):
    def rows(self, label, column, door):
        return [{"scene": "s", "label": label, "v0": None, "column": column, "seed": i, "door_max": x, "Tk": None,
                 "share_safe": 0.5, "share_in_danger": 0.3, "share_severely_injured": 0.2, "share_dead": 0.0}
                for i, x in enumerate(door)]

    def test_means_errors_and_the_welch_test(self):
        a, b = [5000.0, 5100.0, 4900.0, 5050.0], [3000.0, 3100.0, 2950.0, 3020.0]
        pts = loads.summarise(self.rows("s", False, a) + self.rows("s", True, b), BANDS)
        none, col = pts
        self.assertAlmostEqual(none["door_max"], np.mean(a))
        self.assertAlmostEqual(none["door_max_se"], np.std(a, ddof=1) / 2)
        self.assertAlmostEqual(none["share_risk"], 0.5)
        self.assertTrue(math.isnan(none["p_door_max"]))
        self.assertLess(col["p_door_max"], 1e-4)
        self.assertTrue(math.isnan(col["p_Tk"]))
        [w] = loads.wide(pts)
        self.assertEqual((w["n_none"], w["n_column"]), (4, 4))
        self.assertAlmostEqual(w["door_max_column"], np.mean(b))
        self.assertEqual(w["p_door_max"], col["p_door_max"])

    def test_no_difference_is_not_significant(self):
        rng = np.random.default_rng(3)
        a, b = list(rng.normal(5000, 100, 6)), list(rng.normal(5000, 100, 6))
        col = loads.summarise(self.rows("s", False, a) + self.rows("s", True, b), BANDS)[1]
        self.assertGreater(col["p_door_max"], 0.05)


class Design(unittest.TestCase):
    def config(self):
        return {"defaults": {},
                "experiments": {"pedexp": {"scene": "scenes/pedestrian_room_aspect2.yaml", "param": "aspect",
                                           "key": "particles.aspect_ratio", "values": [2.0], "d": 0.36, "seeds": 1,
                                           "D_over_d": [3], "set": {"measure.clog_break": 2.0}}},
                "helbing": {"scene": "scenes/helbing_room.yaml", "tau": 0.5, "set": {"measure.window": 900.0}},
                "obstacles": {"models": {"ped": {"experiment": "pedexp", "value": "2"}},
                              "loads": {"models": ["ped", "absent"], "D_over_d": 3, "seeds": 2, "snapshots": 4,
                                        "door": 1.5, "column": {"size": 1, "h": 1.5, "offset": 0.5},
                                        "helbing": {"v0": [5], "seeds": 1, "times": [10, 20]}}}}

    def test_both_arms_differ_only_by_the_column(self):
        os.chdir(ROOT)
        pts = loads.points(self.config())
        ped = [p for p in pts if p["scene"] == "ped"]
        hel = [p for p in pts if p["scene"] == "helbing"]
        self.assertEqual(len(ped), 4)   # 2 arms x 2 seeds; the absent model is left out
        self.assertEqual(len(hel), 2)
        none, col = ped[0]["run"].sets, ped[2]["run"].sets
        self.assertEqual({k: v for k, v in col.items() if k != "obstacles"}, none)
        ob = col["obstacles"][0]
        D = 3 * 0.36
        self.assertAlmostEqual(ob["radius"], D / 2)
        self.assertAlmostEqual(ob["h"], 1.5 * D)
        self.assertAlmostEqual(ob["offset"], 0.5 * D)
        # the pedestrian room's window (transient 10 s, window 40 s, the settle's 3 s) in 4 even snapshots
        self.assertEqual(none["measure.force_times"], [18.0, 28.0, 38.0, 48.0])
        self.assertEqual(none["measure.snapshot_times"], none["measure.force_times"])
        self.assertEqual(ped[2]["dir"], "data/runs/obstacles/loads/ped/D~3/column/seed~1")
        h = hel[1]["run"].sets
        self.assertEqual((h["driving.v0"], h["driving.g"]), (5, 10.0))
        self.assertEqual(h["measure.force_times"], [10, 20])
        self.assertAlmostEqual(h["obstacles"][0]["radius"], 0.5)   # the room's 1 m door


if __name__ == "__main__":
    unittest.main()
