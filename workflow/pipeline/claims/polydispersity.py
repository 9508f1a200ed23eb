"""C3: polydisperse grains flow faster than monodisperse ones, the more so the wider the exit
(data/<polydispersity>.csv): poly above mono by more than SIGMAS combined standard errors at
>= MAJORITY of the widths, and the weighted slope of the gap vs D/d positive by SIGMAS standard
errors."""

import math

import numpy as np

from pipeline.claims.common import FAILS, HOLDS, combine, compare
from pipeline.tex import f


def judge_c3(po, sigmas, majority):
    """poly above mono at most widths, and the gap growing with D/d (weighted slope)."""
    parts, ev = [], []
    if "mono" in po and "poly" in po:
        common, higher, lower = compare(po["poly"], po["mono"], sigmas)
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
        "reason": "; ".join(ev) or "no mono and poly series",
        "criterion": f"poly significantly above mono at $\\geq{f(majority * 100, 2)}$\\% of the widths, and the "
                     f"weighted slope of the gap vs $D/d$ positive by more than {f(sigmas, 2)} standard errors",
        "evidence": "; ".join(ev),
    }
