#!/usr/bin/env python3
"""Judge the paper's claims C1-C8 (published.yaml) on the data, by criteria stated here and in the
table this script writes (paper/generated/claims.tex) and data/claims.json.

A difference between two flow rates is *significant* when it exceeds SIGMAS combined standard
errors, sqrt(err1^2 + err2^2) (Q_err of data/<exp>.csv). A comparison over exit widths *holds*
when it holds at a fraction MAJORITY of the widths both series share. Two flow rates are *similar*
when their relative difference is below SIMILAR. An exponent *agrees* with a published range when
its 95 % interval (bootstrap over seeds where available, else covariance) is *conclusive* (narrower
than MAX_INTERVAL, so that it can tell 3/2 from 2) and overlaps the range. Both fitted forms, the
plain power law and the Beverloo form with k, are judged; the paper does not say which it fitted.

C8 (faster-is-slower from a social repulsion) is judged from data/social_verdict.json (the paper's
model with and without repulsion, workflow/scripts/social_verdict.py) and data/helbing_verdict.json
(Helbing's room); its criterion is in judge_c8().

Verdicts: reproduced (every part holds), partly (some parts hold), not reproduced (none holds),
not tested.
"""

import argparse
import json
import math
import os
import sys

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from texutil import esc, f, macro_name, num, read_csv, write  # noqa: E402


def series(rows):
    """value -> {D_over_d: (Q, err)} of the points with a flow rate."""
    out = {}
    for r in rows:
        q, e = num(r["Q_mean"]), num(r["Q_err"])
        if math.isfinite(q):
            out.setdefault(r["value"], {})[round(num(r["D_over_d"]), 6)] = (q, e if math.isfinite(e) else 0.0)
    return out


def compare(a, b, sigmas):
    """Points where a > b significantly, where b > a significantly, and relative differences."""
    common = sorted(set(a) & set(b))
    higher = sum(a[x][0] - b[x][0] > sigmas * math.hypot(a[x][1], b[x][1]) for x in common)
    lower = sum(b[x][0] - a[x][0] > sigmas * math.hypot(a[x][1], b[x][1]) for x in common)
    rel = [abs(a[x][0] - b[x][0]) / (0.5 * (a[x][0] + b[x][0])) for x in common]
    return common, higher, lower, rel


def verdict(parts):
    if all(parts):
        return "reproduced"
    return "partly" if any(parts) else "not reproduced"


def interval(fit):
    ci = fit.get("beta_ci_boot") or fit.get("beta_ci_cov")
    kind = "bootstrap" if fit.get("beta_ci_boot") else "covariance"
    return ci, kind


MAX_WIDTH = [0.6]  # set from --max-interval


def conclusive(ci):
    """An interval narrow enough to tell the published exponents apart."""
    return ci is not None and ci[1] - ci[0] <= MAX_WIDTH[0]


def overlaps(ci, lo, hi):
    return conclusive(ci) and ci[0] <= hi and ci[1] >= lo


def load_fits(paths):
    """[(experiment, group, model, {"power": fit, "beverloo": fit})] of every fitted series."""
    out = []
    for p in paths:
        exp = os.path.basename(p)[: -len("_fit.json")]
        with open(p) as fh:
            fits = json.load(fh)["fits"]
        means = read_csv(os.path.join(os.path.dirname(p), f"{exp}.csv"))
        model_of = {r["value"]: r["model"] for r in means}
        groups = {}
        for fit in fits:
            if fit["converged"]:
                groups.setdefault(fit["group"], {})[fit["model"]] = fit
        for g, forms in groups.items():
            out.append((exp, g, model_of.get(g, ""), forms))
    return out


FORMS = {"power": "plain $C(D/d)^\\beta$", "beverloo": "Beverloo $C(D/d-k)^\\beta$"}


def beta_text(exp, group, forms):
    parts = []
    for form in ("power", "beverloo"):
        fit = forms.get(form)
        if not fit:
            continue
        ci, kind = interval(fit)
        ci_s = f"[{f(ci[0])}, {f(ci[1])}]" if ci else "(no interval)"
        parts.append(f"{'plain' if form == 'power' else 'Beverloo'} {f(fit['beta'])} {ci_s}")
    return f"{exp} {group}: " + ", ".join(parts)


