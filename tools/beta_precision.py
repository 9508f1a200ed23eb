#!/usr/bin/env python3
"""Predicted width of the 95 % interval of the free Beverloo exponent beta for a profile's design, from
another profile's measured errors (issue 15, item 3: "enough seeds and widths that the 95 % interval of
the free Beverloo beta is narrower than 0.2 in the full profile").

    /usr/bin/python3 tools/beta_precision.py [--data data] [--design config/full.yaml]
        [--flowing-fraction 3=0.75] [--fit pedexp/2=C,k,beta] [--experiments fig2a fig2b fig2c pedexp]

For every series of every experiment it reads the measured profile's runs (data/<exp>_runs.csv, the
runs with status ok) and its Beverloo fit Q = C (D/d - k)^beta (data/<exp>_fit.json), and models the
error of one run's Q as Poisson-like, var(Q) = F Q / T (T the run's flowing time, F a Fano factor of
the exits, the median over the measured widths of n s^2 T / Q with s the larger of the seeds' standard
error and the runs' block error, as aggregate.py's Q_err). For the design's widths, seeds and window
(its `defaults:` measure.window), the error of each mean is sqrt(F Q / (T n)) with T = window x the
flowing fraction at that width (--flowing-fraction D=f, measured with the clog breaker; 1 elsewhere),
and the covariance of (C, k, beta) is the inverse of the weighted least-squares Fisher matrix J^T W J at
the measured fit's parameters: the interval the fit would report (exitflow-fit's covariance interval,
Student t with N - 3 degrees of freedom) if the model holds (chi^2/dof near 1; a misfit widens it by
sqrt(chi^2/dof)). The bootstrap over seeds gives about the same width once there are several seeds per
width. The same prediction for the measured profile's own design is printed beside its fit's interval,
as a check of the noise model. Cost: the measured runs' mean simulator wall time per run, scaled by the
simulated time (settle + transient + window) of the design over that of the measured runs.
"""

import argparse
import csv
import json
import math
import os
import sys

import numpy as np
from scipy import stats

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "workflow", "scripts"))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "workflow"))
from pipeline import config as profiles  # noqa: E402  (config/base.yaml under an overlay)
from pipeline import sweeps  # noqa: E402


def beverloo_jacobian(x, C, k, beta):
    """dQ/d(C, k, beta) of Q = C (x - k)^beta at the widths x."""
    u = x - k
    q = C * u ** beta
    return np.column_stack([q / C, -beta * q / u, q * np.log(u)]), q


def beta_halfwidth(x, n, T, F, C, k, beta):
    """Half-width of the 95 % interval of beta (Student t, N - 3 dof) for means at widths x from n runs of
    flowing time T each."""
    J, q = beverloo_jacobian(np.asarray(x, float), C, k, beta)
    sigma2 = F * q / (np.asarray(T, float) * np.asarray(n, float))
    fisher = J.T @ (J / sigma2[:, None])
    cov = np.linalg.inv(fisher)
    dof = len(x) - 3
    return stats.t.ppf(0.975, dof) * math.sqrt(cov[2, 2]) if dof > 0 else math.inf


def read_runs(path):
    with open(path, newline="") as fh:
        return [r for r in csv.DictReader(fh) if r["status"] == "ok"]


def q_of(r):
    """The run's Q as the fits use it (aggregate.py's column Q; older files: flow_rate)."""
    return float(r["Q"] if r.get("Q") not in (None, "") else r["flow_rate"]), \
        float(r["Q_stderr"] if r.get("Q_stderr") not in (None, "") else r["flow_rate_stderr"])


