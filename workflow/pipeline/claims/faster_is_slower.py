"""C8: faster is slower with a social repulsion, judged from data/social_verdict.json (the paper's model
with and without repulsion, workflow/studies/social/verdict.py) and data/helbing_verdict.json
(Helbing's room, workflow/studies/helbing.py); the criterion is in judge_c8()."""

import json

from pipeline.tex import p_is


def judge_c8(helbing_path, social_path):
    """C8 from Helbing's room (workflow/studies/helbing.py) and the paper's model with and without social
    repulsion (workflow/studies/social/verdict.py), each judged there by its own stated criterion."""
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

    def listing(ms):  # the variants where it is seen (each variant's tests are in the social section's table)
        return "; ".join(f"{name(m)} (${m['significant'][0]['measure']}$ {m['significant'][0]['v0']}$\\to$"
                         f"{m['significant'][0]['v0_next']}, {p_is(m['significant'][0]['p'])})"
                         for m in ms if m["significant"])

    tk = hb["measures"]["T_k"]
    bare = [m for m in models if m["rep"] == "none"]
    bare_seen = [m for m in bare if m["verdict"] == "seen"]
    evidence = (f"Helbing's room: {hb['verdict']} (T$_k$ smallest at $v_0$ = {tk['v0_min']} m/s, "
                f"one-sided Welch {p_is(tk['p_one_sided'])}); the paper's model: seen in {len(seen)} of {len(rep)} "
                f"variants with repulsion ({len(tested)} testable)" + (f": {listing(seen)}" if seen else "")
                + f", in {len(bare_seen)} of {len(bare)} without" + (f": {listing(bare_seen)}" if bare_seen else "")
                + f"; {so['seeds_per_point']} seed(s) per point, $v_0$ = "
                + ", ".join(f"{v:g}" for v in so["v0"]) + " m/s (Table~\\ref{tab:social})")
    return {
        "verdict": verdict,
        "reason": (f"Helbing's room: {hb['verdict']}; the paper's model: seen in {len(seen)} of {len(rep)} variants "
                   f"with repulsion, {len(bare_seen)} of {len(bare)} without"),
        "criterion": "faster-is-slower in a model variant (data/social\\_verdict.json): for some pair of "
                     "neighbouring $v_0$, $Q$ significantly lower or the escape time $T_k$ significantly higher at "
                     f"the larger $v_0$ (one-sided Welch, $p < {so['alpha']:g}/m$, Bonferroni over the $m$ tests of "
                     "the variant); reproduced when seen in a variant of the paper's model with the social repulsion "
                     "and not in the same variant without it; partly when seen with repulsion but also without, or "
                     "only in Helbing's room (data/helbing\\_verdict.json, its own criterion); not reproduced when "
                     "no testable variant with repulsion shows it; not tested when none is testable",
        "evidence": evidence,
    }
