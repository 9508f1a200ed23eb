"""Helbing, Farkas & Vicsek's escape-panic room (Nature 407, 487, 2000): "faster is slower", the
pipeline's external anchor, as one study (workflow/studies/__init__.py): its runs, their aggregate, the
verdict, the paper's numbers and table, and its figure. Config: the `helbing:` block (config/base.yaml and
the profiles; config/schema.yaml); Helbing's published statement: config/published.yaml,
helbing_escape_panic; the paper's section: paper/sections/helbing.tex; the figure: figures/helbing.gp.

Runs: one evacuation per (v0, seed) of helbing.scene, with driving.v0 = v0 and driving.g = v0 / tau (Helbing
keeps tau fixed) after the block's `set`; the config's `defaults:` do not apply (they would cut the evacuation
short). A run that went unstable (exit code 3) is a result: the aggregate counts it.

Escape times are seconds after the exit opened (bunker.settle_time of the run's scene.yaml; 0 in
scenes/helbing_room.yaml), read from the run's exits.csv:
    T_all   the time of the last exit, for runs in which every particle left
            (summary.json's evacuation_time, which this script checks against exits.csv)
    T_k     the time of the k-th exit, k = ceil(fraction N): Helbing's first 180 of 200 for N = 200
            and fraction 0.9; for runs with at least k exits (a run that clogged later counts)

runs:  one row per run: v0, g, seed, status, outcome, exits, k, T_k, T_all, ...
       outcome: evacuated (all left), clogged (no exit for measure.clog_time s), unstable, or
       timeout (the run reached the end of measure.window with particles left).
means: one row per v0 (config order):
    n_runs, n_evacuated, n_clogged, n_unstable, n_timeout
    k, n_Tk, Tk_mean, Tk_sd, Tk_lo, Tk_hi, Tk_min, Tk_max      over the runs with at least k exits
    n_Tall, Tall_mean, Tall_sd, Tall_lo, Tall_hi, ...           over the fully evacuated runs
    *_lo, *_hi: 95 % Student-t interval of the mean, mean -+ t(0.975, n-1) sd / sqrt(n) (n >= 2)
    wall_seconds (summed over runs), sim_time (mean), dt, particles, and the provenance:
    profile, git_commit, sim_version, scene_sha256 of every run (space separated).

data/helbing_runs.csv: one row per run: v0, g, seed, status, outcome, exits, k, T_k, T_all, ...
data/helbing.csv: one row per v0 (config order): the counts of each outcome, the statistics of T_k and T_all
(*_lo, *_hi: the Student-t interval of the mean at pipeline.stats.LEVEL), wall_seconds (summed), sim_time
(mean), dt, particles and the provenance (profile, git_commit, sim_version, every run's scene_sha256).
data/helbing_minimum.csv: one row per escape time: the position of its minimum between the grid points
(a parabola in ln v0, below), status, v0_min, its bootstrap interval v0_lo, v0_hi, the share of replicates
with a minimum in the window, the window; data/helbing_fit.csv: the parabolas over their windows (figure).

The criterion (CRITERION below; it is written into the JSON file) is judged for each escape time:
T_k, the time of the k-th exit, k = ceil(0.9 N) (Helbing's first 180 of 200), and T_all, the time of
the last exit, each a mean over the runs that got that far (data/helbing.csv). The one-sided Welch
test is scipy.stats.ttest_ind(at the largest v0, at the minimum, equal_var=False,
alternative="greater") on the runs' escape times; its p is reported whenever the minimum is not
the largest v0.
"""

import json
import math
import os
import sys

import numpy as np
import yaml

from pipeline.results import fnum, get, git_commit, read_run_files, run_fields, write_csv
from pipeline.runs import Run, fmt
from pipeline.stats import LEVEL, t_summary, welch
from pipeline.sweeps import seeds  # a block's seeds: n (1..n) or a list
from pipeline.tex import esc, f, fd, g, macro, num, p_is, read_csv, write

BLOCK = "helbing"
OUTPUTS = {
    "means": "data/helbing.csv",
    "runs": "data/helbing_runs.csv",
    "json": "data/helbing_verdict.json",
    "vars": "paper/generated/helbing_vars.tex",
    "table": "paper/generated/helbing_table.tex",
    "minimum": "data/helbing_minimum.csv",
    "fit": "data/helbing_fit.csv",
}


