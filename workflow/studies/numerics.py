"""The numerics study (issue 5), as one study (workflow/studies/__init__.py): integrator work-precision at the
contact level, the stability map, result-level work-precision of the flow rate (dt and window), and the extreme
scenes; paper/sections/numerics.tex, figures figures/numerics_{contact,stability,result}.gp. Config: the
`numerics:` block (config/schema.yaml); its `timestep:` part, the time-step study that chooses the steps of the
other simulations, is workflow/rules/numerics.smk's (workflow/scripts/timestep_plan.py).

    programs   study/'s numerics_collisions (data/numerics_collisions.csv) and numerics_stability_map
               (data/numerics_stability.csv, which the time-step study reads too)
    runs       result level: the Table 1 aspect-1.1 scenes at several steps per t_c (Verlet) and a fine
               reference, data/runs/numerics/result/<model>/spt~<n>/seed~<s>; the extreme scenes,
               data/runs/numerics/extreme/<case> (a run that stops unstable, exit code 3, is a result here)
    analyse    data/numerics_result.csv, paper/generated/numerics_{vars,orders,extreme,comparisons}.tex

Observed order: minus the least-squares slope of log(error) against log(steps per t_c) over
steps per t_c >= 20 (errors above 1e-12, below the rounding floor). Result level: the flow rate at
each steps per t_c (mean over seeds, stderr combined from the block stderr of each run) and its bias
against the reference steps per t_c, with the stderr of that difference; the stderr of shorter
windows is scaled from the block rates (sigma_block * sqrt(block / window)).
"""

import json
import math
import os
from types import SimpleNamespace

from pipeline.results import run_fields
from pipeline.runs import Run
from pipeline.tex import esc, f, fd, macro_name, num, read_csv, write

BLOCK = "numerics"
LISTED = False  # paper/paper.tex inputs sections/numerics.tex among the paper's own sections
OUTPUTS = {
    "result": "data/numerics_result.csv",
    "vars": "paper/generated/numerics_vars.tex",
    "orders": "paper/generated/numerics_orders.tex",
    "extreme": "paper/generated/numerics_extreme.tex",
    "comparisons": "paper/generated/numerics_comparisons.tex",
}


def spt_values(res):
    return sorted(set(res["steps_per_tc"] + [res["reference"]]))


def runs(config):
    b, res = config[BLOCK], config[BLOCK]["result"]
    out = [(f"data/runs/numerics/result/{m}/spt~{spt}/seed~{s}",
            Run(scene, {"integration.steps_per_tc": spt, "measure.transient": res["transient"],
                        "measure.window": res["window"], "measure.blocks": res["blocks"]}, s))
           for m, scene in res["scenes"].items() for spt in spt_values(res) for s in range(1, res["seeds"] + 1)]
    ex = b["extreme"]
    return out + [(f"data/runs/numerics/extreme/{c}", Run(f"scenes/numerics/{c}.yaml", {
        "measure.transient": ex["transient"], "measure.window": ex["window"]}, unstable_is_result=True))
        for c in ex["cases"]]


def programs(config):
    c, st = config[BLOCK]["collisions"], config[BLOCK]["stability"]
    nums = lambda xs: ",".join(str(x) for x in xs)  # noqa: E731  (the programs' list syntax: 1,2,3)
    return {
        "collisions": {"program": "collisions", "output": "data/numerics_collisions.csv",
                       "args": ["out=data/numerics_collisions.csv", f"steps={nums(c['steps'])}",
                                f"phases={c['phases']}", f"ref_steps={c['ref_steps']}"]},
        "stability": {"program": "stability", "output": "data/numerics_stability.csv",
                      "args": ["out=data/numerics_stability.csv", f"kn={nums(st['kn'])}", f"zeta={nums(st['zeta'])}",
                               f"count={st['count']}", f"tc={st['tc']}", f"min_time={st['min_time']}",
                               f"iters={st['iters']}"]},
    }


def inputs(config):
    return {"table1": f"data/{config['table1']['experiment']}.csv"}


def figures(config):
    p = config["profile"]
    return {"numerics_contact_steps": ("figures/numerics_contact.gp", {"datafile": "collisions"},
                                       {"xaxis": "steps", "profile": p}),
            "numerics_contact_wall": ("figures/numerics_contact.gp", {"datafile": "collisions"},
                                      {"xaxis": "wall", "profile": p}),
            "numerics_stability": ("figures/numerics_stability.gp", {"datafile": "stability"},
                                   {"xaxis": "steps", "profile": p}),
            "numerics_result": ("figures/numerics_result.gp", {"datafile": "result"}, {"xaxis": "steps", "profile": p})}

