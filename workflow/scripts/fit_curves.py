#!/usr/bin/env python3
"""Sample the fitted curves of data/<exp>_fit.csv for the figures: fit_curves.py FIT.csv OUT.csv

OUT has group,model,x,y: 50 points of every converged fit over the range of D/d it was fitted on.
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
            for i in range(50):
                x = x0 * math.exp(math.log(x1 / x0) * i / 49) if x1 > x0 else x0
                w.writerow([r["group"], r["model"], "%.6g" % x, "%.6g" % (C * (x - k) ** beta)])
            w.writerow([])  # a blank line ends a curve for gnuplot


if __name__ == "__main__":
    main()
