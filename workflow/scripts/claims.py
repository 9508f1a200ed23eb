#!/usr/bin/env python3
"""Judge the paper's claims C1-C8 (published.yaml) on the data, by criteria stated here and in the
table this script writes (paper/generated/claims.tex) and data/claims.json.

Each claim is split into parts; each part *holds*, *fails*, is *inconclusive* (the data cannot
decide: an interval too wide, an equivalence neither shown nor refuted, a failed fit) or
*untestable at this precision* (the confidence interval of a difference is wider than the gap it
is asked to order), or *not tested* (no data). A claim is *reproduced* when every part holds,
*partly* when some hold and some fail, *not reproduced* when some fail and none holds,
*untestable* / *inconclusive* when none fails and some cannot be decided (untestable if any part
is), *not tested* when no part has data (combine()).

- Significance (C2 mu = 0 above, C3, C4 largest v0 above smallest): a difference exceeds SIGMAS
  combined standard errors sqrt(err1^2 + err2^2) (Q_err of data/<exp>.csv), at a fraction
  MAJORITY of the widths both series share.
- "Similar" (C2 mu != 0): an equivalence test, TOST with two one-sided Welch tests on the seeds'
  flow rates (data/<exp>_runs.csv), margin SIMILAR x the mean flow rate, level ALPHA; holds when
  equivalence is shown at >= MAJORITY of the widths, fails when a difference beyond the margin is
  shown at so many widths that the majority cannot be reached, inconclusive otherwise.
- "No significant decrease" (C4): one-sided Welch tests of every neighbouring pair of v0 at every
  width, Holm's step-down correction over all of them at level ALPHA (family-wise error ALPHA,
  whatever the number of tests).
- Orderings of Table 1 (C5): a difference significant either way decides its ordering; otherwise the
  95 % interval of each difference (Student t, n1 + n2 - 2 degrees
  of freedom, on sqrt(err1^2 + err2^2)) is compared with the published gap it is asked to order
  (relative gap x our mean): wider -> untestable at this precision; otherwise holds when the
  difference exceeds SIGMAS standard errors, fails when not.
- Exponents (C1, C7): the covariance interval of exitflow-fit (scaled by max(1, chi2/dof), Student
  t; the bootstrap over 2-3 seeds undercovers and is not used); a series whose fit failed counts
  (inconclusive), one refused for lack of degrees of freedom is not tested. A part is inconclusive
  when its interval is wider than MAX_INTERVAL or cannot tell Beverloo's 3/2 from the pedestrian
  1.9 (contains both); the form fails where its chi2 goodness of fit rejects it (p < ALPHA, scipy
  chi2). Both fitted forms, the plain power law and the Beverloo form with k, are judged; the
  paper does not say which it fitted; the better verdict counts.
- C6 "non-democratic": the top 10 % of the relative loads (f_sum over a smooth load field fitted to
  the position, forces.py) carry >= 2 equal shares (TOP10_SHARE), by the one-sided Student t bound
  over seeds (each seed's mean over force times): a load that only grows with depth is democratic.
  "Changes with time": a one-way ANOVA (scipy f_oneway) of each band's fraction over the force
  times, the seeds as replicates (between-time vs between-seed variance), Holm over the bands.

C8 (faster-is-slower from a social repulsion) is judged from data/social_verdict.json (the paper's
model with and without repulsion, workflow/scripts/social_verdict.py) and data/helbing_verdict.json
(Helbing's room); its criterion is in judge_c8().
"""

import argparse
import json
import math
import os
import sys

import numpy as np
import yaml
from scipy import stats

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # workflow/: the pipeline package
from pipeline.tex import esc, f, macro_name, num, read_csv, write  # noqa: E402

HOLDS, FAILS, INCONCLUSIVE, UNTESTABLE, NOT_TESTED = "holds", "fails", "inconclusive", "untestable", "not tested"
VERDICTS = ("reproduced", "partly", "not reproduced", "inconclusive", "untestable", "not tested")
# best first: with two fitted forms the better verdict counts
RANK = ("reproduced", "partly", "inconclusive", "untestable", "not reproduced", "not tested")
BEVERLOO_BETA = 1.5  # Beverloo's exponent in 2D (dimensional analysis), the theory value of C1
TOP10_SHARE = 0.2  # C6: the 10 % most loaded carry at least twice an equal share (2 x 10 %)


