#!/usr/bin/env python3
"""Faster-is-slower in Helbing's escape-panic room: the verdict, and the paper's numbers and table.

    helbing_verdict.py --means data/helbing.csv --runs data/helbing_runs.csv
        --first-summary data/runs/helbing/v0~<v0>/seed~<s>/summary.json
        --published config/published.yaml --alpha 0.05 --tau 0.5 --fraction 0.9 --seeds 3 --profile quick
        --json data/helbing_verdict.json --vars paper/generated/helbing_vars.tex
        --table paper/generated/helbing_table.tex

The criterion (CRITERION below; it is written into the JSON file) is judged for each escape time:
T_k, the time of the k-th exit, k = ceil(0.9 N) (Helbing's first 180 of 200), and T_all, the time of
the last exit, each a mean over the runs that got that far (data/helbing.csv). The one-sided Welch
test is scipy.stats.ttest_ind(at the largest v0, at the minimum, equal_var=False,
alternative="greater") on the runs' escape times; its p is reported whenever the minimum is not
the largest v0.
"""

import argparse
import json
import math
import os
import sys

import yaml
from scipy import stats

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # workflow/: the pipeline package
from pipeline.tex import esc, f, fd, g, num, read_csv, write  # noqa: E402
from aggregate import get  # noqa: E402
from helbing_aggregate import LEVEL  # noqa: E402  (the level of the intervals in data/helbing.csv)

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
    "the grid values next to our minimum (beyond an end of the grid: open towards 0 or infinity)."
)


def macro(name, value):
    return f"\\newcommand{{\\{name}}}{{{value}}}"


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
        t, p = stats.ttest_ind(a, b, equal_var=False, alternative="greater")
        out["welch_t"], out["p_one_sided"] = float(t), float(p)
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


def overall(verdicts):
    if all(v == "reproduced" for v in verdicts):
        return "reproduced"
    if any(v == "inconclusive" for v in verdicts):
        return "inconclusive"
    return "not reproduced"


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
    out = [r"% generated by workflow/scripts/helbing_verdict.py -- do not edit",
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


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--means", required=True)
    ap.add_argument("--runs", required=True)
    ap.add_argument("--first-summary", required=True, help="a run's summary.json; its scene.yaml is beside it")
    ap.add_argument("--published", required=True)
    ap.add_argument("--alpha", type=float, required=True)
    ap.add_argument("--tau", type=float, required=True)
    ap.add_argument("--fraction", type=float, required=True, help="T_k: k = ceil(fraction N)")
    ap.add_argument("--seeds", type=int, required=True, help="seeds per v0 in the config")
    ap.add_argument("--profile", required=True)
    ap.add_argument("--json", required=True)
    ap.add_argument("--vars", required=True)
    ap.add_argument("--table", required=True)
    a = ap.parse_args()

    means, runs = read_csv(a.means), read_csv(a.runs)
    with open(a.published) as fh:
        pub = yaml.safe_load(fh)["helbing_escape_panic"]
    with open(a.first_summary) as fh:
        first = json.load(fh)
    with open(os.path.join(os.path.dirname(a.first_summary), "scene.yaml")) as fh:
        scene = yaml.safe_load(fh)
    pv0 = float(pub["v0_min"])
    k = int(means[0]["k"])
    n = int(means[0]["particles"])

    results = {name: judge(name, means, runs, a.alpha, a.seeds, pv0) for name in MEASURES}
    doc = {
        "criterion": CRITERION.format(fraction=a.fraction, alpha=a.alpha, min_n=MIN_N),
        "profile": a.profile, "alpha": a.alpha, "fraction": a.fraction, "tau": a.tau,
        "seeds_per_point": a.seeds,
        "particles": n, "k": k, "v0": [num(r["v0"]) for r in means],
        "published": {"v0_min": pv0, "source": pub["source"], "statement": pub["statement"],
                      "where": pub.get("where", "")},
        "measures": {MEASURES[name]: r for name, r in results.items()},
        "verdict": overall([r["verdict"] for r in results.values()]),
    }
    os.makedirs(os.path.dirname(a.json) or ".", exist_ok=True)
    with open(a.json + ".tmp", "w") as fh:
        json.dump(doc, fh, indent=2)
        fh.write("\n")
    os.replace(a.json + ".tmp", a.json)

    # The paper's numbers: setup (resolved scene of the first run, the config), results, Helbing's.
    setup = pub.get("setup", {})
    integ = pub.get("integration", {})
    rng, B = float(get(scene, "social.range")), float(get(scene, "social.B"))
    v0_texts = [r["v0"] for r in means]
    m = [
        "% generated by workflow/scripts/helbing_verdict.py -- do not edit",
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
        macro("HbTau", g(a.tau)), macro("HbVZeroList", listing(v0_texts)),
        macro("HbVZeroLo", v0_texts[0]), macro("HbVZeroHi", v0_texts[-1]),
        macro("HbSeeds", a.seeds), macro("HbRuns", len(runs)), macro("HbAlpha", g(a.alpha)),
        macro("HbNEvacuated", sum(int(r["n_evacuated"]) for r in means)),
        macro("HbNClogged", sum(int(r["n_clogged"]) for r in means)),
        macro("HbNUnstable", sum(int(r["n_unstable"]) for r in means)),
        macro("HbNTimeout", sum(int(r["n_timeout"]) for r in means)),
        macro("HbWallMin", fd(sum(num(r["wall_seconds"]) for r in means) / 60, 1)),
        macro("HbVerdict", doc["verdict"]),
        macro("HbPubVmin", g(pv0)), macro("HbPubSource", esc(pub["source"])),
        macro("HbPubFigure", esc(pub.get("figure", "a figure")).replace(". ", ".~")),
        macro("HbPubN", g(setup.get("pedestrians", "--"))),
        macro("HbPubK", math.ceil(a.fraction * setup["pedestrians"] - 1e-9) if "pedestrians" in setup else "--"),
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
        m += [
            macro(f"Hb{tag}Verdict", r["verdict"]),
            macro(f"Hb{tag}Reason", esc(r["reason"])),
            macro(f"Hb{tag}Vmin", r.get("v0_min_text", "--")),
            macro(f"Hb{tag}AtMin", f(r["mean_at_min"])),
            macro(f"Hb{tag}AtMax", f(r["mean_at_largest"])),
            macro(f"Hb{tag}NAtMin", r["n_at_min"]), macro(f"Hb{tag}NAtMax", r["n_at_largest"]),
            macro(f"Hb{tag}Interior", {True: "an interior", False: "an end", None: "no"}[r["interior"]]),
            macro(f"Hb{tag}T", fd(r["welch_t"], 2) if r["welch_t"] is not None else "--"),
            macro(f"Hb{tag}P", f(r["p_one_sided"], 2) if r["p_one_sided"] is not None else "--"),
            macro(f"Hb{tag}Lower", g(nb[0]) if nb[0] is not None else "0"),
            macro(f"Hb{tag}Upper", g(nb[1]) if nb[1] is not None else r"\ensuremath{\infty}"),
            macro(f"Hb{tag}Agrees", {True: "agrees", False: "does not agree", None: "cannot be compared"}
                  [r["agrees_with_published"]]),
        ]
    write(a.vars, "\n".join(m) + "\n")
    write(a.table, table(means, k, {name: r["v0_min"] for name, r in results.items()}))
    print(json.dumps({k2: (v["verdict"], v["v0_min"], v["p_one_sided"]) for k2, v in doc["measures"].items()}))
    print(f"helbing: {doc['verdict']} -> {a.json}")


if __name__ == "__main__":
    main()
