"""workflow/pipeline/config.py: a profile is config/base.yaml under an overlay."""

import os
import sys
import unittest

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "workflow"))
from pipeline import config  # noqa: E402


class Merge(unittest.TestCase):
    def test_mappings_merge_values_replace_null_removes(self):
        base = {"a": 1, "m": {"x": 1, "y": [1, 2], "z": {"k": 1}}, "gone": {"p": 1}, "keep": 3}
        over = {"m": {"y": [3], "z": {"k2": 2}, "new": 4}, "gone": None, "a": {"now": "a map"}}
        out = config.merge(base, over)
        self.assertEqual(out, {"a": {"now": "a map"}, "m": {"x": 1, "y": [3], "z": {"k": 1, "k2": 2}, "new": 4},
                               "keep": 3})
        self.assertEqual(base["m"]["y"], [1, 2])  # neither input is changed
        self.assertEqual(over["m"]["y"], [3])

    def test_the_base_order_is_kept(self):
        out = config.merge({"c": {"s1": 1, "s2": 2, "s3": 3}}, {"c": {"s3": 30, "s0": 0, "s2": None}})
        self.assertEqual(list(out["c"].items()), [("s1", 1), ("s3", 30), ("s0", 0)])

    def test_null_inside_a_mapping_the_base_lacks(self):
        self.assertEqual(config.merge({}, {"m": {"a": None, "b": 1}}), {"m": {"b": 1}})


class Design(unittest.TestCase):
    def test_the_design_overlay_is_merged_last(self):
        import tempfile
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "design.yaml")
            with open(path, "w") as fh:
                fh.write("experiments: {fig2a: {seeds: 17}}\ndesign: {pilot: {commit: abc}}\n")
            out = config.with_design({"design_overlay": path, "experiments": {"fig2a": {"seeds": 2, "d": 0.36}}})
        self.assertEqual(out["experiments"]["fig2a"], {"seeds": 17, "d": 0.36})
        self.assertEqual(out["design"]["pilot"]["commit"], "abc")
        self.assertEqual(config.with_design({"a": 1}), {"a": 1})
        with self.assertRaises(SystemExit):
            config.with_design({"design_overlay": "/nonexistent/design.yaml"})


class Profiles(unittest.TestCase):
    def test_every_profile_loads_and_validates(self):
        from snakemake.utils import validate  # Debian's snakemake, the workflow's interpreter

        os.chdir(ROOT)
        for p in ("ci", "quick", "full"):
            c = config.load(f"config/{p}.yaml")
            self.assertEqual(c["profile"], p)
            validate(c, "config/schema.yaml")
            self.assertNotIn(None, _leaves(c), p)

    def test_the_profiles_differ_in_size_not_in_experiments(self):
        os.chdir(ROOT)
        names = {p: list(config.load(f"config/{p}.yaml")["experiments"]) for p in ("ci", "quick", "full")}
        self.assertEqual(names["ci"], names["quick"])
        self.assertEqual(names["quick"], names["full"])


def _leaves(d):
    for v in d.values():
        if isinstance(v, dict):
            yield from _leaves(v)
        else:
            yield v


if __name__ == "__main__":
    unittest.main()