def fano(rows):
    """Median over widths of n s^2 T / Q (s = max of the seeds' SE and the block error of the mean)."""
    by_x = {}
    for r in rows:
        by_x.setdefault(float(r["D_over_d"]), []).append(r)
    f = []
    for rs in by_x.values():
        q = np.array([q_of(r)[0] for r in rs])
        se_in = np.array([q_of(r)[1] for r in rs])
        T = np.array([float(r.get("flowing_time") or 0) or float(r["window_end"]) - float(r["window_start"]) for r in rs])
        n = len(rs)
        if n < 2 or q.mean() <= 0:
            continue
        s = max(q.std(ddof=1) / math.sqrt(n), math.sqrt(np.mean(se_in ** 2) / n))
        f.append(n * s * s * T.mean() / q.mean())
    return float(np.median(f)) if f else None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", default="data")
    ap.add_argument("--measured", default="config/quick.yaml", help="the profile whose runs are in --data")
    ap.add_argument("--design", default="config/full.yaml")
    ap.add_argument("--flowing-fraction", nargs="*", default=[], help="D/d=fraction of the window that flows")
    ap.add_argument("--fit", nargs="*", default=[],
                    help="EXP/SERIES=C,k,beta: parameters to use instead of the measured fit's")
    ap.add_argument("--experiments", nargs="*", default=["fig2a", "fig2b", "fig2c", "pedexp"])
    a = ap.parse_args()
    design = profiles.load(a.design)
    measured = profiles.load(a.measured)
    frac = {float(k): float(v) for k, v in (s.split("=") for s in a.flowing_fraction)}
    override = {k: tuple(float(v) for v in vs.split(",")) for k, vs in (s.split("=") for s in a.fit)}

    def sim_time(cfg, exp):
        sets = {**(cfg.get("defaults") or {}), **(exp.get("set") or {})}
        return 3.0 + float(sets.get("measure.transient", 10.0)) + float(sets.get("measure.window", 40.0))

    total = 0.0
    print(f"{'series':<14} {'fit beta':>8} {'k':>6} {'F':>5} {'measured: fit 95% width':>24} {'model':>6} "
          f"{'design: widths x seeds':>24} {'95% width':>9}")
    for name in a.experiments:
        with open(os.path.join(a.data, f"{name}_fit.json")) as fh:
            fits = [f for f in json.load(fh)["fits"] if f["model"] == "beverloo"]
        rows = read_runs(os.path.join(a.data, f"{name}_runs.csv"))
        exp_d, exp_m = design["experiments"][name], measured["experiments"][name]
        xs = [float(w) for w in exp_d["D_over_d"]]
        n_d = len(sweeps.seeds(exp_d))
        window = float({**(design.get("defaults") or {}), **(exp_d.get("set") or {})}.get("measure.window", 40.0))
        scale = sim_time(design, exp_d) / sim_time(measured, exp_m)
        # copies (same_run) are not simulated twice: fig2c's v0 = 6 is fig2b's mono
        copies = {"fig2c": ["6"]}.get(name, [])
        for fit in fits:
            series = [r for r in rows if r["value"] == fit["group"]]
            F = fano(series)
            if F is None or not fit["converged"]:
                print(f"{name}/{fit['group']}: no estimate (F {F}, converged {fit['converged']})")
                continue
            C, k, beta = fit["C"], fit["k"], fit["beta"]
            if f"{name}/{fit['group']}" in override:
                C, k, beta = override[f"{name}/{fit['group']}"]
            if k >= min(xs):
                print(f"{name + '/' + fit['group']:<14} {beta:8.3f} {k:6.2f}: k is not below the design's smallest "
                      f"width {min(xs):g} (give --fit {name}/{fit['group']}=C,k,beta)")
                continue
            xm = sorted({float(r["D_over_d"]) for r in series})
            nm = [sum(float(r["D_over_d"]) == x for r in series) for x in xm]
            Tm = [np.mean([float(r["window_end"]) - float(r["window_start"]) for r in series])] * len(xm)
            meas = fit["beta_ci_cov"][1] - fit["beta_ci_cov"][0]
            model_m = 2 * beta_halfwidth(xm, nm, Tm, F, C, k, beta)
            T = [window * frac.get(x, 1.0) for x in xs]
            width = 2 * beta_halfwidth(xs, [n_d] * len(xs), T, F, C, k, beta)
            print(f"{name + '/' + fit['group']:<14} {beta:8.3f} {k:6.2f} {F:5.2f} {meas:24.2f} {model_m:6.2f} "
                  f"{'%d x %d' % (len(xs), n_d):>24} {width:9.3f}")
        # cost: every series of the design (also those the measured profile lacks), copies not simulated
        wall = np.mean([float(r["wall_seconds"]) for r in rows]) * scale
        n_runs = sum(len(xs) * n_d for v in sweeps.param_values(exp_d) if v not in copies)
        total += n_runs * wall
        print(f"{name}: {n_runs} runs of about {wall:.1f} s: {n_runs * wall / 60:.1f} run-minutes")
    print(f"simulator time of these experiments in the design: {total / 60:.1f} run-minutes "
          f"({total / 120:.1f} min on 2 cores)")


if __name__ == "__main__":
    main()
