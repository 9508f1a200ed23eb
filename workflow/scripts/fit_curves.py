#!/usr/bin/env python3
"""Sample the fitted curves of data/<exp>_fit.csv for the figures: fit_curves.py FIT.csv OUT.csv

OUT has group,model,x,y: 50 points of every converged fit over the range of D/d it was fitted on
(Janda's form C (1 - a1 exp(-x / 2 a2)) x^beta, the others C (x - k)^beta).
A fit whose curve cannot be drawn there (D/d - k <= 0, or a value beyond floating point: a Beverloo fit
with as many parameters as points can converge to C ~ 1e-307, beta ~ 100) is left out, with a note on
stderr (it goes to the rule's log).
"""

import csv
import math
import sys


def main():
    src, dst = sys.argv[1], sys.argv[2]
    with open(src, newline="") as f:
        fits = list(csv.DictReader(f))
    with open(dst, "w", newline="") as f:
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
                print(f"fit_curves.py: {r['group']} {r['model']} (C = {C:g}, beta = {beta:g}, k = {k:g})"
                      f" cannot be drawn on [{x0:g}, {x1:g}]: left out", file=sys.stderr)
                continue
            for x, y in zip(xs, ys):
                w.writerow([r["group"], r["model"], "%.6g" % x, "%.6g" % y])
            w.writerow([])  # a blank line ends a curve for gnuplot


if __name__ == "__main__":
    main()
