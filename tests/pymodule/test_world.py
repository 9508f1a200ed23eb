"""exitflow.World: its steps are run()'s, its arrays have the right shapes, types, order and units,
contacts() has forces_K.csv's columns, checkpoint and resume go on bit for bit (issue 33)."""
import signal
import subprocess
import time

import numpy as np
import pytest

from conftest import CLI, ROOM, SHORT, SILO, TINY, cli_sets, same_bits

BODY_ARRAYS = ["x", "y", "theta", "vx", "vy", "omega"]


def state(w):
    return {name: getattr(w, name) for name in ["id", *BODY_ARRAYS, "shape", "active", "exits"]}


def same_state(a, b):
    return all(same_bits(a[k], b[k]) for k in a)


def test_step_to_the_end_is_run(exitflow):
    r = exitflow.run(SILO, set=SHORT, seed=2)
    w = exitflow.World(SILO, set=SHORT, seed=2)
    while w.steps < r.summary["steps"]:
        w.step(min(1000, r.summary["steps"] - w.steps))
    assert w.time == r.summary["sim_time"] and w.dt == r.summary["dt"]
    assert same_bits(w.exits, r.exits) and len(r.exits) > 20
    v = exitflow.World(SILO, set=SHORT, seed=2)
    v.advance(r.summary["sim_time"])  # to the same step
    assert v.steps == r.summary["steps"] and same_state(state(v), state(w))


@pytest.mark.parametrize("scene, sets", [
    (SILO, {}),
    # stadia, stored by cell (contact.sort_every: storage order is not id order)
    (ROOM, {"contact.sort_every": 1}),
])
def test_arrays_are_the_snapshot_in_id_order(exitflow, tmp_path, scene, sets):
    # A snapshot and a forces file at t = 2 s, against the arrays and contacts() after advance(2).
    t = 2.0
    sets = dict(sets, **{"integration.t_end": 2.1, "measure.snapshot_times": [t], "measure.force_times": [t]})
    subprocess.run([CLI, "run", scene, "--out", tmp_path, "--quiet", *cli_sets(
        {k: str(v) for k, v in sets.items()})], check=True, stdout=subprocess.DEVNULL)
    w = exitflow.World(scene, set=sets)
    w.advance(t)
    snap = np.genfromtxt(tmp_path / "snapshot_0.csv", delimiter=",", names=True)
    n = len(snap)
    assert len(w) == n
    assert w.time == snap["t"][0]
    assert np.array_equal(w.id, snap["id"]) and np.array_equal(w.id, np.arange(n))
    for name, column in [("x", "x"), ("y", "y"), ("theta", "theta")]:
        assert same_bits(getattr(w, name), snap[column]), name
    assert same_bits(w.shape["r"], snap["r"]) and same_bits(w.shape["half_length"], snap["half_length"])
    assert np.array_equal(w.shape["sides"], snap["sides"])
    # contacts(): the file's rows and columns; the same geometry (the forces differ by the dashpots'
    # velocity terms: the file takes them during the step).
    c = w.contacts()
    f = np.genfromtxt(tmp_path / "forces_0.csv", delimiter=",", names=True)
    assert c.dtype.names == f.dtype.names == ("t", "i", "j", "cx", "cy", "nx", "ny", "fn", "ft", "f")
    assert len(c) == len(f) > 100
    assert np.all(c["t"] == w.time)
    for k in ["i", "j"]:
        assert np.array_equal(c[k], f[k]), k
    for k in ["cx", "cy", "nx", "ny"]:
        assert same_bits(c[k], f[k]), k
    # (measured: at most 0.3 % and 0.7 % of the largest normal force, 0.07 % and 0.13 % in the median)
    assert np.abs(c["fn"] - f["fn"]).max() < 0.01 * np.abs(f["fn"]).max()
    assert np.all(c["f"] == np.hypot(c["fn"], c["ft"]))