SCHEMES = ["verlet", "euler", "gear5"]
METRICS = {"err_e": "e", "err_tc": "t_c", "err_angle": "angle"}
CASES = {"headon_undamped": "head-on, $\\gamma_n = 0$", "headon_damped": "head-on, $\\gamma_n = 40$",
         "oblique_stick": "oblique 20$^\\circ$ (sticks)", "oblique_slide": "oblique 60$^\\circ$ (slides)"}


def slope(xs, ys):
    n = len(xs)
    if n < 2:
        return float("nan")
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx else float("nan")


def observed_order(rows, case, scheme, metric):
    pts = [(num(r["steps_per_tc"]), num(r[metric])) for r in rows
           if r["case"] == case and r["scheme"] == scheme]
    pts = [(s, e) for s, e in pts if s >= 20 and math.isfinite(e) and e > 1e-12]
    return -slope([math.log(s) for s, _ in pts], [math.log(e) for _, e in pts])


def at_steps(rows, case, scheme, metric, steps):
    for r in rows:
        if r["case"] == case and r["scheme"] == scheme and num(r["steps_per_tc"]) == steps:
            return num(r[metric])
    return float("nan")


def load(path):
    with open(path) as fh:
        return json.load(fh)


def result_level(paths, reference, default):
    runs = {}
    for p in paths:
        model = p.replace(os.sep, "/").split("/result/")[1].split("/")[0]
        runs.setdefault(model, {}).setdefault(float(run_fields(p)["spt"]), []).append(load(p))
    out, summary = [], {}
    for model, by in runs.items():
        def stats(spt):
            rs = [r for r in by[spt] if r["status"] == "ok"]
            n = len(rs)
            if not n:
                return float("nan"), float("nan"), float("nan")
            q = sum(r["flow_rate"] for r in rs) / n
            se = math.sqrt(sum(r["flow_rate_stderr"] ** 2 for r in rs)) / n
            wall = sum(r["wall_seconds"] for r in rs) / n
            return q, se, wall
        qr, ser, _ = stats(reference)
        for spt in sorted(by):
            q, se, wall = stats(spt)
            bias = q - qr if spt != reference else 0.0
            berr = math.sqrt(se ** 2 + ser ** 2) if spt != reference else se
            out.append({"kind": "dt", "model": model, "x": spt, "wall": wall, "q": q, "se": se,
                        "bias": bias, "bias_err": berr})
            summary.setdefault(model, {})[spt] = (q, se, bias, berr, wall)
        # Windows: block rates of the default runs, scaled to shorter and longer windows.
        rs = [r for r in by.get(default, []) if r["status"] == "ok"]
        rates = [b for r in rs for b in r["block_rates"]]
        if len(rates) > 1 and rs:
            mean = sum(rates) / len(rates)
            sb = math.sqrt(sum((b - mean) ** 2 for b in rates) / (len(rates) - 1))
            w_run = rs[0]["window_end"] - rs[0]["window_start"]
            block = w_run / len(rs[0]["block_rates"])
            t_run = rs[0]["sim_time"]
            wall = sum(r["wall_seconds"] for r in rs) / len(rs)
            for factor in (0.25, 0.5, 1, 2, 4, 8):
                w = w_run * factor
                se = sb * math.sqrt(block / w)
                out.append({"kind": "window", "model": model, "x": w,
                            "wall": wall * (t_run - w_run + w) / t_run, "q": mean, "se": se,
                            "bias": float("nan"), "bias_err": float("nan")})
            summary[model]["window"] = (w_run, sb, block, mean)
    return out, summary


