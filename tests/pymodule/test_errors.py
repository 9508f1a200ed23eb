"""Errors are Python exceptions with the CLI's messages (issue 33)."""
import pytest

from conftest import SHORT, SILO, cli


def cli_error(*args):
    """What the CLI prints on stderr, without its 'exitflow: ' prefix, and its exit code."""
    p = cli(*args, check=False)
    return p.stderr.strip().removeprefix("exitflow: "), p.returncode


@pytest.mark.parametrize("key, value, says", [
    ("contact.bogus", 1, "unknown key; allowed in 'contact': law, k_n"),
    ("contact.mu", -1, "contact.mu = -1: must be in [0, 10]"),
    ("measure.blocks", 3.5, "measure.blocks = 3.5: must be a whole number"),
    ("contact.law", "hooke", "contact.law = hooke: must be one of"),
])
def test_a_bad_key_raises_the_clis_message(exitflow, tmp_path, key, value, says):
    message, code = cli_error("run", SILO, "--out", tmp_path, "--set", f"{key}={value}")
    assert code == 2 and key in message and says in message and SILO in message
    for call in [lambda: exitflow.show(SILO, set={key: value}),
                 lambda: exitflow.World(SILO, set={key: value}),
                 lambda: exitflow.run(SILO, out=tmp_path / "py", set={key: value})]:
        with pytest.raises(ValueError) as e:
            call()
        assert str(e.value) == message


def test_other_errors(exitflow, tmp_path):
    with pytest.raises(FileNotFoundError, match="no_such.yaml"):
        exitflow.World(str(tmp_path / "no_such.yaml"))
    with pytest.raises(TypeError, match="contact.mu"):
        exitflow.show(SILO, set={"contact.mu": object()})
    with pytest.raises(TypeError):
        exitflow.show(SILO, set=[("contact.mu", 1)])
    with pytest.raises(ValueError, match="seed = -1"):
        exitflow.show(SILO, seed=-1)
    with pytest.raises(ValueError, match="integration.dt = 1: is above the stability limit"):
        exitflow.World(SILO, set={"integration.dt": 1})


# measure.max_overlap tiny: the first overlap of the settling pile stops the run.
UNSTABLE = dict(SHORT, **{"measure.max_overlap": 1e-9})


def test_an_unstable_world_raises_unstable_error(exitflow):
    w = exitflow.World(SILO, set=UNSTABLE)
    with pytest.raises(exitflow.UnstableError, match="reached .* of the smaller radius") as e:
        w.step(10000)
    assert isinstance(e.value, RuntimeError)
    assert e.value.step == w.steps < 10000 and e.value.time == w.time and 0 <= e.value.particle < 600
    assert e.value.result is None


def test_an_unstable_run_raises_unstable_error(exitflow, tmp_path):
    message, code = cli_error("run", SILO, "--out", tmp_path / "cli", "--quiet",
                              *[a for k, v in UNSTABLE.items() for a in ["--set", f"{k}={v}"]])
    assert code == 3
    with pytest.raises(exitflow.UnstableError) as e:
        exitflow.run(SILO, out=tmp_path / "py", set=UNSTABLE)
    assert str(e.value) == message
    r = e.value.result
    assert r.status == "unstable" and r.summary["status"] == "unstable" and r.summary["error"] == message
    assert (tmp_path / "py" / "summary.json").read_bytes() != b""
    assert e.value.step == r.summary["steps"]
