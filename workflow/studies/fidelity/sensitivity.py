"""Sensitivity of Table 1 to the reproduction's open choices (issue 15, item 2), and claim C5 per choice.

    analyse(a, runs)   a: published (config/published.yaml), sigmas, profile and the outputs csv, json, vars,
                       table; runs: (model, choice, summary.json)

Choice `default` is the baseline of every model. For each model and choice: Q (mean of the runs with
status ok) and its error, the larger of the seed scatter s/sqrt(n) and the block error (as
workflow/scripts/aggregate.py); each choice's change dQ = Q(choice) - Q(default) with the two errors
combined in quadrature; what the choice changed: the scene keys in which its runs' resolved scene.yaml
differs from the default's (the seed aside), e.g. "particles.size_rule: equal_area -> equal_width".

C5 per choice (the published orderings of Table 1, config/published.yaml): with the choice's Q for the
models it was run on and the default's for the others, each ordering x > y is `holds` when Q_x - Q_y >
sigmas x its error, `reversed` when Q_x - Q_y < -sigmas x its error, else `unresolved`; the granular
ordering (aspect 1.1 > 2.0) decides whether the choice `produces` the published ordering (holds),
`cannot` produce it (reversed) or leaves it `undecided`; `consistent` says whether the published
difference lies within sigmas x error of ours.

Table 1 per choice: each model's Q of the choice (the default's where the choice does not apply) is
`within` the published value when |Q - published| <= sigmas x its error; a choice brings Table 1 within
when all four are.
"""

import csv
import json
import math
import os
import sys

import yaml

from pipeline.results import read_run
from pipeline.runs import flat
from pipeline.stats import seed_mean
from pipeline.tex import esc, fd, finite, g, macro_name, write

ORDERINGS = [("granular-1.1", "granular-2.0"), ("pedestrian-1.1", "pedestrian-2.0"),
             ("granular-1.1", "pedestrian-1.1"), ("granular-2.0", "pedestrian-2.0")]


def read_scene(path):
    """(summary, resolved scene as flat keys without the seed) of one run."""
    _, summary, scene = read_run(path)
    scene = flat(scene)
    scene.pop("seed", None)
    return summary, scene


def q_of(runs):
    ok = [s for s, _ in runs if s.get("status") == "ok" and s.get("flow_rate") is not None]
    if not ok:
        return {"Q": float("nan"), "err": float("nan"), "n_ok": 0, "n_runs": len(runs)}
    q, err, se_seeds, se_within = seed_mean([s["flow_rate"] for s in ok], [s.get("flow_rate_stderr") for s in ok])
    return {"Q": q, "err": err, "se_seeds": se_seeds if math.isfinite(se_seeds) else 0.0,
            "se_within": se_within, "n_ok": len(ok), "n_runs": len(runs)}


def changed_keys(base_scene, scene):
    """'key: default -> choice' for every key the choice's resolved scene changes."""
    keys = sorted(set(base_scene) | set(scene))
    return {k: (base_scene.get(k), scene.get(k)) for k in keys if base_scene.get(k) != scene.get(k)}


def ordering(qx, ex, qy, ey, sigmas):
    d, e = qx - qy, math.hypot(ex, ey)
    if not (math.isfinite(d) and math.isfinite(e)):
        return d, e, "unresolved"
    return d, e, "holds" if d > sigmas * e else "reversed" if d < -sigmas * e else "unresolved"


def published_table1(path):
    with open(path) as fh:
        t = yaml.safe_load(fh)["table1"]
    out = {}
    for model in ("granular", "pedestrian"):
        for k, v in t[model].items():
            out[f"{model}-{k.split('_')[1]}"] = float(v)
    return out


