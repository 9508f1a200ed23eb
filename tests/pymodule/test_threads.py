"""World.step and run release the GIL: another Python thread runs while a world steps (issue 33)."""
import signal
import threading
import time

import numpy as np
import pytest

from conftest import SHORT, SILO


class Ticker(threading.Thread):
    """A Python thread that notes the time, over and over, until stopped."""

    def __init__(self):
        super().__init__(daemon=True)
        self.ticks, self.stop = [], False

    def run(self):
        while not self.stop:
            self.ticks.append(time.monotonic())
            time.sleep(0)

    def between(self, t0, t1):
        return sum(t0 < t < t1 for t in self.ticks)


def middle(t0, t1):
    """The middle 60 % of [t0, t1]: a thread that holds the GIL through a call lets none of it pass."""
    return t0 + 0.2 * (t1 - t0), t0 + 0.8 * (t1 - t0)


def stepping(call):
    ticker = Ticker()
    ticker.start()
    while not ticker.ticks:
        time.sleep(0.001)
    t0 = time.monotonic()
    call()
    t1 = time.monotonic()
    ticker.stop = True
    ticker.join()
    return t1 - t0, ticker.between(*middle(t0, t1))


def test_another_thread_runs_while_a_world_steps(exitflow):
    w = exitflow.World(SILO)
    seconds, ticks = stepping(lambda: w.step(20000))
    assert seconds > 0.1 and ticks > 10, (seconds, ticks)


def test_another_thread_runs_while_run_runs(exitflow):
    seconds, ticks = stepping(lambda: exitflow.run(SILO, set=SHORT))
    assert seconds > 0.1 and ticks > 10, (seconds, ticks)


def test_a_world_stepping_in_a_thread_refuses_the_others(exitflow):
    w = exitflow.World(SILO)
    t = threading.Thread(target=w.step, args=(20000,))
    t.start()
    time.sleep(0.05)
    assert t.is_alive()
    with pytest.raises(RuntimeError, match="stepping in another thread"):
        w.x
    with pytest.raises(RuntimeError, match="stepping in another thread"):
        w.step(1)
    t.join()
    assert w.steps == 20000 and len(w.x) == 600


def test_worlds_step_in_parallel_threads(exitflow):
    def final(seed):
        w = exitflow.World(SILO, set=SHORT, seed=seed)
        w.advance(3.6)
        return w

    worlds = {}
    threads = [threading.Thread(target=lambda s=s: worlds.__setitem__(s, final(s))) for s in (1, 2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for s in (1, 2):
        alone = final(s)
        assert len(alone.exits) > 0
        assert np.array_equal(worlds[s].exits, alone.exits) and worlds[s].x.tobytes() == alone.x.tobytes()


def test_ctrl_c_stops_step(exitflow):
    # A signal from outside (as Ctrl-C's SIGINT): a timer's SIGALRM, whose handler raises KeyboardInterrupt.
    def interrupt(*_):
        raise KeyboardInterrupt
    previous = signal.signal(signal.SIGALRM, interrupt)
    try:
        w = exitflow.World(SILO)
        signal.setitimer(signal.ITIMER_REAL, 0.3)
        t0 = time.monotonic()
        with pytest.raises(KeyboardInterrupt):
            w.step(2_000_000)  # a minute or more
        assert time.monotonic() - t0 < 2 and 0 < w.steps < 2_000_000
        w.step(10)  # still usable
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
