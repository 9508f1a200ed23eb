#!/usr/bin/env python3
"""Sample the fitted curves of data/<exp>_fit.csv for the figures: fit_curves.py FIT.csv OUT.csv
(pipeline.fits.write_curves says what OUT holds)."""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # workflow/: the pipeline package
from pipeline.fits import write_curves  # noqa: E402

if __name__ == "__main__":
    write_curves(sys.argv[1], sys.argv[2])