def combine(parts):
    """A claim's verdict from its parts' outcomes (module docstring)."""
    parts = list(parts)
    if not parts or all(p == NOT_TESTED for p in parts):
        return "not tested"
    if all(p == HOLDS for p in parts):
        return "reproduced"
    if FAILS in parts:
        return "partly" if HOLDS in parts else "not reproduced"
    return "untestable" if UNTESTABLE in parts else "inconclusive"


def best(verdicts):
    return min(verdicts, key=RANK.index) if verdicts else "not tested"


def holm(pvalues, alpha):
    """Holm's step-down rejections (family-wise error <= alpha) of a list of p values."""
    p = np.asarray(pvalues, dtype=float)
    reject = np.zeros(len(p), dtype=bool)
    for rank, i in enumerate(np.argsort(p)):
        if not p[i] <= alpha / (len(p) - rank):
            break
        reject[i] = True
    return reject


def series(rows):
    """value -> {D_over_d: (Q, err)} of the points with a flow rate."""
    out = {}
    for r in rows:
        q, e = num(r["Q_mean"]), num(r["Q_err"])
        if math.isfinite(q):
            out.setdefault(r["value"], {})[round(num(r["D_over_d"]), 6)] = (q, e if math.isfinite(e) else 0.0)
    return out


def seed_values(rows):
    """value -> {D_over_d: array of the flow rates of the runs with status ok} (data/<exp>_runs.csv): the
    column Q (the flowing-state rate where the clog breaker is on, aggregate.py), else flow_rate."""
    out = {}
    for r in rows:
        q = num(r["Q"]) if r.get("Q") not in (None, "") else num(r["flow_rate"])
        if r.get("status") == "ok" and math.isfinite(q):
            out.setdefault(r["value"], {}).setdefault(round(num(r["D_over_d"]), 6), []).append(q)
    return {v: {x: np.array(q) for x, q in d.items()} for v, d in out.items()}


def compare(a, b, sigmas):
    """Points where a > b significantly, where b > a significantly, and relative differences."""
    common = sorted(set(a) & set(b))
    higher = sum(a[x][0] - b[x][0] > sigmas * math.hypot(a[x][1], b[x][1]) for x in common)
    lower = sum(b[x][0] - a[x][0] > sigmas * math.hypot(a[x][1], b[x][1]) for x in common)
    rel = [abs(a[x][0] - b[x][0]) / (0.5 * (a[x][0] + b[x][0])) for x in common]
    return common, higher, lower, rel


def welch_p(a, b, alternative, shift=0.0):
    """p of the Welch test of mean(a) - mean(b) against `shift` (alternative 'less'/'greater');
    1 (no evidence) when it cannot be computed (fewer than 2 values, no spread)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if len(a) < 2 or len(b) < 2:
        return float("nan")
    p = stats.ttest_ind(a - shift, b, equal_var=False, alternative=alternative).pvalue
    return float(p) if math.isfinite(p) else 1.0


def tost(a, b, margin):
    """(p of equivalence |mean(a) - mean(b)| < margin, p of a difference beyond the margin):
    two one-sided Welch tests each (TOST; the second is Bonferroni-corrected over its two sides)."""
    p_eq = max(welch_p(a, b, "greater", -margin), welch_p(a, b, "less", margin))
    p_diff = min(1.0, 2 * min(welch_p(a, b, "greater", margin), welch_p(a, b, "less", -margin)))
    return p_eq, p_diff


def load_fits(paths):
    """[(experiment, group, model, {"power": fit, "beverloo": fit, "beverloo_fixed": fit})] of
    every fitted series, failed fits included (they count)."""
    out = []
    for p in paths:
        exp = os.path.basename(p)[: -len("_fit.json")]
        with open(p) as fh:
            fits = json.load(fh)["fits"]
        means = read_csv(os.path.join(os.path.dirname(p), f"{exp}.csv"))
        model_of = {r["value"]: r["model"] for r in means}
        groups = {}
        for fit in fits:
            groups.setdefault(fit["group"], {})[fit["model"]] = fit
        for g, forms in groups.items():
            out.append((exp, g, model_of.get(g, ""), forms))
    return out


FORMS = {"power": "plain $C(D/d)^\\beta$", "beverloo": "Beverloo $C(D/d-k)^\\beta$"}


def chi2_p(fit):
    """Goodness of fit: P(chi2_dof >= chi2) (scipy), None without a converged fit with dof > 0."""
    if not fit or not fit.get("converged") or not fit.get("dof", 0) > 0:
        return None
    return float(stats.chi2.sf(fit["chi2"], fit["dof"]))


def exponent_part(fit, lo, hi, max_width, alpha, tell_apart):
    """(outcome, text) of one series' exponent with one form against the range [lo, hi]."""
    if fit is None:
        return NOT_TESTED, "no fit"
    if not fit.get("converged"):
        msg = fit.get("message", "")
        return (NOT_TESTED if "degrees of freedom" in msg else INCONCLUSIVE), f"no fit ({esc(msg)})"
    ci = fit.get("beta_ci_cov")
    p = chi2_p(fit)
    text = (f"{f(fit['beta'])} [{f(ci[0])}, {f(ci[1])}]" if ci else f"{f(fit['beta'])} (no interval)") + \
        (f", $\\chi^2$ $p$ = {f(p, 2)}" if p is not None else "")
    if p is not None and p < alpha:
        return FAILS, text + " (form rejected)"
    if not ci or ci[1] - ci[0] > max_width or (ci[0] <= min(tell_apart) and ci[1] >= max(tell_apart)):
        return INCONCLUSIVE, text + " (inconclusive)"
    return (HOLDS if ci[0] <= hi and ci[1] >= lo else FAILS), text


