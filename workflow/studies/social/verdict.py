"""Faster-is-slower in the paper's model with and without social repulsion: the verdict per model,
and the paper's numbers and table.

    run(a): a.means, a.runs (data/social.csv, data/social_runs.csv), a.first_summary (a steady run's)
    -> a.json (data/social_verdict.json), a.vars, a.table (paper/generated/social_{vars,table}.tex)

The criterion (CRITERION below, written into the JSON file) is judged for every model (aspect ratio,
mu, repulsion, desire mode) at every exit width. Each test is scipy.stats.ttest_ind(equal_var=False,
alternative="greater"), a one-sided Welch test.
"""

import json
import math
import os
import warnings

import yaml

from pipeline.results import get
from pipeline.tex import esc, f, g, macro, num, p_is, read_csv, write
from pipeline.stats import LEVEL, welch  # LEVEL: the level of the T_k intervals in data/social.csv

MIN_N = 2  # samples a side for a Welch test
CRITERION = (
    "Faster-is-slower is seen in a model (aspect ratio, mu, repulsion, desire mode) at an exit width when, "
    "for some pair of neighbouring desired speeds v0 < v0' of the sweep, the flow rate Q (steady runs) at v0' is "
    "significantly lower than at v0, or the escape time T_k (the ceil({fraction:g} N)-th exit of a finite crowd) "
    "at v0' is significantly higher: a one-sided Welch t-test with p < {alpha:g} / m (Bonferroni over the "
    "m = 2 (number of v0 - 1) tests of the model and width). The samples of Q are the runs' flow rates when "
    "both speeds have at least {min_n} stable runs, otherwise the block rates of the single runs (blocks of one "
    "run treated as independent, a weaker test); a clogged steady run counts with no exit after it stopped. "
    "The samples of T_k are the runs that got that far (at least {min_n} a side, else that test is not made). "
    "'seen' when any test is significant, 'not seen' when at least one test could be made and none is, "
    "'inconclusive' when none could be made."
)


def welch_greater(a, b):
    """p of mean(a) > mean(b), or None when the test cannot be made (or both samples are constant)."""
    if len(a) < MIN_N or len(b) < MIN_N:
        return None, None
    if min(a) == max(a) and min(b) == max(b):  # both constant (a clog: no exit at either): no t
        return (None, 1.0) if a[0] <= b[0] else (None, None)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # zero variance both sides: t is NaN
        t, p = welch(a, b, "greater")
    if not math.isfinite(p):
        return None, None
    return t, p


def q_samples(at_a, at_b):
    """The Q samples of two points and their basis: the runs' flow rates when both have MIN_N stable
    steady runs, else the block rates of each point's first stable run ("blocks")."""
    def stable(rs):
        return [r for r in rs if r["kind"] == "steady" and math.isfinite(num(r["Q"]))]
    sa, sb = stable(at_a), stable(at_b)
    if len(sa) >= MIN_N and len(sb) >= MIN_N:
        return [num(r["Q"]) for r in sa], [num(r["Q"]) for r in sb], "runs"
    if sa and sb:
        return [float(x) for x in sa[0]["blocks"].split()], [float(x) for x in sb[0]["blocks"].split()], "blocks"
    return [], [], "none"


def judge(model, rows, runs, alpha):
    """The verdict of one model at one width; rows: its points of data/social.csv, by v0."""
    rows = sorted(rows, key=lambda r: num(r["v0"]))
    m = 2 * (len(rows) - 1)
    level = alpha / m if m else alpha
    tests = []
    for lo, hi in zip(rows, rows[1:]):
        pick = [r for r in runs if all(r[k] == model[k] for k in model)]
        at = {v: [r for r in pick if r["v0"] == v] for v in (lo["v0"], hi["v0"])}
        qa, qb, basis = q_samples(at[lo["v0"]], at[hi["v0"]])
        t, p = welch_greater(qa, qb)
        tests.append({"measure": "Q", "v0": lo["v0"], "v0_next": hi["v0"], "basis": basis,
                      "mean": num(lo["Q_mean"]), "mean_next": num(hi["Q_mean"]), "t": t, "p": p,
                      "significant": p is not None and p < level})
        ta = [num(r["Tk"]) for r in at[lo["v0"]] if r["kind"] == "evac" and math.isfinite(num(r["Tk"]))]
        tb = [num(r["Tk"]) for r in at[hi["v0"]] if r["kind"] == "evac" and math.isfinite(num(r["Tk"]))]
        t, p = welch_greater(tb, ta)
        tests.append({"measure": "T_k", "v0": lo["v0"], "v0_next": hi["v0"], "basis": "runs",
                      "mean": num(lo["Tk_mean"]), "mean_next": num(hi["Tk_mean"]), "t": t, "p": p,
                      "n": len(ta), "n_next": len(tb), "significant": p is not None and p < level})
    made = [x for x in tests if x["p"] is not None]
    sig = [x for x in made if x["significant"]]
    verdict = "seen" if sig else ("not seen" if made else "inconclusive")
    ps = [x["p"] for x in made]
    return {**model, "D": rows[0]["D"], "verdict": verdict, "tests_made": len(made), "tests": tests,
            "level": level, "smallest_p": min(ps) if ps else None, "significant": sig,
            "Q": {r["v0"]: num(r["Q_mean"]) for r in rows}, "Tk": {r["v0"]: num(r["Tk_mean"]) for r in rows},
            "clogged_evac": {r["v0"]: int(r["n_clogged"]) for r in rows},
            "clogged_steady": {r["v0"]: int(r["n_steady_clogged"]) for r in rows}}


