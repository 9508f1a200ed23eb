"""The run table (workflow/pipeline/runs.py) filled by the sweeps (workflow/scripts/sweeps.py): runs of
different experiments that simulate the same thing are found, and only those; the costly runs are known."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "workflow"))
from pipeline import sweeps  # noqa: E402
from pipeline.results import run_fields  # noqa: E402
from pipeline.runs import Run, Runs  # noqa: E402


def table(config):
    t = Runs()
    for e in config["experiments"]:
        for d, r in sweeps.runs(config, e):
            t.add(d, r)
    return t


class SameRun(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.scene = os.path.join(self.dir.name, "silo.yaml")
        with open(self.scene, "w") as f:
            f.write("kind: bunker\ndriving: {g: 1.0, v0: 6.0}\nparticles: {diameter: 0.36}\n")

    def tearDown(self):
        self.dir.cleanup()

    def config(self, v0_values, mono_set=None):
        return {"defaults": {"measure.window": 5.0}, "experiments": {
            "mono": {"scene": self.scene, "param": "size", "variants": {"mono": {"set": mono_set or {}}},
                     "d": 0.36, "D_over_d": [4, 5], "seeds": 2},
            "speed": {"scene": self.scene, "param": "v0", "key": "driving.v0", "values": v0_values,
                      "d": 0.36, "D_over_d": [4, 5], "seeds": 2},
        }}

    def test_the_scene_default_given_again_is_the_same_run(self):
        t = table(self.config([2, 6]))  # 6 (an int) is the scene's 6.0
        self.assertEqual(t.same("data/runs/speed/v0~6/D~5/seed~2"), "data/runs/mono/size~mono/D~5/seed~2")
        self.assertIsNone(t.same("data/runs/speed/v0~2/D~5/seed~2"))
        self.assertIsNone(t.same("data/runs/mono/size~mono/D~5/seed~2"), "the first is computed")

    def test_another_seed_width_or_key_is_another_run(self):
        c = self.config([6], mono_set={"contact.mu": 0.5})
        t = table(c)
        for d in sweeps.run_dirs(c, "speed"):
            self.assertIsNone(t.same(d), d)
        t = table(self.config([6]))
        self.assertNotEqual(t.same("data/runs/speed/v0~6/D~4/seed~1"), "data/runs/mono/size~mono/D~4/seed~2")
        self.assertNotEqual(t.same("data/runs/speed/v0~6/D~4/seed~1"), "data/runs/mono/size~mono/D~5/seed~1")

    def test_another_program_or_step_source_is_another_run(self):
        t = Runs()
        t.add("data/runs/a", Run(self.scene, {"contact.mu": 0.5}, 1))
        t.add("data/runs/b", Run(self.scene, {"contact.mu": 0.5}, 1, program="box2d"))
        t.add("data/runs/c", Run(self.scene, {"contact.mu": 0.5}, 1, step=("exp", "0.5")))
        t.add("data/runs/d", Run(self.scene, {"contact.mu": 0.5}, 1, unstable_is_result=True))
        self.assertIsNone(t.same("data/runs/b"))
        self.assertEqual(t.same("data/runs/c"), "data/runs/a", "no step source: the engine's step, as a's")
        self.assertEqual(t.same("data/runs/d"), "data/runs/a", "the same simulation, whatever its exit code means")
        t.step_source = lambda r: "model" if r.step else None
        self.assertIsNone(t.same("data/runs/c"), "a step chosen by the study is another simulation")

    def test_a_directory_holds_one_run(self):
        t = Runs()
        t.add("data/runs/a", Run(self.scene, {"contact.mu": 0.5}, 1))
        t.add("data/runs/a", Run(self.scene, {"contact.mu": 0.5}, 1))  # the same again: fine
        with self.assertRaisesRegex(ValueError, "data/runs/a: two different runs"):
            t.add("data/runs/a", Run(self.scene, {"contact.mu": 0.25}, 1))



class Shaped(unittest.TestCase):
    """Run.shaped: the runs that simulate stadia or polygons (scheduled first)."""

    def test_stadia_from_the_scene_file_or_an_override(self):
        with tempfile.TemporaryDirectory() as d:
            disks, stadia = os.path.join(d, "disks.yaml"), os.path.join(d, "stadia.yaml")
            with open(disks, "w") as f:
                f.write("particles: {diameter: 0.36}\n")
            with open(stadia, "w") as f:
                f.write("particles: {diameter: 0.36, aspect_ratio: 2.0}\n")
            sweep = {"param": "mu", "key": "contact.mu", "values": [0.5], "d": 0.36, "D_over_d": [4], "seeds": 1}
            c = {"experiments": {
                "disk": {**sweep, "scene": disks},
                "stadium": {**sweep, "scene": stadia},
                "aspect": {**sweep, "scene": disks, "key": "particles.aspect_ratio", "param": "a", "values": [1, 1.1]},
                "poly": {**sweep, "scene": disks, "set": {"particles.sides": 4}},
                "unit": {**sweep, "scene": stadia, "set": {"particles.aspect_ratio": 1}},
            }}
            got = {e: [r.shaped() for _, r in sweeps.runs(c, e)] for e in c["experiments"]}
            self.assertEqual(got, {"disk": [False], "stadium": [True], "aspect": [False, True], "poly": [True],
                                   "unit": [False]})



class Arguments(unittest.TestCase):
    def test_values_are_yaml_the_engine_reads_back(self):
        import yaml
        from pipeline.runs import fmt, set_args
        obstacle = {"shape": "disk", "h": 1.5, "radius": 0.4, "offset": 0.0}
        sets = {"obstacles": [obstacle], "driving.v0": float("inf"), "measure.force_times": [], "contact.mu": 0.5}
        for k, v in sets.items():
            self.assertEqual(yaml.safe_load(fmt(v)), v, k)
        self.assertIn("--set 'obstacles=[{shape: disk,h: 1.5,radius: 0.4,offset: 0}]'", set_args(sets))



class RunFields(unittest.TestCase):
    """pipeline.results.run_fields: a run's coordinates from its path."""

    def test_key_value_folders_and_the_seed(self):
        f = run_fields("data/runs/fig2a/mu~0.5/D~8/seed~3/summary.json")
        self.assertEqual(f, {"mu": "0.5", "D": "8", "seed": 3})

    def test_plain_folders_by_name(self):
        p = "data/runs/social/steady/a~2/mu~0.3/rep~none/paper/D~4/v0~1.5/seed~2/summary.json"
        f = run_fields(p, plain=("kind", "desire"))
        self.assertEqual((f["kind"], f["desire"], f["a"], f["v0"], f["seed"]), ("steady", "paper", "2", "1.5", 2))
        with self.assertRaises(SystemExit):
            run_fields("data/runs/social/silo/mu~0.3/D~4/seed~1/summary.json", plain=("kind", "desire"))
        with self.assertRaises(SystemExit):
            run_fields("data/runs/fig2a/mu~0.5/D~8/summary.json")


if __name__ == "__main__":
    unittest.main()