def judge_c1(gran, lo, hi, max_width, alpha, tell):
    """Granular exponents in [lo, hi], with either fitted form (the better verdict); tell: the two
    exponents an interval must tell apart (3/2 and the published pedestrian one)."""
    per_form, ev = {}, []
    for form, label in FORMS.items():
        parts = [exponent_part(forms.get(form), lo, hi, max_width, alpha, tell) for _, _, _, forms in gran]
        per_form[form] = combine(p for p, _ in parts)
        ev.append(f"{label}: {per_form[form]} ({sum(p == HOLDS for p, _ in parts)} of {len(parts)} series agree, "
                  f"{sum(p == FAILS for p, _ in parts)} disagree, "
                  f"{sum(p in (INCONCLUSIVE, NOT_TESTED) for p, _ in parts)} undecided: "
                  + "; ".join(f"{esc(e)} {esc(g)} {t}" for (e, g, _, _), (_, t) in zip(gran, parts)) + ")")
    return {
        "verdict": best(list(per_form.values())) if gran else "not tested",
        "criterion": f"with one of the two fitted forms, the 95\\% covariance interval of the exponent of every "
                     f"granular series overlaps [{lo}, {hi}]; a series is undecided when its interval is wider than "
                     f"{f(max_width, 2)} or contains both {f(tell[0])} and {f(tell[1])} (inconclusive), "
                     f"or its fit failed; a form fails where its $\\chi^2$ rejects it ($p<{f(alpha, 2)}$)",
        "evidence": "; ".join(ev),
        "per_form": per_form,
    }


def judge_c7(ped, gran, plo, phi, max_width, alpha, tell):
    """Pedestrian exponents in [plo, phi]; partly: above every conclusive granular interval."""
    per_form, ev = {}, []
    for form, label in FORMS.items():
        parts = [exponent_part(forms.get(form), plo, phi, max_width, alpha, tell) for _, _, _, forms in ped]
        v = combine(p for p, _ in parts)
        g_hi = [forms[form]["beta_ci_cov"][1] for _, _, _, forms in gran
                if exponent_part(forms.get(form), 0, 0, max_width, alpha, tell)[0] in (HOLDS, FAILS)]
        cis = [forms.get(form, {}).get("beta_ci_cov") for _, _, _, forms in ped]
        if (v == "not reproduced" and g_hi and all(p in (HOLDS, FAILS) for p, _ in parts)
                and all(c[0] > max(g_hi) for c in cis)):
            v = "partly"
        per_form[form] = v
        ev.append(f"{label}: {v} (" + "; ".join(f"{esc(e)} {esc(g)} {t}" for (e, g, _, _), (_, t) in zip(ped, parts)) + ")")
    return {
        "verdict": best(list(per_form.values())) if ped else "not tested",
        "criterion": f"with one of the two fitted forms, the 95\\% covariance interval of every pedestrian exponent "
                     f"overlaps [{f(plo)}, {f(phi)}], undecided as in C1 (a failed fit counts); partly: with one form every "
                     f"pedestrian interval is conclusive and lies above those of all conclusive granular series",
        "evidence": "; ".join(ev),
        "per_form": per_form,
    }


