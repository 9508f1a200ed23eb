"""The pedestrian model against bottleneck experiments with people: specific flow Q/D against the exit
width D, beside the published experiments (issue 15, item 4; paper/sections/pedflow.tex), as one study
(workflow/studies/__init__.py) with no simulation of its own. Config: the `pedflow:` block (its reference
file, reference/bottleneck_experiments.yaml, and the pedestrian-exponent experiment); the figure:
figures/pedflow.gp. Inputs: the exponent experiment's means and fit, Table 1's means, the social study's
data/social.csv and the first-seed runs of the first two (the particle shape their resolved scenes give);
outputs: OUTPUTS below.

Units: one particle is one person, so the model's Q (particles/s) is persons/s and Q/D with D in metres
is persons/(m s), the experiments' specific flow J/b. What is computed (every number of the paper's
section comes from here):
  - the experiments' bands: for each entry of the reference file with `in_figure: true`, J/b from min to
    max over its points (the reference file says where the points come from); the pooled fits of all
    those points, J = a + s b (scipy.stats.linregress) and J = c b^beta (linregress of the logs);
  - the model's points: the pedestrian-exponent experiment (Q_mean +- Q_err per aspect ratio and width),
    the Table 1 pedestrian variants, the steady runs with social repulsion that kept flowing (no clog, no
    instability, Q > 0), and the published Table 1 pedestrian values; each divided by its exit width;
  - per aspect ratio of the exponent experiment: the weighted straight line Q = a + b D
    (scipy.optimize.curve_fit, sigma = Q_err, absolute; covariance scaled by max(1, chi2/dof), Student t;
    refused with fewer than 3 widths: no degrees of freedom), its chi2 and p-value, and the power-law
    exponent beta of data/pedexp_fit.json (bootstrap interval where there is one, else covariance);
  - the band comparison: a model point is `above` (`below`) the experiments where its Q/D minus (plus)
    z times its error lies above (below) every band that covers its width, z the normal quantile of the
    two-sided `level`; `within` otherwise; `no band` where no band covers its width;
  - the density scale: the stadium of the scene files (diameter d, aspect ratio, size rule equal_area or
    equal_width; sim/src/bodies.cpp shape_from_diameter): its length (the shoulder width), its width, its area.
"""

import json
import math
import os
import re
import sys
from types import SimpleNamespace

import numpy as np
import yaml
from scipy import optimize, stats

from pipeline import sweeps  # the sweeps' experiments
from pipeline.results import write_csv
from pipeline.tex import esc, f, fd, finite, g, macro_name, num, p_is, p_value, read_csv, write

BLOCK = "pedflow"
LISTED = False  # its section is part of the reproduction's results: paper/paper.tex inputs it there
OUTPUTS = {
    "points": "data/pedflow.csv",
    "bands": "data/pedflow_bands.csv",
    "experiments": "data/pedflow_exp.csv",
    "curves": "data/pedflow_curves.csv",
    "json": "data/pedflow.json",
    "vars": "paper/generated/pedflow_vars.tex",
    "table": "paper/generated/pedflow_table.tex",
}

ENTRY_KEYS = ["id", "authors", "title", "journal", "year", "volume", "pages", "doi", "setup", "measured",
              "statement", "checked", "data", "width_range_m", "in_figure", "attribution"]
ATTRIBUTIONS = ("named", "none")


class ReferenceError(ValueError):
    pass


def _bad(path, where, key, what):
    raise ReferenceError(f"{path}: {where}: key '{key}': {what}")