def sets(block, v0):
    """The overrides of one run at desired speed v0 (a number or its text in a run path): the block's
    `set`, then driving.v0 = v0 and driving.g = v0 / tau."""
    if isinstance(v0, str):
        v0 = next(v for v in block["v0"] if fmt(v) == v0)
    return {**(block.get("set") or {}), "driving.v0": v0, "driving.g": float(v0) / float(block["tau"])}


def runs(config):
    b = config[BLOCK]
    return [(f"data/runs/helbing/v0~{fmt(v0)}/seed~{s}", Run(b["scene"], sets(b, v0), s, unstable_is_result=True))
            for v0 in b["v0"] for s in seeds(b)]


def figures(config):
    """figure name -> (gnuplot script, its data as OUTPUTS names, its other gnuplot variables)."""
    b = config[BLOCK]
    n = len(seeds(b))
    with open(config["published"]) as fh:
        published_v0 = yaml.safe_load(fh)["helbing_escape_panic"]["v0_min"]
    title = "Escape time vs desired speed, tau = {} s [{} profile, {} seed{} per point]".format(
        fmt(b["tau"]), config["profile"], n, "s" if n > 1 else "")
    return {"helbing": ("figures/helbing.gp", {"datafile": "means", "runsfile": "runs", "fitfile": "fit",
                                              "minfile": "minimum"},
                        {"published_v0": published_v0, "level": 100 * LEVEL, "plottitle": title})}


# --- aggregate --------------------------------------------------------------------------------------

def read_run(path, tau, fraction):
    m = run_fields(path)
    if "v0" not in m:
        sys.exit(f"helbing: {path} is not data/runs/helbing/v0~V/seed~S/summary.json")
    folder = os.path.dirname(path)
    s, scene, times, _ = read_run_files(path)
    v0 = float(get(scene, "driving.v0"))
    g = float(get(scene, "driving.g"))
    if abs(v0 - float(m["v0"])) > 1e-12 or abs(g - v0 / tau) > 1e-9 * max(1.0, g):
        sys.exit(f"helbing: {folder}: scene has v0 = {v0}, g = {g}; expected v0 = {m['v0']}, "
                 f"g = v0 / {tau}")
    n = int(s["particles"])
    k = math.ceil(fraction * n - 1e-9)
    evac = s.get("evacuation_time")
    t_all = times[-1] if evac is not None else None
    if evac is not None and (len(times) != n or abs(t_all - float(evac)) > 1e-6):
        sys.exit(f"helbing: {folder}: evacuation_time {evac} but exits.csv has {len(times)} "
                 f"exits, the last at {times[-1] if times else None}")
    status = s.get("status", "missing")
    if evac is not None:
        outcome = "evacuated"
    elif status in ("clogged", "unstable"):
        outcome = status
    else:
        outcome = "timeout"
    return {
        "v0": m["v0"], "v0_value": v0, "g": g, "seed": int(m["seed"]), "status": status,
        "outcome": outcome, "particles": n, "exits": len(times), "k": k,
        "Tk": times[k - 1] if len(times) >= k else None, "Tall": t_all,
        "last_exit": times[-1] if times else None,
        "sim_time": s.get("sim_time"), "wall_seconds": s.get("wall_seconds"), "dt": s.get("dt"),
        "version": s.get("version", ""), "scene_sha256": s.get("scene_sha256", ""),
    }