def extreme_table(paths):
    lines = [r"% generated by workflow/studies/numerics.py -- do not edit",
             r"\begin{tabular}{@{}lp{0.5\linewidth}rrr@{}}",
             r"\toprule case & what happened & steps & run time (s) & $\Delta E/N$ (J) \\", r"\midrule"]
    for p in paths:
        case = os.path.basename(os.path.dirname(p))
        s = load(p)
        n = s["particles"]
        if s["status"] == "unstable":
            what = "stopped: " + s.get("error", "")
        elif s["status"] == "clogged":
            what = (f"clog detected and reported: no exit for the clog time, stopped at t = "
                    f"{f(s['sim_time'])} s after {s['exits']} exits")
        else:
            what = (f"ran to the end: {s['exits']} exits (N = {n}), Q = {fd(s['flow_rate'], 1)} +- "
                    f"{fd(s['flow_rate_stderr'], 1)} 1/s, dt = {f(s['dt'])} s")
        e0, e1 = s.get("energy_initial"), s.get("energy_final")
        de = (e1 - e0) / n if isinstance(e1, (int, float)) and isinstance(e0, (int, float)) else float("nan")
        lines.append(f"{esc(case)} & {esc(what)} & {s['steps']} & {fd(s['wall_seconds'], 1)} & {f(de)} \\\\")
    lines += [r"\bottomrule", r"\end{tabular}"]
    return "\n".join(lines) + "\n"