def load_reference(path):
    """The reference file, checked: every experiment has a source (authors, journal, year, pages), what
    was measured, what was checked, a width range [lo, hi] with 0 <= lo < hi, and, when in the figure,
    points (b, J) with b > 0, J > 0 inside that range (whose ends are the smallest and largest b)."""
    with open(path) as fh:
        ref = yaml.safe_load(fh) or {}
    exps = ref.get("experiments")
    if not isinstance(exps, list) or not exps:
        _bad(path, "top level", "experiments", "a non-empty list of entries is required")
    seen = set()
    for i, e in enumerate(exps):
        where = f"experiments[{i}]" + (f" ({e.get('id')})" if isinstance(e, dict) and e.get("id") else "")
        if not isinstance(e, dict):
            _bad(path, where, "-", "an entry is a mapping")
        for k in ENTRY_KEYS:
            if k not in e:
                _bad(path, where, k, "missing (required: " + ", ".join(ENTRY_KEYS) + ")")
        if not isinstance(e["id"], str) or not re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*", e["id"]):
            _bad(path, where, "id", f"{e['id']!r}: a letter, then letters, digits and _")
        if e["id"] in seen:
            _bad(path, where, "id", f"{e['id']!r} appears twice")
        seen.add(e["id"])
        for k in ("authors", "title", "journal", "pages", "setup", "measured", "statement"):
            if not isinstance(e[k], str) or not e[k].strip():
                _bad(path, where, k, "a non-empty text is required")
        if not isinstance(e["year"], int) or not 1900 <= e["year"] <= 2100:
            _bad(path, where, "year", f"{e['year']!r}: an integer in [1900, 2100]")
        if not isinstance(e["checked"], dict) or not all(
            isinstance(e["checked"].get(k), str) and e["checked"][k].strip() for k in ("statement", "numbers")
        ):
            _bad(path, where, "checked", "a mapping with texts 'statement' and 'numbers' is required")
        if e["attribution"] not in ATTRIBUTIONS:
            _bad(path, where, "attribution", f"{e['attribution']!r}: one of {', '.join(ATTRIBUTIONS)}")
        if not isinstance(e["in_figure"], bool):
            _bad(path, where, "in_figure", "true or false")
        w = e["width_range_m"]
        if not (isinstance(w, list) and len(w) == 2 and all(isinstance(x, (int, float)) for x in w)
                and 0 <= w[0] < w[1] <= 100):
            _bad(path, where, "width_range_m", f"{w!r}: [lo, hi] in m with 0 <= lo < hi <= 100")
        data = e["data"]
        if data is None:
            if e["in_figure"]:
                _bad(path, where, "data", "an entry in the figure needs data with points")
        else:
            if not isinstance(data, dict):
                _bad(path, where, "data", "null or a mapping with source, how, points")
            for k in ("source", "how"):
                if not isinstance(data.get(k), str) or not data[k].strip():
                    _bad(path, where, f"data.{k}", "a non-empty text is required")
            pts = data.get("points")
            if not isinstance(pts, list) or not pts:
                _bad(path, where, "data.points", "a non-empty list of [b (m), J (1/s)]")
            for p in pts:
                if not (isinstance(p, list) and len(p) == 2 and all(isinstance(x, (int, float)) for x in p)
                        and p[0] > 0 and p[1] > 0):
                    _bad(path, where, "data.points", f"{p!r}: [b, J] with b > 0 m and J > 0 1/s")
                if not w[0] <= p[0] <= w[1]:
                    _bad(path, where, "data.points", f"width {p[0]} m outside width_range_m {w}")
            bs = [p[0] for p in pts]
            if (min(bs), max(bs)) != (w[0], w[1]):
                _bad(path, where, "width_range_m", f"{w} must be the smallest and largest width of the points "
                     f"[{min(bs)}, {max(bs)}]")
        if not e["in_figure"] and not (isinstance(e.get("why"), str) and e["why"].strip()):
            _bad(path, where, "why", "an entry left out of the figure says why")
    body = ref.get("body_dimensions")
    if body is not None:
        for k in ("shoulder_width_m", "body_depth_m"):
            v = body.get(k)
            if not (isinstance(v, list) and len(v) == 2 and 0 < v[0] < v[1] < 3):
                _bad(path, "body_dimensions", k, f"{v!r}: [lo, hi] in m with 0 < lo < hi < 3")
        if not isinstance(body.get("sample"), int) or body["sample"] < 1:
            _bad(path, "body_dimensions", "sample", f"{body.get('sample')!r}: the number of people measured, >= 1")
        if not isinstance(body.get("source"), str):
            _bad(path, "body_dimensions", "source", "a text is required")
    return ref


def bands(ref):
    """One band per entry in the figure: its widths and the range of its specific flows J/b."""
    out = []
    for e in ref["experiments"]:
        if not e["in_figure"]:
            continue
        qd = [J / b for b, J in e["data"]["points"]]
        out.append({"id": e["id"], "w_lo": float(e["width_range_m"][0]), "w_hi": float(e["width_range_m"][1]),
                    "qd_lo": min(qd), "qd_hi": max(qd), "n_points": len(qd), "attribution": e["attribution"]})
    return out