def aggregate(summaries, tau, fraction, profile, out):
    runs = [read_run(p, tau, fraction) for p in summaries]
    run_cols = ["v0", "g", "seed", "status", "outcome", "particles", "exits", "k", "Tk", "Tall",
                "last_exit", "sim_time", "wall_seconds", "dt", "version", "scene_sha256"]
    write_csv(out.runs, run_cols, runs)

    commit = git_commit()
    groups = {}
    for r in runs:  # in the order of the inputs = the config's order of v0
        groups.setdefault(r["v0"], []).append(r)
    rows = []
    for v0, rs in groups.items():
        if len({r["k"] for r in rs}) != 1:
            sys.exit(f"helbing: v0 = {v0}: runs with different particle counts")
        tk = t_summary([r["Tk"] for r in rs if r["Tk"] is not None])
        ta = t_summary([r["Tall"] for r in rs if r["Tall"] is not None])
        row = {"v0": v0, "g": rs[0]["g"], "tau": tau, "n_runs": len(rs),
               **{f"n_{o}": sum(r["outcome"] == o for r in rs)
                  for o in ("evacuated", "clogged", "unstable", "timeout")},
               "particles": rs[0]["particles"], "k": rs[0]["k"]}
        for name, st in (("Tk", tk), ("Tall", ta)):
            row[f"n_{name}"] = st["n"]
            for key in ("mean", "sd", "lo", "hi", "min", "max"):
                row[f"{name}_{key}"] = st[key]
        row.update({
            "wall_seconds": sum(float(r["wall_seconds"] or 0) for r in rs),
            "sim_time": sum(float(r["sim_time"] or 0) for r in rs) / len(rs),
            "dt": rs[0]["dt"], "profile": profile, "git_commit": commit,
            "sim_version": rs[0]["version"], "scene_sha256": " ".join(r["scene_sha256"] for r in rs),
        })
        rows.append(row)
    write_csv(out.means, list(rows[0]), rows)
    for r in rows:
        print(f"v0 = {r['v0']}: {r['n_runs']} runs, {r['n_evacuated']} evacuated, "
              f"T_k = {fnum(r['Tk_mean'])} s (n = {r['n_Tk']}), T_all = {fnum(r['Tall_mean'])} s "
              f"(n = {r['n_Tall']})")
    print(f"helbing: {len(runs)} runs, {len(rows)} points -> {out.means}")


# --- verdict ----------------------------------------------------------------------------------------

MEASURES = {"Tk": "T_k", "Tall": "T_all"}
MIN_N = 2  # runs at each of the two speeds the test compares (and seeds per point) for a verdict
CRITERION = (
    "For each escape time (T_k, the time of the k-th exit with k = ceil({fraction:g} N), and T_all, the time of "
    "the last exit; each the mean over the runs that got that far): the minimum is the v0 of the "
    "smallest mean escape time. 'reproduced' when the minimum lies at an interior v0 (neither the "
    "smallest nor the largest of the sweep) and the escape time at the largest v0 is significantly "
    "larger than at the minimum (one-sided Welch t-test on the runs' escape times, p < {alpha:g}); "
    "'inconclusive' when the sweep has fewer than {min_n} seeds per point or fewer than {min_n} runs got that far "
    "at the minimum or at the largest v0; 'not reproduced' otherwise. Overall: 'reproduced' when both "
    "escape times are, 'inconclusive' when either is, otherwise 'not reproduced'. The minimum agrees "
    "with Helbing's v0 (published.yaml, helbing_escape_panic.v0_min) when that lies strictly between "
    "the grid values next to our minimum (beyond an end of the grid: open towards 0 or infinity). "
    "The minimum's position (it decides nothing above): the vertex of the least-squares parabola in ln v0 "
    "through the runs at the grid point of the smallest mean and its {neighbours} grid point(s) on each side, "
    "with the {level:g} % percentile interval of {replicates} bootstrap refits (the runs resampled within each "
    "v0); no position when the curvature is not positive, the vertex lies outside that window, or there are "
    "fewer than {min_n} seeds per point."
)