def judge_c2(means, runs, sigmas, majority, similar, alpha):
    """mu != 0 similar (TOST), mu = 0 significantly higher."""
    zero = [v for v in means if num(v) == 0]
    nonzero = [v for v in means if num(v) != 0 and math.isfinite(num(v))]
    parts, ev = [], []
    if len(nonzero) >= 2:
        for i in range(len(nonzero)):
            for j in range(i + 1, len(nonzero)):
                a, b = runs.get(nonzero[i], {}), runs.get(nonzero[j], {})
                common = sorted(set(a) & set(b))
                eq = diff = 0
                for x in common:
                    margin = similar * 0.5 * (a[x].mean() + b[x].mean())
                    p_eq, p_diff = tost(a[x], b[x], margin)
                    eq += p_eq < alpha
                    diff += p_diff < alpha
                n = len(common)
                parts.append(NOT_TESTED if not n else HOLDS if eq >= majority * n
                             else FAILS if n - diff < majority * n else INCONCLUSIVE)
                ev.append(f"$\\mu={nonzero[i]}$ vs {nonzero[j]}: equivalent within $\\pm${f(similar * 100, 2)}\\% "
                          f"(TOST, $p<{f(alpha, 2)}$) at {eq} of {n} widths, different beyond it at {diff} ({parts[-1]})")
    else:
        parts.append(NOT_TESTED)
        ev.append("similarity of $\\mu\\neq0$ series not testable (fewer than two such values)")
    if zero and nonzero:
        for v in nonzero:
            common, higher, lower, _ = compare(means[zero[0]], means[v], sigmas)
            parts.append(HOLDS if common and higher / len(common) >= majority else FAILS if common else NOT_TESTED)
            ev.append(f"$\\mu=0$ above $\\mu={v}$ at {higher} of {len(common)} widths")
    return {
        "verdict": combine(parts),
        "criterion": f"$\\mu\\neq0$ series equivalent within $\\pm{f(similar * 100, 2)}$\\% of the flow rate (TOST of "
                     f"two one-sided Welch tests on the seeds, $p<{f(alpha, 2)}$) and $\\mu=0$ significantly higher "
                     f"({f(sigmas, 2)} combined standard errors), each at $\\geq{f(majority * 100, 2)}$\\% of the widths",
        "evidence": "; ".join(ev),
    }


def judge_c3(po, sigmas, majority):
    """poly above mono at most widths, and the gap growing with D/d (weighted slope)."""
    parts, ev = [], []
    if "mono" in po and "poly" in po:
        common, higher, lower, _ = compare(po["poly"], po["mono"], sigmas)
        parts.append(HOLDS if common and higher / len(common) >= majority else FAILS)
        ev.append(f"poly above mono at {higher} of {len(common)} widths (below at {lower})")
        if len(common) >= 3:
            xs = np.array(common)
            gaps = np.array([po["poly"][x][0] - po["mono"][x][0] for x in common])
            errs = np.array([max(math.hypot(po["poly"][x][1], po["mono"][x][1]), 1e-12) for x in common])
            w = 1 / errs ** 2
            mx = np.sum(w * xs) / np.sum(w)
            sxx = np.sum(w * (xs - mx) ** 2)
            slope = np.sum(w * (xs - mx) * gaps) / sxx
            se = math.sqrt(1 / sxx)
            parts.append(HOLDS if slope > sigmas * se else FAILS)
            ev.append(f"slope of the gap vs $D/d$: {f(slope)} $\\pm$ {f(se)} s$^{{-1}}$")
    return {
        "verdict": combine(parts),
        "criterion": f"poly significantly above mono at $\\geq{f(majority * 100, 2)}$\\% of the widths, and the "
                     f"weighted slope of the gap vs $D/d$ positive by more than {f(sigmas, 2)} standard errors",
        "evidence": "; ".join(ev),
    }


def speed_drops(runs, means, alpha):
    """Holm-corrected one-sided Welch tests of a decrease between neighbouring v0 at every width:
    (number of tests, number rejected, smallest p)."""
    vs = sorted((v for v in means if math.isfinite(num(v))), key=num)
    pvals = []
    for lo, hi in zip(vs, vs[1:]):
        for x in sorted(set(means[lo]) & set(means[hi])):
            a, b = runs.get(hi, {}).get(x, []), runs.get(lo, {}).get(x, [])
            p = welch_p(a, b, "less")
            if not math.isfinite(p):  # one seed: a z test on the error bars
                (qa, ea), (qb, eb) = means[hi][x], means[lo][x]
                s = math.hypot(ea, eb)
                p = float(stats.norm.cdf((qa - qb) / s)) if s > 0 else 1.0
            pvals.append(p)
    return len(pvals), int(holm(pvals, alpha).sum()), (min(pvals) if pvals else None)