def analyse(a, runs):
    if not a.sigmas > 0:
        sys.exit(f"sensitivity: sigmas {a.sigmas} must be > 0")
    pub = published_table1(a.published)

    groups = {}
    for model, choice, path in runs:
        groups.setdefault((model, choice), []).append(read_scene(path))
    models = list(dict.fromkeys(m for m, _ in groups))
    choices = list(dict.fromkeys(c for _, c in groups))
    if "default" not in choices:
        sys.exit("sensitivity: no run of choice 'default' (the baseline)")
    missing = [m for m in models if (m, "default") not in groups]
    if missing:
        sys.exit(f"sensitivity: models {missing} have no 'default' runs")
    cell = {k: q_of(v) for k, v in groups.items()}

    rows, verdicts = [], {}
    for choice in choices:
        changes = {}
        for m in models:
            if (m, choice) in groups and choice != "default":
                for k, (old, new) in changed_keys(groups[(m, "default")][0][1],
                                                  groups[(m, choice)][0][1]).items():
                    changes.setdefault(k, {})[m] = (old, new)
        values = {}
        for m in models:
            c = cell.get((m, choice))
            d = cell[(m, "default")]
            if c is None:
                values[m] = {"run": False, **d, "dQ": float("nan"), "dQ_err": float("nan")}
            else:
                values[m] = {"run": True, **c, "dQ": c["Q"] - d["Q"], "dQ_err": math.hypot(c["err"], d["err"])}
        orders = {}
        for x, y in ORDERINGS:
            if x in values and y in values:
                dxy, exy, v = ordering(values[x]["Q"], values[x]["err"], values[y]["Q"], values[y]["err"], a.sigmas)
                pd = pub[x] - pub[y] if x in pub and y in pub else float("nan")
                orders[f"{x} > {y}"] = {"diff": dxy, "err": exy, "verdict": v, "published_diff": pd,
                                        "consistent": bool(abs(dxy - pd) <= a.sigmas * exy)}
        for m, v in values.items():
            v["z_published"] = (v["Q"] - pub[m]) / v["err"] if m in pub and v["err"] > 0 else float("nan")
            v["within_published"] = bool(abs(v["z_published"]) <= a.sigmas)
        g_order = orders.get("granular-1.1 > granular-2.0")
        verdict = ("not tested" if g_order is None else
                   {"holds": "produces", "reversed": "cannot", "unresolved": "undecided"}[g_order["verdict"]])
        verdicts[choice] = verdict
        rows.append({"choice": choice, "changes": {k: {m: [o, n] for m, (o, n) in v.items()}
                                                   for k, v in changes.items()},
                     "models": values, "orderings": orders, "granular_c5": verdict,
                     "c5_all_hold": bool(orders) and all(o["verdict"] == "holds" for o in orders.values()),
                     "table1_within": sum(v["within_published"] for v in values.values()),
                     "table1_all_within": all(v["within_published"] for v in values.values())})

    os.makedirs(os.path.dirname(a.json) or ".", exist_ok=True)
    with open(a.json + ".tmp", "w") as fh:
        json.dump(finite({"profile": a.profile, "sigmas": a.sigmas, "published": pub, "rows": rows}), fh,
                  indent=1, allow_nan=False)
        fh.write("\n")
    os.replace(a.json + ".tmp", a.json)

    cols = ["choice", "model", "run", "Q", "err", "n_ok", "n_runs", "dQ", "dQ_err", "changes"]
    with open(a.csv + ".tmp", "w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(cols)
        for r in rows:
            for m, v in r["models"].items():
                ch = "; ".join(f"{k}: {v2[m][0]} -> {v2[m][1]}" for k, v2 in r["changes"].items() if m in v2)
                w.writerow([r["choice"], m, int(v["run"]), *("%.10g" % v[k] for k in ("Q", "err")),
                            v["n_ok"], v["n_runs"], "%.10g" % v["dQ"], "%.10g" % v["dQ_err"], ch])
    os.replace(a.csv + ".tmp", a.csv)

    def change_text(r):
        parts = []
        for k, per in r["changes"].items():
            pairs = sorted({(str(o), str(n)) for o, n in per.values()})
            parts.append(f"\\texttt{{{esc(k)}}} " + ", ".join(f"{g(o)}$\\to${g(n)}" for o, n in pairs))
        return "; ".join(parts) if parts else "--"

    short = {"granular-1.1": "G 1.1", "granular-2.0": "G 2.0", "pedestrian-1.1": "P 1.1", "pedestrian-2.0": "P 2.0"}
    t = ["% generated by workflow/studies/fidelity/sensitivity.py -- do not edit",
         r"\begin{tabular}{@{}l" + "r" * len(models) + r"rlr@{}}",
         r"\toprule choice & " + " & ".join(esc(short.get(m, m)) for m in models)
         + r" & gap (G) & C5 & within \\ \midrule"]
    for r in rows:
        cells = []
        for m in models:
            v = r["models"][m]
            if r["choice"] == "default":
                cells.append(f"{fd(v['Q'], 1)}$\\pm${fd(v['err'], 1)}")
            elif not v["run"]:
                cells.append("--")
            else:
                cells.append(f"{v['dQ']:+.1f}$\\pm${fd(v['dQ_err'], 1)}")
        go = r["orderings"].get("granular-1.1 > granular-2.0")
        gtxt = f"{go['diff']:+.1f}$\\pm${fd(go['err'], 1)}" if go else "--"
        label = "default: $Q$ (1/s)" if r["choice"] == "default" else esc(r["choice"])
        t.append(f"{label} & " + " & ".join(cells) + f" & {gtxt} & {r['granular_c5']} & "
                 f"{r['table1_within']}/{len(models)} \\\\")
        if r["choice"] != "default" and r["changes"]:  # what it changes, on a line of its own below it
            t.append(f"\\multicolumn{{{len(models) + 4}}}{{@{{\\quad}}p{{0.95\\linewidth}}@{{}}}}{{{change_text(r)}}} \\\\")
    t += [r"\midrule", "published & "
          + " & ".join(fd(pub.get(m, float('nan'))) for m in models)
          + f" & {pub['granular-1.1'] - pub['granular-2.0']:+.2f} & holds & \\\\", r"\bottomrule", r"\end{tabular}"]
    write(a.table, "\n".join(t) + "\n")

    by = {v: [c for c in choices if verdicts[c] == v and c != "default"] for v in ("produces", "cannot", "undecided")}
    m = ["% generated by workflow/studies/fidelity/sensitivity.py -- do not edit",
         f"\\newcommand{{\\SensSigmas}}{{{g(a.sigmas)}}}",
         f"\\newcommand{{\\SensNChoices}}{{{len(choices) - 1}}}",
         f"\\newcommand{{\\SensNRuns}}{{{sum(len(v) for v in groups.values())}}}",
         f"\\newcommand{{\\SensWallMin}}{{{fd(sum(float(s.get('wall_seconds') or 0) for v in groups.values() for s, _ in v) / 60, 1)}}}",
         f"\\newcommand{{\\SensDefaultVerdict}}{{{verdicts['default']}}}"]
    for v, cs in by.items():
        text = ", ".join(f"\\texttt{{{esc(c)}}}" for c in cs) if cs else "none"
        m.append(f"\\newcommand{{\\{macro_name('Sens', v)}}}{{{text}}}")
        m.append(f"\\newcommand{{\\{macro_name('SensN', v)}}}{{{len(cs)}}}")
    for r in rows:
        go = r["orderings"].get("granular-1.1 > granular-2.0")
        if go:
            m.append(f"\\newcommand{{\\{macro_name('SensGap', r['choice'])}}}{{{go['diff']:+.2f} $\\pm$ {fd(go['err'])}}}")
    cons = [r["choice"] for r in rows
            if r["orderings"].get("granular-1.1 > granular-2.0", {}).get("consistent")]
    cons_text = ", ".join(f"\\texttt{{{esc(c)}}}" for c in cons) if cons else "none"
    m.append(f"\\newcommand{{\\SensConsistent}}{{{cons_text}}}")
    within = ", ".join(f"\\texttt{{{esc(r['choice'])}}}" for r in rows if r["table1_all_within"]) or "none"
    m.append(f"\\newcommand{{\\SensTableOneWithin}}{{{within}}}")
    best = max(rows, key=lambda r: r["table1_within"])
    m.append(f"\\newcommand{{\\SensTableOneBest}}{{\\texttt{{{esc(best['choice'])}}} ({best['table1_within']} of {len(models)})}}")
    m.append(f"\\newcommand{{\\SensGapPublished}}{{{pub['granular-1.1'] - pub['granular-2.0']:+.2f}}}")
    write(a.vars, "\n".join(m) + "\n")
    print(f"sensitivity: {len(models)} models x {len(choices)} choices; granular C5: {verdicts}")
