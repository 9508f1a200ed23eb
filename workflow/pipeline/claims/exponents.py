"""C1 (granular exponents in the published range) and C7 (the pedestrian exponent 1.9 +- 0.1).

The covariance interval of exitflow-fit (scaled by max(1, chi2/dof), Student t; the bootstrap over 2-3
seeds undercovers and is not used); a series whose fit failed counts (inconclusive), one refused for
lack of degrees of freedom is not tested. A part is inconclusive when its interval is wider than
MAX_INTERVAL or cannot tell Beverloo's 3/2 from the pedestrian 1.9 (contains both); the form fails
where its chi2 goodness of fit rejects it (p < ALPHA, scipy chi2). Both fitted forms, the plain power
law and the Beverloo form with k, are judged; the paper does not say which it fitted; the better
verdict counts."""

import math

from scipy import stats

from pipeline.claims.common import FAILS, HOLDS, INCONCLUSIVE, NOT_TESTED, RANK, best, combine
from pipeline.tex import esc, f, p_is

BEVERLOO_BETA = 1.5  # Beverloo's exponent in 2D (dimensional analysis), the theory value of C1
FORMS = {"power": "plain $C(D/d)^\\beta$", "beverloo": "Beverloo $C(D/d-k)^\\beta$"}


def chi2_p(fit):
    """Goodness of fit: P(chi2_dof >= chi2) (scipy), None without a converged fit with dof > 0."""
    if not fit or not fit.get("converged") or not fit.get("dof", 0) > 0:
        return None
    return float(stats.chi2.sf(fit["chi2"], fit["dof"]))


CLOSE_RMS = 0.01  # default of precision.close_rms (config): a rejected form this close is judged on its exponent


def exponent_part(fit, lo, hi, max_width, alpha, tell_apart, close_rms=CLOSE_RMS):
    """(outcome, text) of one series' exponent with one form against the range [lo, hi]. A form chi2 rejects
    fails, unless it is close: its relative rms residual over the means is at most close_rms, and then its
    exponent is judged on its chi2-scaled interval as any other (decided before the verdicts were seen:
    a misfit below the smallest effect a claim about Q asks for does not make the exponent meaningless)."""
    if fit is None:
        return NOT_TESTED, "no fit"
    if not fit.get("converged"):
        msg = fit.get("message", "")
        return (NOT_TESTED if "degrees of freedom" in msg else INCONCLUSIVE), f"no fit ({esc(msg)})"
    ci = fit.get("beta_ci_cov")
    p = chi2_p(fit)
    text = (f"{f(fit['beta'])} [{f(ci[0])}, {f(ci[1])}]" if ci else f"{f(fit['beta'])} (no interval)") + \
        (f", $\\chi^2$ {p_is(p)}" if p is not None else "")
    rms = fit.get("rms_rel", math.nan)
    if p is not None and p < alpha:
        if not rms <= close_rms:
            return FAILS, text + (f" (form rejected, rms {f(100 * rms, 2)}\\%)" if math.isfinite(rms) else " (form rejected)")
        text += f" (rejected but close, rms {f(100 * rms, 2)}\\%)"
    if not ci or ci[1] - ci[0] > max_width or (ci[0] <= min(tell_apart) and ci[1] >= max(tell_apart)):
        return INCONCLUSIVE, text + " (inconclusive)"
    return (HOLDS if ci[0] <= hi and ci[1] >= lo else FAILS), text


def tally(label, outcomes, range_text):
    """The one-line reason of an exponent claim: how many series of a form lie in the range."""
    n = len(outcomes)
    return (f"{label}: {outcomes.count(HOLDS)} of {n} series in {range_text}, {outcomes.count(FAILS)} not, "
            f"{n - outcomes.count(HOLDS) - outcomes.count(FAILS)} undecided")


def best_form(per_form):
    """The form whose verdict counts (the better one, RANK's order; the first on a tie)."""
    return min(per_form, key=lambda k: RANK.index(per_form[k]))