def experiment_points(ref):
    return [(e["id"], float(b), float(J)) for e in ref["experiments"] if e["in_figure"]
            for b, J in e["data"]["points"]]


def t_interval(value, se, dof, level):
    t = stats.t.ppf(0.5 + level / 2, dof)
    return value - t * se, value + t * se


def pooled_fits(points, level):
    """J = a + s b and J = c b^beta through all points (ordinary least squares: the points carry no errors)."""
    b = np.array([p[1] for p in points])
    J = np.array([p[2] for p in points])
    out = {"n": int(len(b))}
    if len(b) < 3 or np.ptp(b) == 0:
        return out
    lin = stats.linregress(b, J)
    dof = len(b) - 2
    out["slope"], out["intercept"] = float(lin.slope), float(lin.intercept)
    out["slope_ci"] = [float(x) for x in t_interval(lin.slope, lin.stderr, dof, level)]
    out["intercept_ci"] = [float(x) for x in t_interval(lin.intercept, lin.intercept_stderr, dof, level)]
    pw = stats.linregress(np.log(b), np.log(J))
    out["beta"] = float(pw.slope)
    out["beta_ci"] = [float(x) for x in t_interval(pw.slope, pw.stderr, dof, level)]
    return out


def linear_fit(D, Q, err, level):
    """Weighted straight line Q = a + b D; None with fewer than 3 points (no degree of freedom)."""
    D, Q, err = (np.asarray(x, dtype=float) for x in (D, Q, err))
    if len(D) < 3 or np.ptp(D) == 0 or not np.all(err > 0):
        return None
    p, cov = optimize.curve_fit(lambda x, a, b: a + b * x, D, Q, sigma=err, absolute_sigma=True)
    chi2 = float(np.sum(((Q - (p[0] + p[1] * D)) / err) ** 2))
    dof = len(D) - 2
    scale = max(1.0, chi2 / dof)
    se = np.sqrt(np.diag(cov) * scale)
    return {"a": float(p[0]), "b": float(p[1]), "a_se": float(se[0]), "b_se": float(se[1]),
            "a_ci": [float(x) for x in t_interval(p[0], se[0], dof, level)],
            "b_ci": [float(x) for x in t_interval(p[1], se[1], dof, level)],
            "chi2": chi2, "dof": dof, "p": float(stats.chi2.sf(chi2, dof)), "n": int(len(D))}


def compare(D, qd, qd_err, band_list, level):
    """`above`, `below`, `within` the bands that cover width D, or `no band`."""
    cover = [b for b in band_list if b["w_lo"] <= D <= b["w_hi"]]
    if not cover:
        return "no band", []
    z = stats.norm.ppf(0.5 + level / 2)
    err = qd_err if math.isfinite(qd_err) else 0.0
    if qd - z * err > max(b["qd_hi"] for b in cover):
        status = "above"
    elif qd + z * err < min(b["qd_lo"] for b in cover):
        status = "below"
    else:
        status = "within"
    return status, [b["id"] for b in cover]


def stadium(d, aspect, size_rule):
    """The stadium of diameter d and aspect ratio (sim/src/bodies.cpp shape_from_diameter): radius r and
    half-length h of the skeleton, its length 2(h + r) (the shoulder width), width 2r and area."""
    if size_rule not in ("equal_area", "equal_width"):
        raise ValueError(f"particles.size_rule {size_rule!r}: allowed equal_area, equal_width")
    if not aspect >= 1:
        raise ValueError(f"particles.aspect_ratio {aspect!r}: allowed >= 1")
    r = 0.5 * d
    if size_rule == "equal_area":
        r = 0.5 * d * math.sqrt(math.pi / (math.pi + 4.0 * (aspect - 1.0)))
    h = r * (aspect - 1.0)
    return {"r": r, "h": h, "length": 2 * (h + r), "width": 2 * r, "area": math.pi * r * r + 4 * r * h}


def scene_shapes(summaries):
    """aspect text -> stadium, from the resolved scene.yaml beside each summary (pedestrian runs only)."""
    shapes, drive = {}, {}
    for s in summaries:
        with open(os.path.join(os.path.dirname(s), "scene.yaml")) as fh:
            sc = yaml.safe_load(fh) or {}
        if sc.get("model") != "pedestrian":
            continue
        p = sc.get("particles", {})
        if p.get("sides", 0) or p.get("diameter_min", 0) or p.get("diameter_max", 0):
            continue  # polygons and polydisperse runs: no single stadium
        a = float(p["aspect_ratio"])
        shapes["%g" % a] = {**stadium(float(p["diameter"]), a, p.get("size_rule", "equal_area")),
                            "d": float(p["diameter"]), "aspect": a}
        drive = {"v0": float(sc["driving"]["v0"]), "g": float(sc["driving"]["g"])}
    return shapes, drive