def judge_c4(means, runs, sigmas, majority, alpha):
    vs = sorted((v for v in means if math.isfinite(num(v))), key=num)
    parts, ev = [], []
    if len(vs) >= 2:
        common, higher, lower, _ = compare(means[vs[-1]], means[vs[0]], sigmas)
        parts.append(HOLDS if common and higher / len(common) >= majority else FAILS)
        ev.append(f"$v_0={vs[-1]}$ above $v_0={vs[0]}$ at {higher} of {len(common)} widths")
        m, rejected, pmin = speed_drops(runs, means, alpha)
        parts.append(HOLDS if rejected == 0 else FAILS)
        ev.append(f"significant decreases between neighbouring $v_0$ (one-sided Welch, Holm over {m} tests at "
                  f"{f(alpha, 2)}): {rejected}" + (f", smallest $p$ = {f(pmin, 2)}" if pmin is not None else ""))
    return {
        "verdict": combine(parts),
        "criterion": f"largest $v_0$ significantly above smallest at $\\geq{f(majority * 100, 2)}$\\% of the widths, "
                     f"and no decrease between neighbouring $v_0$ significant after Holm's correction over all "
                     f"pairs and widths (family-wise level {f(alpha, 2)})",
        "evidence": "; ".join(ev),
    }


def ordering_part(x, y, pub_x, pub_y, sigmas, level=0.95):
    """(outcome, text) of 'x > y' for x = (Q, err, n) measured and pub_* the published values."""
    (qx, ex, nx), (qy, ey, ny) = x, y
    se = math.hypot(ex, ey)
    dof = max(1, nx + ny - 2)
    width = 2 * stats.t.ppf(0.5 + level / 2, dof) * se
    gap = abs(pub_x - pub_y) / (0.5 * (pub_x + pub_y)) * 0.5 * (qx + qy)  # published relative gap, our scale
    text = (f"{f(qx)} vs {f(qy)}, difference {f(qx - qy)} with a {f(level * 100, 2)}\\% interval "
            f"{f(width)} wide, published gap {f(gap)}")
    # Our own difference decides where it is significant (either way: beyond `sigmas` standard errors
    # and outside its 95 % interval, which is wider with few seeds); where it is not, it is untestable
    # when our interval is wider than the published gap (the gap could not have shown).
    threshold = max(sigmas * se, width / 2)
    if qx - qy > threshold:
        return HOLDS, text + " (holds)"
    if qy - qx > threshold:
        return FAILS, text + " (reversed)"
    if width > gap:
        return UNTESTABLE, text + " (not significant; untestable at this precision)"
    return FAILS, text + " (does not hold: not significant where the published gap would show)"


def judge_c5(t1, pub_t1, sigmas):
    """t1: (model, aspect) -> (Q, err, n); pub_t1: published.yaml table1."""
    aspects = sorted({k[1] for k in t1})
    parts, ev = [], []
    if len(aspects) == 2 and len(t1) == 4:
        a1, a2 = aspects

        def pub(model, asp):
            return float(pub_t1[model][f"aspect_{asp:.1f}"])

        for (mx, ax), (my, ay), what in ((("granular", a1), ("granular", a2), f"granular {a1} $>$ {a2}"),
                                         (("pedestrian", a1), ("pedestrian", a2), f"pedestrian {a1} $>$ {a2}"),
                                         (("granular", a1), ("pedestrian", a1), f"granular $>$ pedestrian at {a1}"),
                                         (("granular", a2), ("pedestrian", a2), f"granular $>$ pedestrian at {a2}")):
            p, text = ordering_part(t1[(mx, ax)], t1[(my, ay)], pub(mx, ax), pub(my, ay), sigmas)
            parts.append(p)
            ev.append(f"{what}: {text}")
    return {
        "verdict": combine(parts),
        "criterion": f"each of the four orderings of the original Table 1 significant ({f(sigmas, 2)} combined "
                     f"standard errors); where our difference is not significant, untestable at this precision if its "
                     f"95\\% interval (Student $t$) is wider than the published gap",
        "evidence": "; ".join(ev),
    }