def judge(name, means, runs, alpha, seeds, published_v0):
    """The verdict for one escape time (name: Tk or Tall)."""
    grid = [num(r["v0"]) for r in means]
    texts = {num(r["v0"]): r["v0"] for r in means}
    mean = {num(r["v0"]): num(r[f"{name}_mean"]) for r in means}
    values = {v: [num(r[name]) for r in runs if num(r["v0"]) == v and math.isfinite(num(r[name]))]
              for v in grid}
    have = [v for v in grid if math.isfinite(mean[v])]
    out = {"measure": MEASURES[name], "v0_min": None, "mean_at_min": None, "n_at_min": 0,
           "v0_largest": max(grid), "mean_at_largest": mean[max(grid)] if have else None,
           "n_at_largest": len(values[max(grid)]), "interior": None, "welch_t": None,
           "p_one_sided": None, "verdict": "inconclusive", "reason": "",
           "published_v0_min": published_v0, "grid_neighbours": None, "agrees_with_published": None}
    if not have:
        out["reason"] = "no run got that far at any v0"
        return out
    vmin = min(have, key=lambda v: mean[v])
    order = sorted(grid)
    i = order.index(vmin)
    lower = order[i - 1] if i > 0 else None
    upper = order[i + 1] if i + 1 < len(order) else None
    interior = vmin not in (order[0], order[-1])
    out.update({"v0_min": vmin, "v0_min_text": texts[vmin], "mean_at_min": mean[vmin],
                "n_at_min": len(values[vmin]), "interior": interior, "grid_neighbours": [lower, upper],
                "agrees_with_published": (lower is None or lower < published_v0)
                and (upper is None or published_v0 < upper)})
    a, b = values[order[-1]], values[vmin]
    if vmin != order[-1] and len(a) >= 2 and len(b) >= 2:  # a t-test needs 2 values a side
        out["welch_t"], out["p_one_sided"] = welch(a, b, "greater")
    p = out["p_one_sided"]
    if seeds < MIN_N:
        out["reason"] = f"{seeds} seed per point (at least {MIN_N} are needed)"
        return out
    if len(a) < MIN_N or len(b) < MIN_N:
        out["reason"] = (f"fewer than {MIN_N} runs got that far at the minimum (n = {len(b)}) or at the largest "
                         f"v0 (n = {len(a)})")
        return out
    if not interior:
        out["verdict"] = "not reproduced"
        out["reason"] = "the minimum lies at an end of the v0 grid"
        return out
    if p is not None and math.isfinite(p) and p < alpha:
        out["verdict"] = "reproduced"
        out["reason"] = f"interior minimum, and the largest v0 is slower with p = {p:.3g} < {alpha:g}"
    else:
        out["verdict"] = "not reproduced"
        out["reason"] = f"interior minimum, but the largest v0 is not significantly slower (p = {p:.3g})"
    return out


# --- the minimum's position -------------------------------------------------------------------------
# A parabola in x = ln v0 (v0 in m/s) through the runs of the grid point of the smallest mean and of its
# `neighbours` grid points on each side (as far as the grid goes; points where no run got that far are
# not in the grid): ln v0, since the grid is about geometric (its windows about symmetric) and a fall as
# 1/v0 below the minimum with a rise as v0 above it is symmetric in ln v0 (a cosh). Its vertex is the
# position; the bootstrap resamples the runs within each v0 of the window (every v0 keeps its count)
# and refits. A replicate's position is the vertex where the curvature is positive and the vertex lies
# in the window, else the window's end where its parabola is lower (where the minimum would be); the
# interval is the percentile interval of these at pipeline.stats.LEVEL, open at an end of the window
# when at least (1 - LEVEL) / 2 of the replicates lie at that end.


def parabola(x, y):
    """Least-squares coefficients (c0, c1, c2) of y = c0 + c1 x + c2 x^2; y may be (points, replicates)."""
    return np.polynomial.polynomial.polyfit(x, y, 2)


def position(c, lo, hi):
    """The minimum of the parabolas c (3, ...) on [lo, hi]: (x, proper), proper where c2 > 0 and the
    vertex lies in [lo, hi]; else x is the end where the parabola is lower."""
    _, c1, c2 = c
    with np.errstate(divide="ignore", invalid="ignore"):
        vertex = np.where(c2 > 0, -c1 / (2 * c2), np.nan)
    proper = (c2 > 0) & (vertex >= lo) & (vertex <= hi)
    end = np.where(c1 * (hi - lo) + c2 * (hi * hi - lo * lo) < 0, hi, lo)  # T(hi) < T(lo): hi
    return np.where(proper, vertex, end), proper