def fit_beta(fit_json, group):
    for ft in fit_json.get("fits", []):
        if ft.get("group") == group and ft.get("model") == "power" and ft.get("converged"):
            ci = ft.get("beta_ci_boot") or ft.get("beta_ci_cov")
            return {"beta": ft["beta"], "beta_ci": ci, "ci_kind": "bootstrap" if ft.get("beta_ci_boot") else "covariance"}
    return None


def model_points(pedexp, table1, social, social_d, published):
    """The model's points: source, series, label, D (m), Q, Q_err, n."""
    pts = []
    for r in pedexp:
        if num(r["n_ok"]) > 0 and math.isfinite(num(r["Q_mean"])):
            pts.append({"source": "pedexp", "series": f"pedexp:{r['value']}", "label": f"aspect {r['value']}",
                        "aspect": r["value"], "D": num(r["exit_width"]), "Q": num(r["Q_mean"]), "Q_err": num(r["Q_err"])})
    for r in table1:
        if r["model"] == "pedestrian" and num(r["n_ok"]) > 0 and math.isfinite(num(r["Q_mean"])):
            pts.append({"source": "table1", "series": "table1", "label": r["value"],
                        "aspect": "%g" % num(r["aspect_ratio"]), "D": num(r["exit_width"]), "Q": num(r["Q_mean"]),
                        "Q_err": num(r["Q_err"])})
    for r in social:
        if r["rep"] != "social" or not num(r["n_steady"]) > 0:
            continue
        if num(r["n_steady_clogged"]) > 0 or num(r["n_steady_unstable"]) > 0 or not num(r["Q_mean"]) > 0:
            continue
        pts.append({"source": "social", "series": f"social:{r['desire']}",
                    "label": f"aspect {r['aspect']}, mu {r['mu']}, {r['desire']}, v0 {r['v0']}",
                    "aspect": r["aspect"], "D": num(r["D"]) * social_d, "Q": num(r["Q_mean"]), "Q_err": num(r["Q_err"])})
    t1 = published["table1"]
    for k, v in sorted(t1["pedestrian"].items()):
        aspect = "%g" % float(k.split("_", 1)[1])
        pts.append({"source": "published", "series": "published", "label": f"published, aspect {aspect}",
                    "aspect": aspect, "D": float(t1["exit_width"]), "Q": float(v), "Q_err": float("nan")})
    for p in pts:
        p["QD"] = p["Q"] / p["D"]
        p["QD_err"] = p["Q_err"] / p["D"]
    return pts


def compute(ref, pedexp, fit_json, table1, social, social_d, published, shapes, drive, level):
    bl = bands(ref)
    exp_pts = experiment_points(ref)
    pts = model_points(pedexp, table1, social, social_d, published)
    for p in pts:
        p["status"], p["bands"] = compare(p["D"], p["QD"], p["QD_err"], bl, level)
    series = {}
    for aspect in dict.fromkeys(p["aspect"] for p in pts if p["source"] == "pedexp"):
        sp = sorted((p for p in pts if p["source"] == "pedexp" and p["aspect"] == aspect), key=lambda p: p["D"])
        series[aspect] = {
            "n": len(sp), "narrow": sp[0], "wide": sp[-1],
            "linear": linear_fit([p["D"] for p in sp], [p["Q"] for p in sp], [p["Q_err"] for p in sp], level),
            "power": fit_beta(fit_json, aspect),
            "statuses": {s: sum(p["status"] == s for p in sp) for s in ("above", "within", "below", "no band")},
        }
    main = max(series, key=lambda a: (series[a]["n"], num(a))) if series else None
    pooled = pooled_fits(exp_pts, level)
    w_lo = min((b["w_lo"] for b in bl), default=float("nan"))
    w_hi = max((b["w_hi"] for b in bl), default=float("nan"))
    pub_beta = float(published["power_law"]["pedestrian_beta"]["value"])
    return {
        "level": level, "bands": bl, "experiment_points": exp_pts, "points": pts, "series": series, "main": main,
        "pooled": pooled, "exp_w": [w_lo, w_hi],
        "exp_qd": [min((b["qd_lo"] for b in bl), default=float("nan")), max((b["qd_hi"] for b in bl), default=float("nan"))],
        "published_beta": pub_beta,
        # Q ~ D^beta  =>  Q/D ~ D^(beta - 1): the factor by which Q/D grows from the narrowest to the widest
        # width of the experiments
        "published_factor": (w_hi / w_lo) ** (pub_beta - 1) if w_lo > 0 else float("nan"),
        "exp_factor": (w_hi / w_lo) ** (pooled["beta"] - 1) if "beta" in pooled and w_lo > 0 else float("nan"),
        "shapes": shapes, "drive": drive, "body": ref.get("body_dimensions"),
    }


