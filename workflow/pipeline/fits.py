"""The power-law fits of exitflow-fit (analysis/), as the studies call it, and their curves for the figures.

    run_fit(tool, runs.csv, fit.json, fit.csv, options)   exitflow-fit on a runs table (raises on failure)
    write_curves(fit.csv, curves.csv)                     group,model,x,y: 50 points of every converged fit
        over the range of D/d it was fitted on (Janda's form C (1 - a1 exp(-x / 2 a2)) x^beta, the others
        C (x - k)^beta), a blank line after each curve (gnuplot). A fit whose curve cannot be drawn there
        (D/d - k <= 0, or a value beyond floating point: a Beverloo fit with as many parameters as points
        can converge to C ~ 1e-307, beta ~ 100) is left out, with a note on stderr (the rule's log).
"""

import csv
import math
import os
import subprocess
import sys


def run_fit(tool, runs, json_out, csv_out, options):
    """exitflow-fit --in runs --json json_out --csv csv_out OPTIONS, its output to stdout (the rule's log)."""
    cmd = [tool, "--in", runs, "--json", json_out, "--csv", csv_out, *options]
    r = subprocess.run(cmd, capture_output=True, text=True)
    sys.stdout.write(r.stdout + r.stderr)
    if r.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed ({r.returncode})")


def write_curves(src, dst):
    with open(src, newline="") as f:
        fits = list(csv.DictReader(f))
    os.makedirs(os.path.dirname(dst) or ".", exist_ok=True)
    with open(dst + ".tmp", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["group", "model", "x", "y"])
        for r in fits:
            if r["converged"] != "1":
                continue
            C, beta = float(r["C"]), float(r["beta"])
            k = float(r["k"] or 0)
            x0, x1 = float(r["x_min"]), float(r["x_max"])
            xs = [x0 * math.exp(math.log(x1 / x0) * i / 49) if x1 > x0 else x0 for i in range(50)]
            try:
                if r["model"] == "janda":
                    a1, a2 = float(r["a1"]), float(r["a2"])
                    ys = [C * (1 - a1 * math.exp(-x / (2 * a2))) * x ** beta for x in xs]
                else:
                    ys = [C * (x - k) ** beta for x in xs]
            except (OverflowError, ValueError, ZeroDivisionError):
                ys = []
            if len(ys) < len(xs) or not all(isinstance(y, float) and math.isfinite(y) for y in ys):
                print(f"fit curves: {r['group']} {r['model']} (C = {C:g}, beta = {beta:g}, k = {k:g})"
                      f" cannot be drawn on [{x0:g}, {x1:g}]: left out", file=sys.stderr)
                continue
            for x, y in zip(xs, ys):
                w.writerow([r["group"], r["model"], "%.6g" % x, "%.6g" % y])
            w.writerow([])  # a blank line ends a curve for gnuplot
    os.replace(dst + ".tmp", dst)
