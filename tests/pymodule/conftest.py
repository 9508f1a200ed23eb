"""Shared helpers of the Python module's tests (tests/pymodule/CMakeLists.txt runs them with pytest).

CTest sets PYTHONPATH to build/python (the module), EXITFLOW to the CLI of the same build, and
EXITFLOW_SOURCE_DIR; run by hand:
    PYTHONPATH=build/python EXITFLOW=build/exitflow python3 -m pytest tests/pymodule
"""
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

SOURCE = Path(os.environ.get("EXITFLOW_SOURCE_DIR", Path(__file__).resolve().parents[2]))
CLI = os.environ.get("EXITFLOW", str(SOURCE / "build" / "exitflow"))
SILO = str(SOURCE / "scenes" / "granular_silo.yaml")
ROOM = str(SOURCE / "scenes" / "pedestrian_room_aspect2.yaml")
# A short discharge of the 600-disk silo: the lid opens at 3 s, exits from 3.3 s, the run ends at 4.5 s.
SHORT = {"measure.transient": 0.5, "measure.window": 1}
# A tiny silo, for tests that build many worlds.
TINY = {"particles.count": 20}


def cli_sets(sets):
    """--set arguments of the CLI for a dict of CLI texts."""
    args = []
    for k, v in sets.items():
        args += ["--set", f"{k}={v}"]
    return args


def cli(*args, check=True):
    """Runs the CLI; returns the CompletedProcess (text)."""
    return subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, check=check)


def read_exits(path):
    """exits.csv as the module's dtype (fmt writes the shortest text that reads back as the double)."""
    return np.loadtxt(path, delimiter=",", skiprows=1, ndmin=1,
                      dtype=np.dtype({"names": ["t", "id", "x"], "formats": ["<f8", "<i4", "<f8"],
                                      "offsets": [0, 8, 16], "itemsize": 24}))


def same_bits(a, b):
    """Every field of two structured arrays (or two arrays) is the same, bit for bit."""
    a, b = np.asarray(a), np.asarray(b)
    if a.shape != b.shape:
        return False
    names = a.dtype.names or [None]
    if (b.dtype.names or [None]) != names:
        return False
    for n in names:
        x, y = (np.ascontiguousarray(a if n is None else a[n]), np.ascontiguousarray(b if n is None else b[n]))
        if x.dtype != y.dtype or x.tobytes() != y.tobytes():
            return False
    return True


@pytest.fixture(scope="session")
def exitflow():
    import exitflow as module
    return module