# --- outputs -------------------------------------------------------------------------------------

def write_rows(path, cols, rows):
    """Rows as lists, in the order of `cols`, by the pipeline's CSV writer."""
    write_csv(path, cols, [dict(zip(cols, r)) for r in rows])


def curves(res, n=60):
    """Q/D = a/D + b of each linear fit, over the widths of its series."""
    rows = []
    for aspect, s in res["series"].items():
        lf = s["linear"]
        if lf is None:
            continue
        for D in np.linspace(s["narrow"]["D"], s["wide"]["D"], n):
            rows.append([f"pedexp:{aspect}", float(D), lf["a"] / D + lf["b"]])
    return rows


def ci_text(ci, digits=3):
    return "--" if not ci else f"$[{f(ci[0], digits)}, {f(ci[1], digits)}]$"


def macros(res, profile):
    m = {}
    lv = res["level"]
    m["PfLevel"] = f"{100 * lv:g}"
    m["PfProfile"] = esc(profile)
    sh = res["shapes"]
    any_shape = next(iter(sh.values()), None)
    m["PfD"] = f(any_shape["d"]) if any_shape else "--"
    m["PfArea"] = f(any_shape["area"]) if any_shape else "--"
    m["PfCover"] = f(1 / any_shape["area"]) if any_shape else "--"
    m["PfAspects"] = ", ".join(sorted(sh, key=float)) or "--"
    for p in res["points"]:  # every published aspect gets its macros, "--" where no run has that shape
        if p["source"] == "published":
            m[macro_name("PfShoulder", p["aspect"])] = m[macro_name("PfDepth", p["aspect"])] = "--"
    sw = (res["body"] or {}).get("shoulder_width_m")
    for p in res["points"]:
        if p["source"] == "published":
            m[macro_name("PfShoulderCmp", p["aspect"])] = "--"
    for a, s in sh.items():
        m[macro_name("PfShoulderCmp", a)] = ("--" if not sw else "below that range" if s["length"] < sw[0]
                                             else "above that range" if s["length"] > sw[1] else "within that range")
        m[macro_name("PfShoulder", a)] = f(s["length"])
        m[macro_name("PfDepth", a)] = f(s["width"])
    main = res["main"]
    ms = sh.get("%g" % num(main)) if main else None
    m["PfMainShoulder"] = f(ms["length"]) if ms else "--"
    m["PfMainDepth"] = f(ms["width"]) if ms else "--"
    m["PfVZero"] = g(res["drive"]["v0"]) if res["drive"] else "--"
    m["PfG"] = g(res["drive"]["g"]) if res["drive"] else "--"
    body = res["body"] or {}
    for k, name in (("shoulder_width_m", "Shoulder"), ("body_depth_m", "Depth")):
        v = body.get(k) or [float("nan")] * 2
        m[f"PfBody{name}Lo"], m[f"PfBody{name}Hi"] = f(v[0], 2), f(v[1], 2)
    m["PfBodyN"] = str(body.get("sample", "--"))
    # the experiments
    m["PfExpN"] = str(len(res["bands"]))
    m["PfExpPoints"] = str(len(res["experiment_points"]))
    m["PfExpWLo"], m["PfExpWHi"] = fd(res["exp_w"][0]), fd(res["exp_w"][1])
    m["PfExpQDLo"], m["PfExpQDHi"] = f(res["exp_qd"][0]), f(res["exp_qd"][1])
    for b in res["bands"]:
        k = macro_name("PfExp", b["id"])
        m[k + "WLo"], m[k + "WHi"] = fd(b["w_lo"]), fd(b["w_hi"])
        m[k + "QDLo"], m[k + "QDHi"] = f(b["qd_lo"]), f(b["qd_hi"])
    for e in res.get("ref_entries", []):  # every entry's widths, drawn or not
        k = macro_name("PfRef", e["id"])
        m[k + "WLo"], m[k + "WHi"] = fd(e["width_range_m"][0]), fd(e["width_range_m"][1])
    po = res["pooled"]
    m["PfExpSlope"] = f(po.get("slope", float("nan")))
    m["PfExpSlopeCI"] = ci_text(po.get("slope_ci"))
    m["PfExpIntercept"] = f(po.get("intercept", float("nan")), 2)
    m["PfExpInterceptCI"] = ci_text(po.get("intercept_ci"), 2)
    m["PfExpBeta"] = f(po.get("beta", float("nan")))
    m["PfExpBetaCI"] = ci_text(po.get("beta_ci"))
    m["PfPubBeta"] = f(res["published_beta"], 2)
    m["PfWRatio"] = f(res["exp_w"][1] / res["exp_w"][0]) if res["exp_w"][0] > 0 else "--"
    m["PfPubFactor"] = f(res["published_factor"])
    m["PfExpFactor"] = f(res["exp_factor"])
    # the model: the main series of the exponent experiment
    s = res["series"].get(main) if main else None
    m["PfMainAspect"] = esc(main) if main else "--"
    for end in ("narrow", "wide"):
        E = end.capitalize()
        p = s[end] if s else None
        m[f"PfMain{E}D"] = f(p["D"]) if p else "--"
        m[f"PfMain{E}QD"] = f(p["QD"]) if p else "--"
        m[f"PfMain{E}QDErr"] = f(p["QD_err"], 2) if p else "--"
        m[f"PfMain{E}Status"] = esc(p["status"]) if p else "--"
    m["PfMainRatio"] = f(s["wide"]["QD"] / s["narrow"]["QD"]) if s else "--"
    m["PfMainOverExp"] = f(s["wide"]["QD"] / res["exp_qd"][1]) if s and res["exp_qd"][1] > 0 else "--"
    lf = s["linear"] if s else None
    m["PfMainLinA"] = f(lf["a"]) if lf else "--"
    m["PfMainLinACI"] = ci_text(lf["a_ci"]) if lf else "--"
    m["PfMainLinB"] = f(lf["b"]) if lf else "--"
    m["PfMainLinBCI"] = ci_text(lf["b_ci"]) if lf else "--"
    m["PfMainLinChi"] = f(lf["chi2"]) if lf else "--"
    m["PfMainSlopeRatio"] = f(lf["b"] / po["slope"]) if lf and po.get("slope", 0) > 0 else "--"
    # the width at which the straight line reaches Q = 0
    m["PfMainLinDZero"] = f(-lf["a"] / lf["b"]) if lf and lf["b"] > 0 else "--"
    m["PfMainLinDof"] = str(lf["dof"]) if lf else "--"
    m["PfMainLinP"] = p_is(lf["p"] if lf else None)
    pw = s["power"] if s else None
    m["PfMainBeta"] = f(pw["beta"]) if pw else "--"
    m["PfMainBetaCI"] = ci_text(pw["beta_ci"]) if pw else "--"
    m["PfMainBetaKind"] = pw["ci_kind"] if pw else "--"
    m["PfMainFactor"] = (f((res["exp_w"][1] / res["exp_w"][0]) ** (pw["beta"] - 1))
                         if pw and res["exp_w"][0] > 0 else "--")
    for k in ("above", "within", "below", "no band"):
        m[macro_name("PfMainN", k.title())] = str(s["statuses"][k]) if s else "0"
    m["PfMainN"] = str(s["n"]) if s else "0"
    # all model points against the bands
    mp = [p for p in res["points"] if p["source"] != "published"]
    for k in ("above", "within", "below", "no band"):
        m[macro_name("PfN", k.title())] = str(sum(p["status"] == k for p in mp))
    m["PfN"] = str(len(mp))
    m["PfNCovered"] = str(sum(p["status"] != "no band" for p in mp))
    m["PfWithinList"] = esc("; ".join(f"{p['source']} {p['label']} at D = {f(p['D'])} m" for p in mp
                                      if p["status"] == "within")) or "none"
    # Table 1 and the published values
    t1 = [p for p in res["points"] if p["source"] == "table1"]
    m["PfTableOneW"] = f(t1[0]["D"]) if t1 else "--"
    for p in res["points"]:  # every published aspect gets its macros, "--" where the model has no point
        if p["source"] == "published":
            k = macro_name("PfTableOne", p["aspect"])
            m[k + "QD"], m[k + "QDErr"], m[k + "Status"] = "--", "--", "--"
    for p in t1:
        k = macro_name("PfTableOne", p["aspect"])
        m[k + "QD"], m[k + "QDErr"], m[k + "Status"] = f(p["QD"]), f(p["QD_err"], 2), esc(p["status"])
    for p in (p for p in res["points"] if p["source"] == "published"):
        m[macro_name("PfPublished", p["aspect"], "QD")] = f(p["QD"])
    # social repulsion
    so = [p for p in res["points"] if p["source"] == "social"]
    m["PfSocialN"] = str(len(so))
    m["PfSocialD"] = ", ".join(sorted({f(p["D"]) for p in so}, key=float)) or "--"
    m["PfSocialQDLo"] = f(min(p["QD"] for p in so)) if so else "--"
    m["PfSocialQDHi"] = f(max(p["QD"] for p in so)) if so else "--"
    for k in ("above", "within", "below", "no band"):
        m[macro_name("PfSocialN", k.title())] = str(sum(p["status"] == k for p in so))
    return m