def listing(texts):
    return texts[0] if len(texts) == 1 else ", ".join(texts[:-1]) + " and " + texts[-1]


def cell(values, errs=None):
    out = []
    for i, v in enumerate(values):
        if not math.isfinite(v):
            out.append("--")
        else:
            out.append(f(v, 2) if v < 10 else f(v, 3))
    return ", ".join(out)


def evidence(r):
    """One line: where faster-is-slower was seen, or the smallest p."""
    if r["significant"]:
        x = r["significant"][0]
        way = "Q falls" if x["measure"] == "Q" else "T_k rises"
        return f"{way} {x['v0']}$\\to${x['v0_next']}, {p_is(x['p'])}"
    if r["smallest_p"] is not None:
        return f"smallest {p_is(r['smallest_p'])} ({r['tests_made']} tests)"
    return "no test possible"


def table(results, v0_texts):
    out = [r"% generated by workflow/studies/social/verdict.py -- do not edit",
           r"\begin{longtable}{@{}llllrp{0.14\linewidth}p{0.14\linewidth}p{0.08\linewidth}p{0.24\linewidth}@{}}",
           r"\toprule aspect & $\mu$ & repulsion & desire & $D/d$ & $Q$ (1/s) & $T_k$ (s) & verdict & evidence \\",
           r" & & & & & \multicolumn{2}{l}{at $v_0$ = " + esc(", ".join(v0_texts)) + r" m/s} & & \\ \midrule \endhead"]
    for r in results:
        q = [r["Q"][v] for v in v0_texts]
        tk = [r["Tk"][v] for v in v0_texts]
        out.append(f"{esc(r['aspect'])} & {esc(r['mu'])} & {esc(r['rep'])} & {esc(r['desire'])} & {esc(r['D'])} & "
                   f"{cell(q)} & {cell(tk)} & {r['verdict']} & {evidence(r)} \\\\")
    out += [r"\bottomrule", r"\end{longtable}"]
    return "\n".join(out) + "\n"