def minimum(name, means, runs, seeds, published_v0, neighbours, replicates, seed):
    """The position of the minimum of one escape time (name: Tk or Tall) with its bootstrap interval."""
    grid = sorted(num(r["v0"]) for r in means)
    mean = {num(r["v0"]): num(r[f"{name}_mean"]) for r in means}
    have = [v for v in grid if math.isfinite(mean[v])]
    out = {"variable": "ln v0", "neighbours": neighbours, "status": "inconclusive", "reason": "",
           "window": None, "n_points": 0, "n_runs": 0, "coefficients": None, "v0_min": None,
           "T_at_min": None, "level": LEVEL, "interval": None, "interval_open": None,
           "replicates": replicates, "bootstrap_seed": seed, "proper_fraction": None,
           "contains_published": None}
    if seeds < MIN_N:
        out["reason"] = f"{seeds} seed per point (at least {MIN_N} are needed)"
        return out
    if not have:
        out["reason"] = "no run got that far at any v0"
        return out
    i = have.index(min(have, key=lambda v: mean[v]))
    window = have[max(0, i - neighbours):i + neighbours + 1]
    values = [[num(r[name]) for r in runs if num(r["v0"]) == v and math.isfinite(num(r[name]))]
              for v in window]
    out.update({"window": [window[0], window[-1]], "n_points": len(window), "n_runs": sum(map(len, values))})
    if len(window) < 3:
        out["status"] = "beyond the window"
        out["reason"] = (f"the smallest mean lies at an end of the grid, {len(window)} speeds in the window "
                         "(a parabola needs 3)")
        return out
    x = np.concatenate([np.full(len(vs), math.log(v)) for v, vs in zip(window, values)])
    lo, hi = math.log(window[0]), math.log(window[-1])
    c = parabola(x, np.concatenate(values))
    xmin, proper = position(c, lo, hi)
    out["coefficients"] = [float(a) for a in c]

    rng = np.random.default_rng(seed)
    boot = np.concatenate([np.asarray(vs)[rng.integers(0, len(vs), (len(vs), replicates))] for vs in values])
    xs, ok = position(parabola(x, boot), lo, hi)
    tail = (1 - LEVEL) / 2
    a, b = np.quantile(xs, [tail, 1 - tail])
    opened = [bool(np.mean(xs <= lo) >= tail), bool(np.mean(xs >= hi) >= tail)]
    out["proper_fraction"] = float(np.mean(ok))
    if c[2] <= 0:
        out.update({"status": "no minimum", "reason": "the fitted parabola's curvature is not positive"})
        return out
    if not proper:
        side = "below" if xmin <= lo else "above"
        out.update({"status": "beyond the window",
                    "reason": f"the fitted vertex lies {side} the window {window[0]:g}-{window[-1]:g} m/s"})
        return out
    v_lo, v_hi = math.exp(a), math.exp(b)
    out.update({"status": "minimum", "v0_min": math.exp(float(xmin)),
                "T_at_min": float(np.polynomial.polynomial.polyval(xmin, c)),
                "interval": [v_lo, v_hi], "interval_open": opened,
                "reason": f"vertex in the window {window[0]:g}-{window[-1]:g} m/s"})
    inside = v_lo <= published_v0 <= v_hi
    beyond_open = (published_v0 < v_lo and opened[0]) or (published_v0 > v_hi and opened[1])
    out["contains_published"] = True if inside else (None if beyond_open else False)
    return out


def overall(verdicts):
    if all(v == "reproduced" for v in verdicts):
        return "reproduced"
    if any(v == "inconclusive" for v in verdicts):
        return "inconclusive"
    return "not reproduced"


def position_text(p, published_v0):
    """The position of the minimum as a clause of the paper's text."""
    share = (f"a minimum inside the window in {fd(100 * p['proper_fraction'], 0)}\\,\\% of the replicates"
             if p["proper_fraction"] is not None else "")
    if p["status"] != "minimum":
        return f"no position: {esc(p['reason'])}" + (f" ({share})" if share else "")
    w, (lo, hi), (lo_open, hi_open) = p["window"], p["interval"], p["interval_open"]
    ends = (f"$\\le${f(lo)}" if lo_open else f(lo)) + ", " + (f"$\\ge${f(hi)}" if hi_open else f(hi))
    contains = {True: "contains", False: "does not contain", None: "may contain (beyond the window)"}
    return (f"the fitted minimum lies at $v_0 = {f(p['v0_min'])}$~m/s, {g(100 * p['level'])}\\,\\% interval "
            f"[{ends}]~m/s over the window {g(w[0])}--{g(w[1])}~m/s ({p['n_points']} speeds, {p['n_runs']} runs; "
            f"{share}), which {contains[p['contains_published']]} Helbing's {g(published_v0)}~m/s")


