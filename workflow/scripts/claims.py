#!/usr/bin/env python3
"""Judge the paper's claims C1-C8 (config/published.yaml) on the data: the entry of the rule `claims`
(workflow/rules/analyse.smk). The criteria and the judges, one module a claim, are in
workflow/pipeline/claims/; this writes data/claims.json, paper/generated/claims.tex, claims_vars.tex, claims_precision.tex (each claim's
precision target and what was reached) and scorecard.tex (the paper's opening page)."""

import argparse
import json
import os
import sys

import yaml

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # workflow/: the pipeline package
from pipeline.claims import judge, report  # noqa: E402
from pipeline.claims.common import load_fits  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    for k in ("friction", "friction-runs", "poly", "speed", "speed-runs", "table1", "forces", "published",
              "json", "tex", "vars", "pedestrian", "helbing-verdict", "social-verdict", "helbing-means", "precision",
              "scorecard", "precision-table"):
        ap.add_argument("--" + k, required=True)
    ap.add_argument("--design", default="{}", help="this profile's design record (config `design:`), JSON")
    ap.add_argument("--full-design", default="", help="the full profile's design overlay (tools/design.py), if any")
    ap.add_argument("--sigmas", type=float, default=2.0)
    ap.add_argument("--majority", type=float, default=0.8)
    ap.add_argument("--similar", type=float, default=0.1)
    ap.add_argument("--max-interval", type=float, default=0.6)
    ap.add_argument("--alpha", type=float, default=0.05)
    ap.add_argument("fits", nargs="*")
    a = ap.parse_args()
    a.precision = json.loads(a.precision)   # config `precision:` as JSON (the rule's params)
    if not 0 < a.alpha < 1:
        raise SystemExit(f"claims.py: claims.alpha = {a.alpha} (config) must lie in (0, 1)")
    with open(a.published) as fh:
        pub = yaml.safe_load(fh)
    results = judge(a, pub)
    texts = {c["id"]: c["text"] for c in pub["claims"]}
    criteria = {"sigmas": a.sigmas, "majority": a.majority, "similar": a.similar,
                "max_interval": a.max_interval, "alpha": a.alpha}
    report.write_json(a.json, results, texts, criteria)
    report.write_table(a.tex, results, texts)
    report.write_vars(a.vars, results, criteria, json.loads(a.design))
    report.write_scorecard(a.scorecard, results, load_fits(a.fits))
    full = {}
    if a.full_design:
        with open(a.full_design) as fh:
            full = (yaml.safe_load(fh) or {}).get("design") or {}
    report.write_precision_table(a.precision_table, results, float(a.precision["budget_core_hours"]), full)
    print(json.dumps({k: v["verdict"] for k, v in results.items()}))


if __name__ == "__main__":
    main()