def judge_c8(helbing_path, social_path):
    """C8 from Helbing's room (helbing_verdict.py) and the paper's model with and without social
    repulsion (social_verdict.py), each judged there by its own stated criterion."""
    with open(helbing_path) as fh:
        hb = json.load(fh)
    with open(social_path) as fh:
        so = json.load(fh)
    models = so["models"]

    def name(m):
        return f"aspect {m['aspect']}, $\\mu={m['mu']}$, {m['desire']} desire, $D/d={m['D']}$"

    def twin(m):  # the same variant without repulsion
        return next((x for x in models if x["rep"] == "none" and all(x[k] == m[k] for k in
                                                                    ("aspect", "mu", "desire", "D"))), None)

    rep = [m for m in models if m["rep"] == "social"]
    seen = [m for m in rep if m["verdict"] == "seen"]
    tested = [m for m in rep if m["verdict"] != "inconclusive"]
    alone = [m for m in seen if (twin(m) or {}).get("verdict") == "not seen"]
    if alone:
        verdict = "reproduced"
    elif seen or hb["verdict"] == "reproduced":
        verdict = "partly"
    elif tested:
        verdict = "not reproduced"
    else:
        verdict = "not tested"

    def listing(ms):
        return "; ".join(f"{name(m)}: {m['verdict']}" + (
            f" (${m['significant'][0]['measure']}$ {m['significant'][0]['v0']}$\\to${m['significant'][0]['v0_next']}, "
            f"$p$ = {f(m['significant'][0]['p'], 2)})" if m["significant"] else
            f" (smallest $p$ = {f(m['smallest_p'], 2)})" if m["smallest_p"] is not None else "") for m in ms)

    tk = hb["measures"]["T_k"]
    evidence = (f"Helbing's room: {hb['verdict']} (T$_k$ smallest at $v_0$ = {tk['v0_min']} m/s, "
                f"one-sided Welch $p$ = {f(tk['p_one_sided'], 2) if tk['p_one_sided'] is not None else '--'}); "
                f"the paper's model with repulsion, {len(seen)} of {len(rep)} variants seen, {len(tested)} testable "
                f"({listing(rep)}); without repulsion: {listing([m for m in models if m['rep'] == 'none'])}; "
                f"{so['seeds_per_point']} seed(s) per point, $v_0$ = "
                + ", ".join(f"{v:g}" for v in so["v0"]) + " m/s")
    return {
        "verdict": verdict,
        "criterion": "faster-is-slower in a model variant (data/social\\_verdict.json): for some pair of "
                     "neighbouring $v_0$, $Q$ significantly lower or the escape time $T_k$ significantly higher at "
                     f"the larger $v_0$ (one-sided Welch, $p < {so['alpha']:g}/m$, Bonferroni over the $m$ tests of "
                     "the variant); reproduced when seen in a variant of the paper's model with the social repulsion "
                     "and not in the same variant without it; partly when seen with repulsion but also without, or "
                     "only in Helbing's room (data/helbing\\_verdict.json, its own criterion); not reproduced when "
                     "no testable variant with repulsion shows it; not tested when none is testable",
        "evidence": evidence,
    }