def table(res):
    """Two tables, one above the other: the experiments (source, widths, J/b band, numbers from, drawn) and
    the model series."""
    rows = [r"\begin{tabular}{@{}>{\raggedright\arraybackslash}p{0.38\linewidth}llll@{}}", r"\toprule",
            r"experiment & widths (m) & $J/b$ (m$^{-1}$\,s$^{-1}$) & numbers from & drawn \\", r"\midrule"]
    bmap = {b["id"]: b for b in res["bands"]}
    for e in res["ref_entries"]:
        b = bmap.get(e["id"])
        who = e["authors"].split(",")[0].split()[-1] + (" et al." if "," in e["authors"] else "")
        cite = f"{esc(who)}, {esc(e['journal'])} ({e['year']})" if e["attribution"] == "named" or e["data"] is None \
            else esc(e["title"])
        band = f"{f(b['qd_lo'])}--{f(b['qd_hi'])}" if b else "--"
        lo, hi = e["width_range_m"]
        widths = f"up to {fd(hi)}" if lo == 0 else f"{fd(lo)}--{fd(hi)}"
        src = "JuPedSim table" if e["data"] else "abstract only"
        rows.append(f"{cite} & {widths} & {band} & {src} & "
                    f"{'yes' if e['in_figure'] else 'no'} \\\\")
    rows += [r"\bottomrule", r"\end{tabular}", "", r"\medskip", "",
             r"\begin{tabular}{@{}llllll@{}}", r"\toprule",
             r"model series & widths (m) & $Q/D$ narrow -- wide & $Q = a + bD$: $b$ (" +
             f"{100 * res['level']:g}" + r"\,\%) & $p$ & $\beta$ \\", r"\midrule"]
    for aspect, s in res["series"].items():
        lf, pw = s["linear"], s["power"]
        lin = f"{f(lf['b'])} {ci_text(lf['b_ci'])} & {p_value(lf['p'])}" if lf else "-- (too few widths) & --"
        beta = f"{f(pw['beta'])} {ci_text(pw['beta_ci'])}" if pw else "--"
        rows.append(f"aspect {esc(aspect)} & {fd(s['narrow']['D'])}--{fd(s['wide']['D'])} & "
                    f"{f(s['narrow']['QD'])} -- {f(s['wide']['QD'])} & {lin} & {beta} \\\\")
    rows += [r"\bottomrule", r"\end{tabular}"]
    return "\n".join(rows) + "\n"


