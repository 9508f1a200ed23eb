"""Nothing leaks: 1000 worlds (and 100 runs) of a tiny scene leave the process's memory as it was (issue 33)."""
import os

import numpy as np

from conftest import SILO, TINY


def rss_mb():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def use_a_world(exitflow):
    w = exitflow.World(SILO, set=TINY)
    w.step(20)
    arrays = [w.x, w.y, w.theta, w.vx, w.vy, w.omega, w.id, w.shape, w.active, w.exits, w.contacts()]
    assert sum(len(a) for a in arrays) > 0


def test_1000_worlds(exitflow):
    for _ in range(100):  # the allocator's pools, numpy's caches
        use_a_world(exitflow)
    before = rss_mb()
    for _ in range(1000):
        use_a_world(exitflow)
    grown = rss_mb() - before
    # (a World of this scene holds 16 kB (measured), so a World that is never freed grows it by 16 MB)
    print(f"RSS grew by {grown:.2f} MB")
    assert grown < 4, f"RSS grew by {grown:.1f} MB over 1000 worlds"


def test_100_runs_and_errors(exitflow):
    def once():
        r = exitflow.run(SILO, set=dict(TINY, **{"integration.t_end": 0.01}))
        assert np.asarray(r.exits).size == 0 and r.summary["status"] == "ok"
        try:
            exitflow.World(SILO, set={"contact.mu": -1})
        except ValueError:
            pass
    for _ in range(20):
        once()
    before = rss_mb()
    for _ in range(100):
        once()
    grown = rss_mb() - before
    assert grown < 2, f"RSS grew by {grown:.1f} MB over 100 runs"