def run(a):
    """a: means, runs (the aggregate's CSVs), first_summary (a steady run's summary.json, scene.yaml beside
    it), alpha, tau, g, fraction, published (config/published.yaml), seeds, profile, json, vars, table."""

    means, runs = read_csv(a.means), read_csv(a.runs)
    with open(a.published) as fh:
        hb = yaml.safe_load(fh)["helbing_escape_panic"]["setup"]
    keys = ("aspect", "mu", "rep", "desire")
    groups = {}
    for r in means:
        groups.setdefault((*[r[k] for k in keys], r["D"]), []).append(r)
    results = []
    for key, rows in groups.items():
        model = dict(zip(keys, key[:4]))
        results.append(judge({**model, "D": key[4]}, rows, runs, a.alpha))
    v0_texts = sorted({r["v0"] for r in means}, key=num)

    def count(rep, verdict):
        return sum(r["rep"] == rep and r["verdict"] == verdict for r in results)

    doc = {"criterion": CRITERION.format(alpha=a.alpha, min_n=MIN_N, fraction=a.fraction),
           "profile": a.profile, "alpha": a.alpha, "seeds_per_point": a.seeds, "v0": [num(v) for v in v0_texts],
           "models": results,
           "counts": {rep: {v: count(rep, v) for v in ("seen", "not seen", "inconclusive")}
                      for rep in ("none", "social")}}
    os.makedirs(os.path.dirname(a.json) or ".", exist_ok=True)
    with open(a.json + ".tmp", "w") as fh:
        json.dump(doc, fh, indent=1)
        fh.write("\n")
    os.replace(a.json + ".tmp", a.json)

    # mu = 0 against the first other mu at the same (aspect, rep, desire, D, v0): does friction matter?
    def mu_diff(rep):
        by = {(r["aspect"], r["mu"], r["rep"], r["desire"], r["D"], r["v0"]): num(r["Q_mean"]) for r in means}
        diffs = []
        for (asp, mu, rp, de, D, v0), q in by.items():
            if rp == rep and num(mu) == 0:
                for (asp2, mu2, rp2, de2, D2, v02), q2 in by.items():
                    if (asp2, rp2, de2, D2, v02) == (asp, rp, de, D, v0) and num(mu2) != 0:
                        if math.isfinite(q) and math.isfinite(q2):
                            diffs.append(abs(q - q2))
        return max(diffs) if diffs else float("nan")

    with open(os.path.join(os.path.dirname(a.first_summary), "scene.yaml")) as fh:
        scene = yaml.safe_load(fh)
    with open(a.first_summary) as fh:
        first = json.load(fh)
    evac = [r for r in runs if r["kind"] == "evac"]
    steady = [r for r in runs if r["kind"] == "steady"]
    mass = float(get(scene, "particles.density")) * math.pi * (float(get(scene, "particles.diameter")) / 2) ** 2
    B = float(get(scene, "social.B"))
    m = ["% generated by workflow/studies/social/verdict.py -- do not edit",
         macro("SoA", g(float(get(scene, "social.A")))), macro("SoB", g(B)),
         macro("SoRange", g(float(get(scene, "social.range")))),
         macro("SoTruncation", f"\\ensuremath{{{f(math.exp(-float(get(scene, 'social.range')) / B) * 1e5, 2)}\\times10^{{-5}}}}"),
         macro("SoMass", f(mass)), macro("SoD", g(float(get(scene, "particles.diameter")))),
         macro("SoAOverM", f(float(get(scene, "social.A")) / mass)),
         macro("SoBOverD", f(B / float(get(scene, "particles.diameter")))),
         macro("SoPubA", g(float(hb["A"]))), macro("SoPubB", g(float(hb["B"]))),
         macro("SoPubMass", g(float(hb["mass"]))), macro("SoPubDiam", g(float(sum(hb["radius"])))),
         macro("SoPubAOverM", f(float(hb["A"]) / float(hb["mass"]))),
         macro("SoPubBOverD", f(float(hb["B"]) / float(sum(hb["radius"])))),
         macro("SoFraction", g(100 * a.fraction)), macro("SoLevel", g(100 * LEVEL)),
         macro("SoTau", g(a.tau)), macro("SoG", g(a.g)), macro("SoAlpha", g(a.alpha)),
         macro("SoSeeds", a.seeds), macro("SoVZeroList", listing(v0_texts)),
         macro("SoAspects", listing(sorted({r["aspect"] for r in means}, key=num))),
         macro("SoMus", listing(sorted({r["mu"] for r in means}, key=num))),
         macro("SoWidths", listing(sorted({r["D"] for r in means}, key=num))),
         macro("SoNSteady", steady[0]["particles"] if steady else "--"),
         macro("SoNEvac", evac[0]["particles"] if evac else "--"),
         macro("SoTransient", g(float(get(scene, "measure.transient")))),
         macro("SoWindow", g(float(get(scene, "measure.window")))),
         macro("SoBlocks", get(scene, "measure.blocks")),
         macro("SoClogTime", g(float(get(scene, "measure.clog_time")))),
         macro("SoDtMs", f(1e3 * float(first["dt"]))),
         macro("SoRuns", len(runs)), macro("SoModels", len(results)),
         macro("SoWallMin", f(sum(num(r["wall_seconds"]) for r in runs) / 60, 2)),
         macro("SoSteadyClogged", sum(r["status"] == "clogged" for r in steady)),
         macro("SoEvacClogged", sum(r["outcome"] == "clogged" for r in evac)),
         macro("SoEvacEvacuated", sum(r["outcome"] == "evacuated" for r in evac)),
         macro("SoMuDiffSocial", f(mu_diff("social"), 2)), macro("SoMuDiffNone", f(mu_diff("none"), 2))]
    for rep, tag in (("none", "None"), ("social", "Social")):
        for v, vt in (("seen", "Seen"), ("not seen", "NotSeen"), ("inconclusive", "Inconclusive")):
            m.append(macro(f"So{tag}{vt}", doc["counts"][rep][v]))
        m.append(macro(f"So{tag}Models", sum(r["rep"] == rep for r in results)))
    write(a.vars, "\n".join(m) + "\n")
    write(a.table, table(results, v0_texts))
    for r in results:
        print(r["aspect"], r["mu"], r["rep"], r["desire"], r["D"], r["verdict"], evidence(r))
    print(f"social: {json.dumps(doc['counts'])} -> {a.json}")