def sci(x):
    """A small number as LaTeX: 4.54e-05 -> \\ensuremath{4.5\\times10^{-5}}."""
    mant, exp = f"{x:.1e}".split("e")
    return f"\\ensuremath{{{mant}\\times10^{{{int(exp)}}}}}"


def listing(texts):
    """'0.8, 1.5, 3 and 5'."""
    return texts[0] if len(texts) == 1 else ", ".join(texts[:-1]) + " and " + texts[-1]


def interval(r, name):
    lo, hi = num(r[f"{name}_lo"]), num(r[f"{name}_hi"])
    return f"[{f(lo)}, {f(hi)}]" if math.isfinite(lo) else "--"


def table(means, k, minima):
    ci = f"{100 * LEVEL:g}\\,\\% interval"
    out = [r"% generated by workflow/studies/helbing.py -- do not edit",
           r"\begin{tabular}{@{}rrrrrrrrr@{}}",
           r"\toprule $v_0$ & $g$ & runs & evac. & clog. & \multicolumn{2}{c}{$T_{" + str(k) + r"}$ (s)} & "
           r"\multicolumn{2}{c}{$T_\mathrm{all}$ (s)} \\",
           r"(m/s) & (m/s$^2$) & & & & mean ($n$) & " + ci + r" & mean ($n$) & " + ci + r" \\ \midrule"]
    for r in means:
        v = num(r["v0"])
        cells = []
        for name in ("Tk", "Tall"):
            m = num(r[f"{name}_mean"])
            text = f"{f(m)} ({r[f'n_{name}']})" if math.isfinite(m) else f"-- ({r[f'n_{name}']})"
            if minima[name] == v:
                text = r"\textbf{" + text + "}"
            cells += [text, interval(r, name)]
        out.append(f"{esc(r['v0'])} & {num(r['g']):g} & {r['n_runs']} & {r['n_evacuated']} & "
                   f"{r['n_clogged']} & " + " & ".join(cells) + r" \\")
    out += [r"\bottomrule", r"\end{tabular}"]
    return "\n".join(out) + "\n"


def write_fit(results, out, samples=41):
    """data/helbing_minimum.csv (one row per escape time: the position, its interval, the window) and
    data/helbing_fit.csv (the fitted parabolas over their windows, `samples` points each, for the figure)."""
    rows, curve = [], []
    for name, r in results.items():
        p = r["position"]
        lo, hi = p["interval"] or [None, None]
        w = p["window"] or [None, None]
        rows.append({"measure": MEASURES[name], "status": p["status"], "v0_min": p["v0_min"],
                     "v0_lo": lo, "v0_hi": hi, "T_at_min": p["T_at_min"],
                     "proper_fraction": p["proper_fraction"], "window_lo": w[0], "window_hi": w[1],
                     "n_points": p["n_points"], "n_runs": p["n_runs"]})
        if p["coefficients"] is not None:
            for x in np.linspace(math.log(w[0]), math.log(w[1]), samples):
                t = float(np.polynomial.polynomial.polyval(x, p["coefficients"]))
                curve.append({"v0": math.exp(x), "Tk": t if name == "Tk" else None,
                              "Tall": t if name == "Tall" else None})
    write_csv(out.minimum, list(rows[0]), rows)
    write_csv(out.fit, ["v0", "Tk", "Tall"], curve)