def judge_c6(rows, alpha):
    """rows: data/forces.csv. Per variant: relative top-10 share >= TOP10_SHARE (t bound over
    seeds) and some band fraction varying over the force times beyond the seeds' scatter (ANOVA)."""
    band_cols = [c for c in rows[0] if c.startswith("frac_")] if rows else []
    parts, ev = [], []
    by_var = {}
    for r in rows:
        by_var.setdefault(r["variant"], []).append(r)
    for v, rs in by_var.items():
        seeds = sorted({r["seed"] for r in rs})
        per_seed = [np.nanmean([num(r["top10_share_relative"]) for r in rs if r["seed"] == s]) for s in seeds]
        per_seed = np.array([x for x in per_seed if math.isfinite(x)])
        if len(per_seed) >= 2:
            m, sem = per_seed.mean(), per_seed.std(ddof=1) / math.sqrt(len(per_seed))
            q = stats.t.ppf(1 - alpha, len(per_seed) - 1)
            lo_b, hi_b = m - q * sem, m + q * sem
            nondemo = HOLDS if lo_b >= TOP10_SHARE else FAILS if hi_b < TOP10_SHARE else INCONCLUSIVE
        else:
            m, lo_b, hi_b, nondemo = (per_seed.mean() if len(per_seed) else float("nan")), float("nan"), float("nan"), INCONCLUSIVE
        raw = np.nanmean([num(r["top10_share"]) for r in rs])
        pvals = []
        for c in band_cols:
            groups = {}
            for r in rs:
                if math.isfinite(num(r[c])):
                    groups.setdefault(r["K"], []).append(num(r[c]))
            groups = [g for g in groups.values() if g]
            within = sum(len(g) - 1 for g in groups)
            if len(groups) >= 2 and within > 0 and np.var(np.concatenate(groups)) > 0:
                with np.errstate(all="ignore"):
                    p = stats.f_oneway(*groups).pvalue
                pvals.append(float(p) if math.isfinite(p) else 1.0)
        if pvals:
            nvary = int(holm(pvals, alpha).sum())
            varies = HOLDS if nvary else FAILS
        else:
            nvary, varies = 0, NOT_TESTED
        parts += [nondemo, varies]
        ev.append(f"{esc(v)}: top 10\\% carry {f(raw * 100, 2)}\\% of the load, {f(m * 100, 2)}\\% of the load "
                  f"relative to a smooth load field (one-sided {f((1 - alpha) * 100, 2)}\\% bounds over {len(per_seed)} "
                  f"seeds {f(lo_b * 100, 2)}--{f(hi_b * 100, 2)}\\%, {nondemo}); band fractions vary over times beyond "
                  f"the seeds' scatter in {nvary} of {len(pvals)} bands (ANOVA, Holm; "
                  + (f"smallest $p$ = {f(min(pvals), 2)}" if pvals else "no band testable") + f", {varies})")
    return {
        "verdict": combine(parts),
        "criterion": f"in every model of the original Table 1 the 10\\% largest relative loads (summed contact force "
                     f"over a quadratic fit of it to the particle's position, so that a load growing only with depth "
                     f"is democratic) carry $\\geq{f(TOP10_SHARE * 100, 2)}$\\% of the relative load (twice an equal "
                     f"share; one-sided Student $t$ bound over seeds), and the fraction of particles in some force band "
                     f"varies between force times more than between seeds (one-way ANOVA over times, seeds as "
                     f"replicates, Holm over the bands, level {f(alpha, 2)})",
        "evidence": "; ".join(ev),
    }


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
    for k in ("friction", "friction-runs", "poly", "speed", "speed-runs", "table1", "forces", "published",
              "json", "tex", "vars", "pedestrian", "helbing-verdict", "social-verdict"):
        ap.add_argument("--" + k, required=True)
    ap.add_argument("--sigmas", type=float, default=2.0)
    ap.add_argument("--majority", type=float, default=0.8)
    ap.add_argument("--similar", type=float, default=0.1)
    ap.add_argument("--max-interval", type=float, default=0.6)
    ap.add_argument("--alpha", type=float, default=0.05)
    ap.add_argument("fits", nargs="*")
    a = ap.parse_args()
    if not 0 < a.alpha < 1:
        raise SystemExit(f"claims.py: claims.alpha = {a.alpha} (config) must lie in (0, 1)")
    with open(a.published) as fh:
        pub = yaml.safe_load(fh)
    S, M = a.sigmas, a.majority
    results = {}

    fits = load_fits(a.fits)
    gran = [x for x in fits if x[2] == "granular"]
    ped = [x for x in fits if x[0] == a.pedestrian]
    pb = pub["power_law"]["pedestrian_beta"]
    tell = (BEVERLOO_BETA, float(pb["value"]))
    lo, hi = pub["power_law"]["granular_beta_range"]
    results["C1"] = judge_c1(gran, lo, hi, a.max_interval, a.alpha, tell)
    results["C2"] = judge_c2(series(read_csv(a.friction)), seed_values(read_csv(a.friction_runs)),
                             S, M, a.similar, a.alpha)
    results["C3"] = judge_c3(series(read_csv(a.poly)), S, M)
    results["C4"] = judge_c4(series(read_csv(a.speed)), seed_values(read_csv(a.speed_runs)), S, M, a.alpha)
    t1 = {(r["model"], round(num(r["aspect_ratio"]), 3)): (num(r["Q_mean"]), num(r["Q_err"]), int(num(r["n_ok"])))
          for r in read_csv(a.table1)}
    results["C5"] = judge_c5(t1, pub["table1"], S)
    results["C6"] = judge_c6(read_csv(a.forces), a.alpha)
    results["C7"] = judge_c7(ped, gran, pb["value"] - pb["err"], pb["value"] + pb["err"], a.max_interval,
                             a.alpha, tell)
    results["C8"] = judge_c8(a.helbing_verdict, a.social_verdict)

    texts = {c["id"]: c["text"] for c in pub["claims"]}
    out = {k: dict(v, text=texts.get(k, "")) for k, v in results.items()}
    out["_criteria"] = {"sigmas": S, "majority": M, "similar": a.similar,
                        "max_interval": a.max_interval, "alpha": a.alpha}
    write(a.json, json.dumps(out, indent=1) + "\n")

    lines = [r"% generated by workflow/scripts/claims.py -- do not edit",
             r"\begin{longtable}{@{}p{0.06\linewidth}p{0.25\linewidth}p{0.12\linewidth}p{0.49\linewidth}@{}}",
             r"\toprule claim & published & verdict & criterion and evidence \\ \midrule \endhead"]
    for k in sorted(results):
        r = results[k]
        lines.append(f"{k} & {esc(texts.get(k, ''))} & \\textbf{{{r['verdict']}}} & "
                     f"\\emph{{Criterion:}} {r['criterion']}. \\emph{{Evidence:}} {r['evidence']}. \\\\")
    lines += [r"\bottomrule", r"\end{longtable}"]
    write(a.tex, "\n".join(lines) + "\n")

    counts = {v: sum(r["verdict"] == v for r in results.values()) for v in VERDICTS}
    lines = [r"% generated by workflow/scripts/claims.py -- do not edit"]
    lines += [
        f"\\newcommand{{\\ClaimsReproduced}}{{{counts['reproduced']}}}",
        f"\\newcommand{{\\ClaimsPartly}}{{{counts['partly']}}}",
        f"\\newcommand{{\\ClaimsNotReproduced}}{{{counts['not reproduced']}}}",
        f"\\newcommand{{\\ClaimsInconclusive}}{{{counts['inconclusive']}}}",
        f"\\newcommand{{\\ClaimsUntestable}}{{{counts['untestable']}}}",
        f"\\newcommand{{\\ClaimsNotTested}}{{{counts['not tested']}}}",
        f"\\newcommand{{\\ClaimSigmas}}{{{f(S, 2)}}}",
        f"\\newcommand{{\\ClaimMajority}}{{{f(M * 100, 2)}\\%}}",
        f"\\newcommand{{\\ClaimAlpha}}{{{f(a.alpha, 2)}}}",
        f"\\newcommand{{\\ClaimSimilar}}{{{f(a.similar * 100, 2)}\\%}}",
    ]
    for k, r in results.items():
        lines.append(f"\\newcommand{{\\{macro_name('Verdict', k)}}}{{{r['verdict']}}}")
    write(a.vars, "\n".join(lines) + "\n")
    print(json.dumps({k: v["verdict"] for k, v in results.items()}))


if __name__ == "__main__":
    main()