def test_arrays_shapes_types_and_units(exitflow):
    w = exitflow.World(SILO, set={"particles.count": 100, "bunker.settle_time": 0.2})
    n = len(w)
    assert n == 100
    for name in BODY_ARRAYS:
        a = getattr(w, name)
        assert a.shape == (n,) and a.dtype == np.float64, name
    assert w.id.dtype == np.int32 and w.active.dtype == np.bool_ and w.active.all()
    assert w.shape.dtype.names == ("r", "half_length", "sides") and w.shape.shape == (n,)
    assert np.all(w.shape["r"] == 0.18) and np.all(w.shape["half_length"] == 0)  # m: diameter 0.36 m disks
    assert np.all(np.abs(w.x) < 6) and np.all((w.y > 0) & (w.y < 14))  # m: bunker 12 m x 14 m, exit at y = 0
    assert w.exits.dtype.names == ("t", "id", "x") and len(w.exits) == 0
    # Velocities in m/s and rad/s: the centred difference of positions over two steps of dt seconds.
    w.advance(1.0)
    x0, y0, th0 = w.x, w.y, w.theta
    w.step(1)
    vx, vy, om = w.vx, w.vy, w.omega
    w.step(1)
    dt = w.dt
    assert w.time == pytest.approx(w.steps * dt)
    moving = np.hypot(vx, vy) > 0.05
    assert moving.sum() > 10
    assert np.allclose((w.x - x0)[moving] / (2 * dt), vx[moving], rtol=0.02, atol=1e-3)
    assert np.allclose((w.y - y0)[moving] / (2 * dt), vy[moving], rtol=0.02, atol=1e-3)
    assert np.allclose((w.theta - th0) / (2 * dt), om, rtol=0.05, atol=1e-2)
    # The arrays are copies: writing to one changes nothing.
    x = w.x
    x[:] = 0
    assert not np.all(w.x == 0)


def test_checkpoint_and_resume(exitflow, tmp_path):
    sets = dict(SHORT, **{"contact.sort_every": 3})
    w = exitflow.World(SILO, set=sets)
    w.advance(3.2)  # the lid is open
    w.checkpoint(tmp_path / "w.ckpt")
    assert not (tmp_path / "w.ckpt.tmp").exists()
    w.step(700)
    v = exitflow.World.resume(tmp_path / "w.ckpt", set={"contact.threads": 2})
    assert v.time == pytest.approx(3.2, abs=v.dt)
    v.step(700)
    assert same_state(state(v), state(w)) and len(w.exits) > 0
    with pytest.raises(ValueError, match="another scene"):
        exitflow.World.resume(tmp_path / "w.ckpt", set={"contact.mu": 0.2})
    (tmp_path / "bad").write_bytes((tmp_path / "w.ckpt").read_bytes()[:-10])
    with pytest.raises(ValueError, match="truncated"):
        exitflow.World.resume(tmp_path / "bad")


def test_resume_an_interrupted_cli_run(exitflow, tmp_path):
    # `exitflow run` stopped by SIGTERM (exit 75, DIR/checkpoint.bin): World.resume(DIR) is its state.
    out = tmp_path / "run"
    p = subprocess.Popen([CLI, "run", SILO, "--out", out, "--quiet", "--set", "measure.checkpoint_interval=0.2"])
    while not (out / "checkpoint.bin").exists():  # wait for the first periodic checkpoint
        assert p.poll() is None
        time.sleep(0.01)
    p.send_signal(signal.SIGTERM)
    assert p.wait() == 75
    v = exitflow.World.resume(out)
    w = exitflow.World(SILO, set={"measure.checkpoint_interval": 0.2})
    w.step(v.steps)
    assert v.steps > 0 and same_state(state(v), state(w))
    v.step(100)
    w.step(100)
    assert same_state(state(v), state(w))
    with pytest.raises(ValueError, match="not a World's checkpoint"):
        exitflow.World.resume(out / "checkpoint.bin")


def test_tiny_world_steps(exitflow):
    w = exitflow.World(SILO, set=TINY)
    w.step(0)
    assert w.steps == 0 and w.time == 0
    w.step(10)
    assert w.steps == 10 and w.time == 10 * w.dt
    with pytest.raises(ValueError):
        w.step(-1)
    with pytest.raises(ValueError):
        w.advance(float("nan"))
    w.advance(0.0)  # already there
    assert w.steps == 10
