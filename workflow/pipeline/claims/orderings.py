"""C5: the four orderings of the original Table 1 (data/<table1>.csv against published.yaml).

A difference significant either way decides its ordering; otherwise the 95 % interval of each
difference (Student t, n1 + n2 - 2 degrees of freedom, on sqrt(err1^2 + err2^2)) is compared with the
published gap it is asked to order (relative gap x our mean): wider -> untestable at this precision;
otherwise holds when the difference exceeds SIGMAS standard errors, fails when not."""

import math

from scipy import stats

from pipeline.claims.common import FAILS, HOLDS, UNTESTABLE, combine
from pipeline.stats import LEVEL
from pipeline.tex import f


def ordering_part(x, y, pub_x, pub_y, sigmas, level=LEVEL):
    """(outcome, text) of 'x > y' for x = (Q, err, n) measured and pub_* the published values."""
    (qx, ex, nx), (qy, ey, ny) = x, y
    se = math.hypot(ex, ey)
    dof = max(1, nx + ny - 2)
    width = 2 * stats.t.ppf(0.5 + level / 2, dof) * se
    gap = abs(pub_x - pub_y) / (0.5 * (pub_x + pub_y)) * 0.5 * (qx + qy)  # published relative gap, our scale
    text = f"{f(qx)} vs {f(qy)}, interval {f(width)} wide, published gap {f(gap)}"  # (the criterion says which)
    # Our own difference decides where it is significant (either way: beyond `sigmas` standard errors
    # and outside its 95 % interval, which is wider with few seeds); where it is not, it is untestable
    # when our interval is wider than the published gap (the gap could not have shown).
    threshold = max(sigmas * se, width / 2)
    if qx - qy > threshold:
        return HOLDS, text + " (holds)"
    if qy - qx > threshold:
        return FAILS, text + " (reversed)"
    if width > gap:
        return UNTESTABLE, text + " (untestable)"
    return FAILS, text + " (not significant where the gap would show)"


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
        "reason": (f"of the 4 orderings {parts.count(HOLDS)} hold, {parts.count(FAILS)} fail, "
                   f"{parts.count(UNTESTABLE)} untestable") if parts else "not the four Table 1 models",
        "criterion": f"each of the four orderings of the original Table 1 significant ({f(sigmas, 2)} combined "
                     f"standard errors); where our difference is not significant, untestable at this precision if its "
                     f"95\\% interval (Student $t$) is wider than the published gap",
        "evidence": "; ".join(ev),
    }