def run(a):
    """a: reference, published, pedexp, pedexp_fit, table1, social (the input paths), social_d (m), level,
    profile, summaries (first-seed runs: their scene.yaml), points, bands, experiments, curves, json, vars,
    table (the outputs)."""
    if not 0 < a.level < 1:
        sys.exit(f"pedflow: level {a.level}: allowed (0, 1) (config key pedflow.level)")
    if not a.social_d > 0:
        sys.exit(f"pedflow: social d {a.social_d}: allowed > 0 m (config key social.d)")
    try:
        ref = load_reference(a.reference)
    except ReferenceError as err:
        sys.exit(f"pedflow: {err}")
    with open(a.published) as fh:
        published = yaml.safe_load(fh)
    with open(a.pedexp_fit) as fh:
        fit_json = json.load(fh)
    shapes, drive = scene_shapes(a.summaries)
    res = compute(ref, read_csv(a.pedexp), fit_json, read_csv(a.table1), read_csv(a.social), a.social_d,
                  published, shapes, drive, a.level)
    res["ref_entries"] = ref["experiments"]

    write_rows(a.points, ["source", "series", "label", "aspect", "D", "Q", "Q_err", "QD", "QD_err", "status", "bands"],
              [[p["source"], p["series"], p["label"].replace(",", ";"), p["aspect"], p["D"], p["Q"], p["Q_err"],
                p["QD"], p["QD_err"], p["status"], " ".join(p["bands"])] for p in res["points"]])
    write_rows(a.bands, ["id", "attribution", "w_lo", "w_hi", "qd_lo", "qd_hi", "w_mid", "w_half", "qd_mid", "qd_half",
                        "n_points"],
              [[b["id"], b["attribution"], b["w_lo"], b["w_hi"], b["qd_lo"], b["qd_hi"], (b["w_lo"] + b["w_hi"]) / 2,
                (b["w_hi"] - b["w_lo"]) / 2, (b["qd_lo"] + b["qd_hi"]) / 2, (b["qd_hi"] - b["qd_lo"]) / 2,
                b["n_points"]] for b in res["bands"]])
    write_rows(a.experiments, ["id", "b", "J", "QD"], [[i, b, J, J / b] for i, b, J in res["experiment_points"]])
    write_rows(a.curves, ["series", "D", "QD"], curves(res))
    out = {k: v for k, v in res.items() if k not in ("ref_entries",)}
    out["profile"] = a.profile
    out["reference"] = a.reference
    out["criterion"] = ("a model point is 'above' ('below') the experiments where Q/D - z err (Q/D + z err) lies above "
                        "(below) every band covering its width, z the normal quantile of the two-sided level; "
                        "'within' otherwise; 'no band' where no band covers its width. Descriptive, not a claim.")
    write(a.json, json.dumps(finite(out), indent=1, allow_nan=False) + "\n")
    m = macros(res, a.profile)
    write(a.vars, "% written by workflow/studies/pedflow.py; do not edit\n"
          + "".join(f"\\newcommand{{\\{k}}}{{{v}}}\n" for k, v in m.items()))
    write(a.table, table(res))