def verdict(summaries, published, alpha, tau, fraction, seeds, fit, profile, out):
    means, runs = read_csv(out.means), read_csv(out.runs)
    with open(published) as fh:
        pub = yaml.safe_load(fh)["helbing_escape_panic"]
    with open(summaries[0]) as fh:
        first = json.load(fh)
    with open(os.path.join(os.path.dirname(summaries[0]), "scene.yaml")) as fh:
        scene = yaml.safe_load(fh)
    pv0 = float(pub["v0_min"])
    k = int(means[0]["k"])
    n = int(means[0]["particles"])

    results = {name: judge(name, means, runs, alpha, seeds, pv0) for name in MEASURES}
    for name, r in results.items():
        r["position"] = minimum(name, means, runs, seeds, pv0, fit["neighbours"], fit["replicates"], fit["seed"])
    doc = {
        "criterion": CRITERION.format(fraction=fraction, alpha=alpha, min_n=MIN_N, level=100 * LEVEL, **fit),
        "minimum": fit,
        "profile": profile, "alpha": alpha, "fraction": fraction, "tau": tau,
        "seeds_per_point": seeds,
        "particles": n, "k": k, "v0": [num(r["v0"]) for r in means],
        "published": {"v0_min": pv0, "source": pub["source"], "statement": pub["statement"],
                      "where": pub.get("where", "")},
        "measures": {MEASURES[name]: r for name, r in results.items()},
        "verdict": overall([r["verdict"] for r in results.values()]),
    }
    os.makedirs(os.path.dirname(out.json) or ".", exist_ok=True)
    with open(out.json + ".tmp", "w") as fh:
        json.dump(doc, fh, indent=2)
        fh.write("\n")
    os.replace(out.json + ".tmp", out.json)

    # The paper's numbers: setup (resolved scene of the first run, the config), results, Helbing's.
    setup = pub.get("setup", {})
    integ = pub.get("integration", {})
    rng, B = float(get(scene, "social.range")), float(get(scene, "social.B"))
    v0_texts = [r["v0"] for r in means]
    m = [
        "% generated by workflow/studies/helbing.py -- do not edit",
        macro("HbN", n), macro("HbK", k),
        macro("HbFraction", fd(100 * k / n, 0)),
        macro("HbRoomW", g(float(get(scene, "bunker.width")))),
        macro("HbRoomH", g(float(get(scene, "bunker.height")))),
        macro("HbDoor", g(float(get(scene, "bunker.exit_width")))),
        macro("HbRadiusLo", g(float(get(scene, "particles.diameter_min")) / 2)),
        macro("HbRadiusHi", g(float(get(scene, "particles.diameter_max")) / 2)),
        macro("HbMass", g(float(get(scene, "particles.mass")))),
        macro("HbA", g(float(get(scene, "social.A")))), macro("HbB", g(B)),
        macro("HbRange", g(rng)), macro("HbTruncation", sci(math.exp(-rng / B))),
        macro("HbKBody", g(float(get(scene, "contact.k_body")))),
        macro("HbKappa", g(float(get(scene, "contact.kappa")))),
        macro("HbNoise", g(float(get(scene, "driving.noise")))),
        macro("HbTargetDepth", g(float(get(scene, "pedestrian.target_depth")))),
        macro("HbClogTime", g(float(get(scene, "measure.clog_time")))),
        macro("HbWindow", g(float(get(scene, "measure.transient")) + float(get(scene, "measure.window")))),
        macro("HbSettle", g(float(get(scene, "bunker.settle_time")))),
        macro("HbMinRuns", MIN_N), macro("HbLevel", g(100 * LEVEL)),
        macro("HbStepsPerTc", g(get(scene, "integration.steps_per_tc"))),
        macro("HbScheme", esc(get(scene, "integration.scheme"))),
        macro("HbDtMs", f(1e3 * float(first["dt"]))), macro("HbTcMs", f(1e3 * float(first["t_c"]))),
        macro("HbTau", g(tau)), macro("HbVZeroList", listing(v0_texts)),
        macro("HbVZeroLo", v0_texts[0]), macro("HbVZeroHi", v0_texts[-1]),
        macro("HbSeeds", seeds), macro("HbRuns", len(runs)), macro("HbAlpha", g(alpha)),
        macro("HbNEvacuated", sum(int(r["n_evacuated"]) for r in means)),
        macro("HbNClogged", sum(int(r["n_clogged"]) for r in means)),
        macro("HbNUnstable", sum(int(r["n_unstable"]) for r in means)),
        macro("HbNTimeout", sum(int(r["n_timeout"]) for r in means)),
        macro("HbWallMin", fd(sum(num(r["wall_seconds"]) for r in means) / 60, 1)),
        macro("HbVerdict", doc["verdict"]),
        macro("HbFitNeighbours", fit["neighbours"]), macro("HbFitReplicates", fit["replicates"]),
        macro("HbFitSeed", fit["seed"]),
        macro("HbPubVmin", g(pv0)), macro("HbPubSource", esc(pub["source"])),
        macro("HbPubFigure", esc(pub.get("figure", "a figure")).replace(". ", ".~")),
        macro("HbPubN", g(setup.get("pedestrians", "--"))),
        macro("HbPubK", math.ceil(fraction * setup["pedestrians"] - 1e-9) if "pedestrians" in setup else "--"),
        macro("HbPubRoom", g(setup.get("room", "--"))),
        macro("HbPubDoor", g(setup.get("door", "--"))),
        macro("HbPubRadiusLo", g((setup.get("radius") or ["--", "--"])[0])),
        macro("HbPubRadiusHi", g((setup.get("radius") or ["--", "--"])[1])),
        macro("HbPubTau", g(setup.get("tau", "--"))), macro("HbPubStart", esc(setup.get("start", "--"))),
        macro("HbPubDt", g(integ.get("default_dt", "--"))),
        macro("HbPubVelocLimit", g(integ.get("velocity_change_limit", "--"))),
        macro("HbPubStepMult", g(integ.get("step_multiplier", "--"))),
    ]
    for name, r in results.items():
        tag = "Tk" if name == "Tk" else "Tall"
        nb = r["grid_neighbours"] or [None, None]
        p = r["position"]
        m += [
            macro(f"Hb{tag}Verdict", r["verdict"]),
            macro(f"Hb{tag}Reason", esc(r["reason"])),
            macro(f"Hb{tag}Vmin", r.get("v0_min_text", "--")),
            macro(f"Hb{tag}AtMin", f(r["mean_at_min"])),
            macro(f"Hb{tag}AtMax", f(r["mean_at_largest"])),
            macro(f"Hb{tag}NAtMin", r["n_at_min"]), macro(f"Hb{tag}NAtMax", r["n_at_largest"]),
            macro(f"Hb{tag}Interior", {True: "an interior", False: "an end", None: "no"}[r["interior"]]),
            macro(f"Hb{tag}T", fd(r["welch_t"], 2) if r["welch_t"] is not None else "--"),
            macro(f"Hb{tag}P", p_is(r["p_one_sided"])),
            macro(f"Hb{tag}Lower", g(nb[0]) if nb[0] is not None else "0"),
            macro(f"Hb{tag}Upper", g(nb[1]) if nb[1] is not None else r"\ensuremath{\infty}"),
            macro(f"Hb{tag}Agrees", {True: "agrees", False: "does not agree", None: "cannot be compared"}
                  [r["agrees_with_published"]]),
            macro(f"Hb{tag}FitStatus", p["status"]),
            macro(f"Hb{tag}FitVmin", f(p["v0_min"])),
            macro(f"Hb{tag}FitLo", f(p["interval"][0]) if p["interval"] else "--"),
            macro(f"Hb{tag}FitHi", f(p["interval"][1]) if p["interval"] else "--"),
            macro(f"Hb{tag}Position", position_text(p, pv0)),
        ]
    write(out.vars, "\n".join(m) + "\n")
    write_fit(results, out)
    write(out.table, table(means, k, {name: r["v0_min"] for name, r in results.items()}))
    print(json.dumps({k2: (v["verdict"], v["v0_min"], v["p_one_sided"]) for k2, v in doc["measures"].items()}))
    print(json.dumps({k2: (v["position"]["status"], v["position"]["v0_min"], v["position"]["interval"],
                           v["position"]["proper_fraction"]) for k2, v in doc["measures"].items()}))
    print(f"helbing: {doc['verdict']} -> {out.json}")


def analyse(config, inputs, out):
    b = config[BLOCK]
    summaries, published = list(inputs.summaries), inputs.published
    aggregate(summaries, b["tau"], b["fraction"], config["profile"], out)
    verdict(summaries, published, b["alpha"], b["tau"], b["fraction"], len(seeds(b)), b["minimum"],
            config["profile"], out)