def analyse(config, inputs, out):
    res = config[BLOCK]["result"]
    n_result = sum(1 for d, _ in runs(config) if "/result/" in d)
    a = SimpleNamespace(collisions=inputs.collisions, stability=inputs.stability, table1=inputs.table1,
                        published=inputs.published, reference=float(res["reference"]), default=float(res["default"]),
                        profile=config["profile"], result=inputs.summaries[:n_result],
                        extreme=inputs.summaries[n_result:], result_out=out.result, vars=out.vars,
                        orders=out.orders, extreme_out=out.extreme, comparisons=out.comparisons)
    col = read_csv(a.collisions)
    macros = [r"% generated by workflow/studies/numerics.py -- do not edit",
              f"\\newcommand{{\\NumProfile}}{{{esc(a.profile)}}}"]
    # Observed orders.
    lines = [r"% generated by workflow/studies/numerics.py -- do not edit",
             r"\begin{tabular}{@{}lrrrrrrrrr@{}}", r"\toprule",
             r" & \multicolumn{3}{c}{verlet} & \multicolumn{3}{c}{euler} & \multicolumn{3}{c}{gear5} \\",
             r"case & $e$ & $t_c$ & angle & $e$ & $t_c$ & angle & $e$ & $t_c$ & angle \\", r"\midrule"]
    for case, label in CASES.items():
        cells = []
        for s in SCHEMES:
            for m in METRICS:
                p = observed_order(col, case, s, m) if (m != "err_angle" or case.startswith("oblique")) else float("nan")
                cells.append(fd(p, 1))
                macros.append(f"\\newcommand{{\\{macro_name('NumOrder', case, s, METRICS[m])}}}{{{fd(p, 1)}}}")
        lines.append(f"{label} & " + " & ".join(cells) + r" \\")
    lines += [r"\bottomrule", r"\end{tabular}"]
    write(a.orders, "\n".join(lines) + "\n")
    d = a.default
    for s in SCHEMES:
        for case in CASES:
            for m in METRICS:
                v = at_steps(col, case, s, m, d)
                if m == "err_tc":
                    v *= 100
                macros.append(f"\\newcommand{{\\{macro_name('NumErr', case, s, METRICS[m])}}}{{{f(v, 2)}}}")
    macros.append(f"\\newcommand{{\\NumPhases}}{{{col[0]['phases']}}}")
    macros.append(f"\\newcommand{{\\NumRefChange}}{{{f(max(num(r['ref_change']) for r in col if r['case'].startswith('oblique')), 2)}}}")

    # Stability.
    st = read_csv(a.stability)
    for r in st:
        if r["method"] == "linear" and num(r["zeta"]) in (0.0, 0.14, 1.0):
            z = {0.0: "Undamped", 0.14: "Paper", 1.0: "Critical"}[num(r["zeta"])]
            macros.append(f"\\newcommand{{\\{macro_name('NumLin', r['scheme'], z)}}}{{{fd(num(r['omega_dt_max']), 3)}}}")
            macros.append(f"\\newcommand{{\\{macro_name('NumLinTc', r['scheme'], z)}}}{{{fd(num(r['dt_over_tc_max']), 3)}}}")
    for s in SCHEMES:
        box = [r for r in st if r["method"] == "box" and r["scheme"] == s]
        lin = {num(r["zeta"]): num(r["omega_dt_max"]) for r in st if r["method"] == "linear" and r["scheme"] == s}
        ratios = [num(r["omega_dt_max"]) / lin[num(r["zeta"])] for r in box
                  if num(r["zeta"]) in lin and r["at_guard"] == "0"]
        lo = min(ratios) if ratios else float("nan")
        hi = max(ratios) if ratios else float("nan")
        macros.append(f"\\newcommand{{\\{macro_name('NumBoxRatioMin', s)}}}{{{fd(lo, 2)}}}")
        macros.append(f"\\newcommand{{\\{macro_name('NumBoxRatioMax', s)}}}{{{fd(hi, 2)}}}")
    kns = sorted({num(r["k_n"]) for r in st if r["method"] == "box"})
    macros.append(f"\\newcommand{{\\NumBoxKn}}{{{', '.join('$10^{%d}$' % round(math.log10(k)) for k in kns)}}}")

    # Result level.
    out, summ = result_level(a.result, a.reference, a.default)
    cols = ["kind", "model", "x", "wall", "q", "se", "bias", "bias_err"]
    write(a.result_out, ",".join(cols) + "\n" + "".join(
        ",".join(str(r[c]) for c in cols) + "\n" for r in out))
    macros.append(f"\\newcommand{{\\NumRefSteps}}{{{f(a.reference)}}}")
    macros.append(f"\\newcommand{{\\NumDefaultSteps}}{{{f(a.default)}}}")
    rel = {}
    for model, by in summ.items():
        M = macro_name(model)
        q, se, bias, berr, wall = by[a.default]
        qr = by[a.reference][0]
        rel[model] = (bias / qr, berr / qr)
        macros += [f"\\newcommand{{\\NumQ{M}}}{{{fd(q, 2)}}}", f"\\newcommand{{\\NumSe{M}}}{{{fd(se, 2)}}}",
                   f"\\newcommand{{\\NumBias{M}}}{{{fd(bias, 2)}}}", f"\\newcommand{{\\NumBiasErr{M}}}{{{fd(berr, 2)}}}",
                   f"\\newcommand{{\\NumRelBias{M}}}{{{fd(100 * bias / qr, 1)}}}",
                   f"\\newcommand{{\\NumRelBiasErr{M}}}{{{fd(100 * berr / qr, 1)}}}",
                   f"\\newcommand{{\\NumWall{M}}}{{{fd(wall, 0)}}}"]
        if "window" in by:
            w_run, sb, block, mean = by["window"]
            w1 = (sb / (0.01 * mean)) ** 2 * block  # window for a 1 % stderr
            macros += [f"\\newcommand{{\\NumWindow{M}}}{{{f(w_run)}}}",
                       f"\\newcommand{{\\NumRelSe{M}}}{{{fd(100 * sb * math.sqrt(block / w_run) / mean, 1)}}}",
                       f"\\newcommand{{\\NumWindowOnePct{M}}}{{{f(w1, 2)}}}"]
    write(a.vars, "\n".join(macros) + "\n")

    write(a.extreme_out, extreme_table(a.extreme))

    # One sentence per published-value comparison (Table 1).
    import yaml  # PyYAML ships with Snakemake
    with open(a.published) as fh:
        pub = yaml.safe_load(fh)["table1"]
    sent = [r"% generated by workflow/studies/numerics.py -- do not edit", r"\begin{itemize}"]
    for r in sorted(read_csv(a.table1), key=lambda r: (r["model"], num(r["aspect_ratio"]))):
        model, asp = r["model"], num(r["aspect_ratio"])
        ref = num((pub.get(model) or {}).get(f"aspect_{asp:.1f}"))
        q, e = num(r["Q_mean"]), num(r["Q_err"])
        if model in rel:
            rb, rbe = rel[model]
            measured = "measured" if abs(asp - 1.1) < 1e-9 else "taken from aspect ratio 1.1 of the same model"
            num_err = (f"its numerical (time-step) error is {fd(rb * q, 2)} $\\pm$ {fd(rbe * q, 2)}\\,1/s "
                       f"(the relative bias at {f(a.default)} steps per $t_c$ against {f(a.reference)}, {measured})")
        else:
            num_err = "its numerical error was not measured"
        sent.append(f"\\item original Table~1, {esc(model)}, aspect ratio {asp:.1f}: $Q = {fd(q, 2)} \\pm {fd(e, 2)}$\\,1/s "
                    f"(statistical) against the published {fd(ref, 2)}\\,1/s; {num_err}.")
    sent.append(r"\end{itemize}")
    write(a.comparisons, "\n".join(sent) + "\n")

