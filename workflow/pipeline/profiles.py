"""The exit line's coarse-grained profiles of a run (measure.fields: exit; docs/outputs.md, "Fields") and
Janda, Zuriguel & Maza's forms fitted to them (PRL 108, 248001, 2012): what the studies of the flow rates
(workflow/studies/flowrates.py) and of obstacles (workflow/studies/obstacles/) read of a run.

    read_profile(summary.json)   -> (summary, resolved scene, fields.csv's columns as arrays)
    centre_fits(x, v, phi, R)    -> (v_c, relative rms residual of v, phi_c, 1/nu) on |x| < R:
        v(x) = v_c sqrt(1 - (x/R)^2) by linear least squares; phi(x) = phi_c (1 - (x/R)^2)^(1/nu) by scipy's
        curve_fit, 1/nu in [0, 10] (a flat profile has 1/nu -> 0), phi_c in [0, 1].
"""

import math
import os
import sys

import numpy as np
from scipy import optimize

from pipeline.results import get, read_run_files
from pipeline.tex import read_csv


def read_profile(path):
    """(summary, scene, rows of fields.csv as arrays by column) of one run."""
    s, scene, _, _ = read_run_files(path)
    fields = os.path.join(os.path.dirname(path), "fields.csv")
    if not os.path.isfile(fields) or get(scene, "measure.fields") != "exit":
        sys.exit(f"{os.path.dirname(path)} has no exit-line fields: set measure.fields: exit in the "
                 "config's defaults (config/base.yaml)")
    rows = read_csv(fields)
    return s, scene, {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def centre_fits(x, v, phi, R):
    """v_c, its relative rms residual, phi_c and 1/nu of the profiles on |x| < R."""
    inside = np.abs(x) < R
    s = np.sqrt(1 - (x[inside] / R) ** 2)
    vc = float(np.dot(v[inside], s) / np.dot(s, s))
    v_rms = float(np.sqrt(np.mean((v[inside] - vc * s) ** 2)) / vc) if vc > 0 else math.nan
    try:
        (pc, inv_nu), _ = optimize.curve_fit(lambda u, a, b: a * np.power(1 - u * u, b), x[inside] / R, phi[inside],
                                             p0=(max(phi[inside].max(), 1e-3), 0.5), bounds=([0, 0], [1, 10]))
    except (RuntimeError, ValueError):
        pc, inv_nu = float(phi[inside].max()), math.nan
    return vc, v_rms, float(pc), float(inv_nu)