def judge_c1(gran, lo, hi, max_width, alpha, tell, close_rms=CLOSE_RMS):
    """Granular exponents in [lo, hi], with either fitted form (the better verdict); tell: the two
    exponents an interval must tell apart (3/2 and the published pedestrian one)."""
    per_form, ev, short = {}, [], {}
    for form, label in FORMS.items():
        parts = [exponent_part(forms.get(form), lo, hi, max_width, alpha, tell, close_rms) for _, _, _, forms in gran]
        per_form[form] = combine(p for p, _ in parts)
        short[form] = tally(label, [p for p, _ in parts], f"[{lo}, {hi}]")
        against = [f"{esc(e)} {esc(g)}" for (e, g, _, _), (p, _) in zip(gran, parts) if p == FAILS]
        ev.append(f"{label}: {per_form[form]} ({sum(p == HOLDS for p, _ in parts)} of {len(parts)} series agree, "
                  f"{len(against)} disagree" + (f" ({', '.join(against)})" if against else "") + ", "
                  f"{sum(p in (INCONCLUSIVE, NOT_TESTED) for p, _ in parts)} undecided)")
    ev.append("each series' interval and $\\chi^2$ $p$ in Table~\\ref{tab:exponents}")
    return {
        "verdict": best(list(per_form.values())) if gran else "not tested",
        "reason": short[best_form(per_form)] if gran else "no granular series",
        "criterion": f"with one of the two fitted forms, the 95\\% covariance interval of the exponent of every "
                     f"granular series overlaps [{lo}, {hi}]; a series is undecided when its interval is wider than "
                     f"{f(max_width, 2)} or contains both {f(tell[0])} and {f(tell[1])} (inconclusive), "
                     f"or its fit failed; a form fails where its $\\chi^2$ rejects it ($p<{f(alpha, 2)}$) and its relative "
                     f"rms residual over the means exceeds {f(100 * close_rms, 2)}\\% (below that it is close and "
                     f"judged on its $\\chi^2$-scaled interval)",
        "evidence": "; ".join(ev),
        "per_form": per_form,
    }


def judge_c7(ped, gran, plo, phi, max_width, alpha, tell, close_rms=CLOSE_RMS):
    """Pedestrian exponents in [plo, phi]; partly: above every conclusive granular interval."""
    per_form, ev, short = {}, [], {}
    for form, label in FORMS.items():
        parts = [exponent_part(forms.get(form), plo, phi, max_width, alpha, tell, close_rms) for _, _, _, forms in ped]
        v = combine(p for p, _ in parts)
        short[form] = tally(label, [p for p, _ in parts], f"[{f(plo)}, {f(phi)}]")
        g_hi = [forms[form]["beta_ci_cov"][1] for _, _, _, forms in gran
                if exponent_part(forms.get(form), 0, 0, max_width, alpha, tell, close_rms)[0] in (HOLDS, FAILS)]
        cis = [forms.get(form, {}).get("beta_ci_cov") for _, _, _, forms in ped]
        if (v == "not reproduced" and g_hi and all(p in (HOLDS, FAILS) for p, _ in parts)
                and all(c[0] > max(g_hi) for c in cis)):
            v = "partly"
        per_form[form] = v
        ev.append(f"{label}: {v} (" + "; ".join(f"{esc(e)} {esc(g)} {t}" for (e, g, _, _), (_, t) in zip(ped, parts)) + ")")
    return {
        "verdict": best(list(per_form.values())) if ped else "not tested",
        "reason": short[best_form(per_form)] if ped else "no pedestrian series",
        "criterion": f"with one of the two fitted forms, the 95\\% covariance interval of every pedestrian exponent "
                     f"overlaps [{f(plo)}, {f(phi)}], undecided and close as in C1 (a failed fit counts); partly: with one form every "
                     f"pedestrian interval is conclusive and lies above those of all conclusive granular series",
        "evidence": "; ".join(ev),
        "per_form": per_form,
    }
