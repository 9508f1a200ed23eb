"""exitflow.run and exitflow.show give what the CLI gives, bit for bit (issue 33)."""
import json
import math

import numpy as np
import pytest

from conftest import ROOM, SHORT, SILO, cli, cli_sets, read_exits, same_bits

# summary.json's keys that are timings of this machine, not results.
TIMINGS = {"wall_seconds", "particle_steps_per_second", "stage_seconds"}


def results(summary):
    return {k: v for k, v in summary.items() if k not in TIMINGS}


def test_run_gives_the_clis_files(exitflow, tmp_path):
    # Python values in set= (a float, a list, a bool) and seed= against the CLI's --set texts and --seed.
    py_set = dict(SHORT, **{"contact.mu": 0.25, "measure.force_times": [3.5, 4.0], "bunker.reinject": True})
    cli_set = dict(SHORT, **{"contact.mu": "0.25", "measure.force_times": "[3.5, 4.0]", "bunker.reinject": "true"})
    cli("run", SILO, "--out", tmp_path / "cli", "--quiet", "--seed", 3, *cli_sets(cli_set))
    r = exitflow.run(SILO, out=tmp_path / "py", set=py_set, seed=3)
    for name in ["exits.csv", "scene.yaml", "walls.csv", "forces_0.csv", "forces_1.csv", "particle_forces_1.csv"]:
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    with open(tmp_path / "cli" / "summary.json") as f:
        cli_summary = json.load(f)
    with open(tmp_path / "py" / "summary.json") as f:
        py_summary = json.load(f)
    assert results(py_summary) == results(cli_summary)
    assert r.summary == py_summary  # the dict of summary.json
    assert r.status == "ok" and r.out == str(tmp_path / "py")
    assert len(r.exits) == cli_summary["exits"] > 20
    assert same_bits(r.exits, read_exits(tmp_path / "cli" / "exits.csv"))


def test_run_of_stadia_and_without_a_folder(exitflow, tmp_path):
    # Pedestrian stadia (their trigonometry, the shoulder torque), a temporary folder.
    sets = {"measure.transient": 0.5, "measure.window": 1.5}
    cli("run", ROOM, "--out", tmp_path / "cli", "--quiet", *cli_sets(sets))
    r = exitflow.run(ROOM, set=sets)
    assert r.out is None
    assert len(r.exits) > 5
    assert same_bits(r.exits, read_exits(tmp_path / "cli" / "exits.csv"))
    with open(tmp_path / "cli" / "summary.json") as f:
        assert results(r.summary) == results(json.load(f))


def test_threads_is_contact_threads(exitflow, tmp_path):
    # A short run only: two OpenMP threads on a loaded 2-core machine can take 20 times as long.
    sets = {"integration.t_end": 0.3}
    cli("run", SILO, "--out", tmp_path / "cli", "--quiet", "--set", "contact.threads=2", *cli_sets(sets))
    r = exitflow.run(SILO, out=tmp_path / "py", set=sets, threads=2)
    assert (tmp_path / "py" / "scene.yaml").read_bytes() == (tmp_path / "cli" / "scene.yaml").read_bytes()
    assert "threads: 2" in (tmp_path / "py" / "scene.yaml").read_text()
    one = exitflow.run(SILO, set=sets)
    assert r.summary["energy_final"] == one.summary["energy_final"] and r.summary["steps"] == one.summary["steps"]


def test_run_leaves_no_temporary_folder(exitflow, tmp_path, monkeypatch):
    monkeypatch.setenv("TMPDIR", str(tmp_path))
    exitflow.run(SILO, set={"particles.count": 20, "integration.t_end": 0.1})
    assert list(tmp_path.iterdir()) == []


def test_show_is_the_clis_json(exitflow):
    sets = {"driving.v0": math.inf, "measure.snapshot_times": [1, 2.5], "seed": 7}
    shown = exitflow.show(SILO, set=sets)
    printed = json.loads(cli("show", SILO, "--json", "--set", "driving.v0=.inf",
                             "--set", "measure.snapshot_times=[1, 2.5]", "--set", "seed=7").stdout)
    assert shown == printed
    # the same overrides as the CLI's strings, and seed= as --seed
    assert exitflow.show(SILO, set=["driving.v0=.inf", "measure.snapshot_times=[1, 2.5]"], seed=7) == printed
    values = {p["key"]: p for p in shown["parameters"]}
    assert values["driving.v0"]["value"] == ".inf" and values["seed"]["value"] == 7
    assert values["measure.snapshot_times"]["value"] == [1.0, 2.5]
    assert values["contact.k_n"]["unit"] == "N/m" and values["contact.k_n"]["doc"]
    derived = shown["derived"]
    assert derived["particles"] == 600 and 0 < derived["dt"] < derived["t_c"] and 0 < derived["restitution"] < 1


@pytest.mark.parametrize("key, value, text", [
    ("contact.mu", 0.1, "0.1"),  # the shortest text that reads back as the double, not 0.1000000000000000055...
    ("contact.mu", 0.1 + 0.2, "0.30000000000000004"),
    ("contact.mu", 1e-7, "1e-07"),
    ("contact.mu", np.float64(2.5), "2.5"),  # numpy's numbers are numbers
    ("measure.blocks", np.int64(3), "3"),
    ("measure.blocks", 3, "3"),
    ("bunker.reinject", False, "false"),
    ("contact.law", "helbing", "helbing"),  # a str is YAML text, as on the command line
    ("measure.force_times", (1, 2.5), "[1, 2.5]"),
])
def test_set_values_are_the_clis_texts(exitflow, key, value, text):
    assert exitflow.show(SILO, set={key: value}) == json.loads(cli("show", SILO, "--json", "--set", f"{key}={text}").stdout)