def runs(config):
    return []  # no simulation of its own


def inputs(config):
    return {"reference": config[BLOCK]["reference"], "pedexp": f"data/{_exp(config)}.csv",
            "pedexp_fit": f"data/{_exp(config)}_fit.json", "table1": f"data/{_table1(config)}.csv",
            "social": "data/social.csv", "first": _first_seed_summaries(config)}


def analyse(config, inputs, out):
    run(SimpleNamespace(
        reference=inputs.reference, published=inputs.published, pedexp=inputs.pedexp, pedexp_fit=inputs.pedexp_fit,
        table1=inputs.table1, social=inputs.social, social_d=float(config["social"]["d"]),
        level=float(config[BLOCK]["level"]), profile=config["profile"], summaries=list(inputs.first),
        points=out.points, bands=out.bands, experiments=out.experiments, curves=out.curves, json=out.json,
        vars=out.vars, table=out.table))


def figures(config):
    exp = sweeps.experiment(config, _exp(config))
    n = len(sweeps.seeds(exp))
    return {"pedflow": ("figures/pedflow.gp",
                        {"pointsfile": "points", "bandsfile": "bands", "expfile": "experiments", "curvesfile": "curves"},
                        {"aspects": " ".join(sweeps.param_values(exp)),
                         "plottitle": "Specific flow, model and experiments [{} profile, {} seed{} per model point]".format(
                             config["profile"], n, "s" if n > 1 else "")})}


def _exp(config):
    return config[BLOCK]["experiment"]


def _table1(config):
    return config["table1"]["experiment"]


def _first_seed_summaries(config):
    """The first-seed runs of the pedestrian-exponent experiment and of Table 1: their resolved scenes give
    the stadium the model's pedestrians are."""
    out = []
    for name in (_exp(config), _table1(config)):
        out += sweeps.summaries(config, name, seed=sweeps.seeds(sweeps.experiment(config, name))[0])
    return out