def main():
    ap = argparse.ArgumentParser()
    for k in ("friction", "poly", "speed", "table1", "forces", "published", "json", "tex", "vars",
              "pedestrian", "helbing-verdict", "social-verdict"):
        ap.add_argument("--" + k, required=True)
    ap.add_argument("--sigmas", type=float, default=2.0)
    ap.add_argument("--majority", type=float, default=0.8)
    ap.add_argument("--similar", type=float, default=0.1)
    ap.add_argument("--max-interval", type=float, default=0.6)
    ap.add_argument("fits", nargs="*")
    a = ap.parse_args()
    with open(a.published) as fh:
        pub = yaml.safe_load(fh)
    S, M = a.sigmas, a.majority
    MAX_WIDTH[0] = a.max_interval
    results = {}

    fits = load_fits(a.fits)
    gran = [x for x in fits if x[2] == "granular"]
    ped = [x for x in fits if x[0] == a.pedestrian]

    # C1: granular power law with exponent in the published range, judged with each form.
    lo, hi = pub["power_law"]["granular_beta_range"]
    agree = {form: [overlaps(interval(x[3][form])[0], lo, hi) for x in gran if form in x[3]]
             for form in FORMS}
    if not gran:
        v1 = "not tested"
    elif any(v and all(v) and len(v) == len(gran) for v in agree.values()):
        v1 = "reproduced"
    else:
        v1 = "partly" if any(any(v) for v in agree.values()) else "not reproduced"
    results["C1"] = {
        "verdict": v1,
        "criterion": f"with one of the two fitted forms, the 95\\% interval of the exponent of every "
                     f"granular series is narrower than {f(a.max_interval, 2)} and overlaps [{lo}, {hi}] "
                     f"(partly: some series, or some series with either form)",
        "evidence": "; ".join(f"{FORMS[form]}: {sum(v)} of {len(v)} series agree, "
                              f"{sum(conclusive(interval(x[3][form])[0]) for x in gran if form in x[3])}"
                              f" conclusive"
                              for form, v in agree.items()) + "; "
                    + "; ".join(beta_text(e, g, forms) for e, g, _, forms in gran),
    }

    # C2: mu != 0 similar to each other; mu = 0 clearly higher.
    fr = series(read_csv(a.friction))
    zero = [v for v in fr if num(v) == 0]
    nonzero = [v for v in fr if num(v) != 0 and math.isfinite(num(v))]
    parts, ev = [], []
    if len(nonzero) >= 2:
        sims = []
        for i in range(len(nonzero)):
            for j in range(i + 1, len(nonzero)):
                common, _, _, rel = compare(fr[nonzero[i]], fr[nonzero[j]], S)
                frac = sum(r < a.similar for r in rel) / len(rel) if rel else 0
                sims.append(frac >= M)
                ev.append(f"$\\mu={nonzero[i]}$ vs {nonzero[j]}: relative difference "
                          f"{f(min(rel) * 100, 2)}--{f(max(rel) * 100, 2)}\\%, below "
                          f"{f(a.similar * 100, 2)}\\% at {sum(r < a.similar for r in rel)} of {len(rel)} widths"
                          if rel else "no common widths")
        parts.append(all(sims))
    else:
        parts.append(False)
        ev.append("similarity of $\\mu\\neq0$ series not testable (fewer than two such values)")
    if zero and nonzero:
        highs = []
        for v in nonzero:
            common, higher, lower, _ = compare(fr[zero[0]], fr[v], S)
            highs.append(bool(common) and higher / len(common) >= M)
            ev.append(f"$\\mu=0$ above $\\mu={v}$ at {higher} of {len(common)} widths")
        parts.append(all(highs))
    results["C2"] = {
        "verdict": verdict(parts) if parts else "not tested",
        "criterion": f"$\\mu\\neq0$ series similar (relative difference $<{f(a.similar * 100, 2)}$\\%) and "
                     f"$\\mu=0$ significantly higher, each at $\\geq{f(M * 100, 2)}$\\% of the widths",
        "evidence": "; ".join(ev),
    }

    # C3: poly faster than mono, gap growing with D/d.
    po = series(read_csv(a.poly))
    parts, ev = [], []
    if "mono" in po and "poly" in po:
        common, higher, lower, _ = compare(po["poly"], po["mono"], S)
        parts.append(bool(common) and higher / len(common) >= M)
        ev.append(f"poly above mono at {higher} of {len(common)} widths (below at {lower})")
        xs = common
        gaps = [po["poly"][x][0] - po["mono"][x][0] for x in xs]
        errs = [max(math.hypot(po["poly"][x][1], po["mono"][x][1]), 1e-12) for x in xs]
        if len(xs) >= 3:
            w = [1 / e ** 2 for e in errs]
            sw = sum(w)
            mx = sum(wi * x for wi, x in zip(w, xs)) / sw
            my = sum(wi * g for wi, g in zip(w, gaps)) / sw
            sxx = sum(wi * (x - mx) ** 2 for wi, x in zip(w, xs))
            slope = sum(wi * (x - mx) * (g - my) for wi, x, g in zip(w, xs, gaps)) / sxx
            se = math.sqrt(1 / sxx)
            parts.append(slope > S * se)
            ev.append(f"slope of the gap vs $D/d$: {f(slope)} $\\pm$ {f(se)} s$^{{-1}}$")
    results["C3"] = {
        "verdict": verdict(parts) if parts else "not tested",
        "criterion": f"poly significantly above mono at $\\geq{f(M * 100, 2)}$\\% of the widths, and the "
                     f"weighted slope of the gap vs $D/d$ positive by more than {f(S, 2)} standard errors",
        "evidence": "; ".join(ev),
    }

    # C4: higher v0, higher Q; no significant decrease.
    sp = series(read_csv(a.speed))
    vs = sorted((v for v in sp if math.isfinite(num(v))), key=num)
    parts, ev = [], []
    if len(vs) >= 2:
        common, higher, lower, _ = compare(sp[vs[-1]], sp[vs[0]], S)
        parts.append(bool(common) and higher / len(common) >= M)
        ev.append(f"$v_0={vs[-1]}$ above $v_0={vs[0]}$ at {higher} of {len(common)} widths")
        drops = 0
        pairs = 0
        for i in range(len(vs) - 1):
            c, _, lw, _ = compare(sp[vs[i + 1]], sp[vs[i]], S)
            drops += lw
            pairs += len(c)
        parts.append(drops == 0)
        ev.append(f"significant decreases between neighbouring $v_0$: {drops} of {pairs}")
    results["C4"] = {
        "verdict": verdict(parts) if parts else "not tested",
        "criterion": f"largest $v_0$ significantly above smallest at $\\geq{f(M * 100, 2)}$\\% of the "
                     f"widths, and no significant decrease between neighbouring $v_0$",
        "evidence": "; ".join(ev),
    }

    # C5: Table 1 orderings.
    t1 = {}
    for r in read_csv(a.table1):
        t1[(r["model"], round(num(r["aspect_ratio"]), 3))] = (num(r["Q_mean"]), num(r["Q_err"]))
    aspects = sorted({k[1] for k in t1})
    parts, ev = [], []
    if len(aspects) == 2 and len(t1) == 4:
        a1, a2 = aspects

        def sig(x, y, what):
            qx, ex = t1[x]
            qy, ey = t1[y]
            holds = qx - qy > S * math.hypot(ex, ey)
            ev.append(f"{what}: {f(qx)} vs {f(qy)} ({'holds' if holds else 'does not hold'})")
            return holds

        parts.append(sig(("granular", a1), ("granular", a2), f"granular {a1} $>$ {a2}"))
        parts.append(sig(("pedestrian", a1), ("pedestrian", a2), f"pedestrian {a1} $>$ {a2}"))
        parts.append(sig(("granular", a1), ("pedestrian", a1), f"granular $>$ pedestrian at {a1}"))
        parts.append(sig(("granular", a2), ("pedestrian", a2), f"granular $>$ pedestrian at {a2}"))
    results["C5"] = {
        "verdict": verdict(parts) if parts else "not tested",
        "criterion": "each of the four orderings of Table 1 significant",
        "evidence": "; ".join(ev),
    }

    # C6: non-democratic and time-dependent forces.
    fo = read_csv(a.forces)
    band_cols = [c for c in fo[0] if c.startswith("frac_")] if fo else []
    parts, ev = [], []
    by_var = {}
    for r in fo:
        by_var.setdefault(r["variant"], []).append(r)
    for v, rows in by_var.items():
        top = [num(r["top10_share"]) for r in rows if math.isfinite(num(r["top10_share"]))]
        top_mean = sum(top) / len(top) if top else float("nan")
        nondemo = top_mean >= 0.2
        varies = False
        seeds = {r["seed"] for r in rows}
        for s in seeds:
            rs = [r for r in rows if r["seed"] == s]
            n = sum(num(r["n_particles"]) for r in rs) / len(rs)
            for c in band_cols:
                p = [num(r[c]) for r in rs]
                if len(p) < 3:
                    continue
                m = sum(p) / len(p)
                sd = math.sqrt(sum((x - m) ** 2 for x in p) / (len(p) - 1))
                if m > 0 and sd > math.sqrt(m * (1 - m) / n):
                    varies = True
        parts.append(nondemo and varies)
        ev.append(f"{v}: top 10\\% carry {f(top_mean * 100, 2)}\\% of the load, band fractions "
                  f"{'vary' if varies else 'do not vary'} beyond sampling noise")
    results["C6"] = {
        "verdict": verdict(parts) if parts else "not tested",
        "criterion": "in every Table 1 model the 10\\% most loaded particles carry $\\geq20$\\% of the "
                     "summed contact force (twice an equal share), and the fraction of particles in some "
                     "band varies over the force times by more than the binomial standard deviation",
        "evidence": "; ".join(ev),
    }

    # C7: pedestrian exponent 1.9 +- 0.1.
    pb = pub["power_law"]["pedestrian_beta"]
    plo, phi = pb["value"] - pb["err"], pb["value"] + pb["err"]
    ev = []
    if ped:
        v7 = "not reproduced"
        for form in FORMS:
            cis = [interval(x[3][form])[0] for x in ped if form in x[3]]
            g_hi = [interval(x[3][form])[0][1] for x in gran
                    if form in x[3] and conclusive(interval(x[3][form])[0])]
            if cis and all(overlaps(c, plo, phi) for c in cis):
                v7 = "reproduced"
            elif (v7 != "reproduced" and cis and g_hi
                  and all(conclusive(c) and c[0] > max(g_hi) for c in cis)):
                v7 = "partly"
        ev += [beta_text(e, g, forms) for e, g, _, forms in ped]
    else:
        v7 = "not tested"
    results["C7"] = {
        "verdict": v7,
        "criterion": f"with one of the two fitted forms, the 95\\% interval of every pedestrian "
                     f"exponent is narrower than {f(a.max_interval, 2)} and overlaps [{f(plo)}, {f(phi)}] (partly: with one form it lies above the "
                     f"intervals of all granular series, i.e. the deviation from Beverloo is seen but "
                     f"not its size)",
        "evidence": "; ".join(ev),
    }

    results["C8"] = judge_c8(a.helbing_verdict, a.social_verdict)

    texts = {c["id"]: c["text"] for c in pub["claims"]}
    out = {k: dict(v, text=texts.get(k, "")) for k, v in results.items()}
    out["_criteria"] = {"sigmas": S, "majority": M, "similar": a.similar,
                        "max_interval": a.max_interval}
    with open(a.json, "w") as fh:
        json.dump(out, fh, indent=1)

    lines = [r"% generated by workflow/scripts/claims.py -- do not edit",
             r"\begin{longtable}{@{}p{0.06\linewidth}p{0.25\linewidth}p{0.12\linewidth}p{0.49\linewidth}@{}}",
             r"\toprule claim & published & verdict & criterion and evidence \\ \midrule \endhead"]
    for k in sorted(results):
        r = results[k]
        lines.append(f"{k} & {esc(texts.get(k, ''))} & \\textbf{{{r['verdict']}}} & "
                     f"\\emph{{Criterion:}} {r['criterion']}. \\emph{{Evidence:}} {r['evidence']}. \\\\")
    lines += [r"\bottomrule", r"\end{longtable}"]
    write(a.tex, "\n".join(lines) + "\n")
    counts = {v: sum(r["verdict"] == v for r in results.values())
              for v in ("reproduced", "partly", "not reproduced", "not tested")}
    lines = [r"% generated by workflow/scripts/claims.py -- do not edit"]
    lines += [
        f"\\newcommand{{\\ClaimsReproduced}}{{{counts['reproduced']}}}",
        f"\\newcommand{{\\ClaimsPartly}}{{{counts['partly']}}}",
        f"\\newcommand{{\\ClaimsNotReproduced}}{{{counts['not reproduced']}}}",
        f"\\newcommand{{\\ClaimsNotTested}}{{{counts['not tested']}}}",
        f"\\newcommand{{\\ClaimSigmas}}{{{f(S, 2)}}}",
        f"\\newcommand{{\\ClaimMajority}}{{{f(M * 100, 2)}\\%}}",
    ]
    for k, r in results.items():
        lines.append(f"\\newcommand{{\\{macro_name('Verdict', k)}}}{{{r['verdict']}}}")
    write(a.vars, "\n".join(lines) + "\n")
    print(json.dumps({k: v["verdict"] for k, v in results.items()}))


if __name__ == "__main__":
    main()
