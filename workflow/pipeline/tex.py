"""TeX output shared by the scripts that write paper/generated/*.tex: number formatting, macro names, escaping, atomic writes (stdlib only)."""

import csv
import math
import os


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(s):
    """float of a CSV field, NaN when empty."""
    try:
        return float(s)
    except (TypeError, ValueError):
        return float("nan")


def esc(text):
    """Escape plain text for LaTeX (also turns +- and != into symbols)."""
    text = str(text)
    out = []
    for ch in text:
        out.append({"&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#", "_": r"\_", "{": r"\{",
                    "}": r"\}", "~": r"\textasciitilde{}", "^": r"\textasciicircum{}",
                    "\\": r"\textbackslash{}", "<": r"$<$", ">": r"$>$",
                    "|": r"$|$"}.get(ch, ch))
    s = "".join(out)
    return s.replace("+-", r"$\pm$").replace("!=", r"$\neq$").replace("μ", r"$\mu$")


def f(x, digits=3):
    """A number for the text: NaN -> '--', otherwise `digits` significant digits; below 1e-4 in
    magnitude as a power of ten (3.1e-86 -> \\ensuremath{3.1\\times10^{-86}}), not as 88 decimals."""
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "--"
    if x == 0:
        return "0"
    mag = math.floor(math.log10(abs(x)))
    if mag < -4:
        mant, exp = f"{x:.{max(0, digits - 1)}e}".split("e")
        return f"\\ensuremath{{{mant}\\times10^{{{int(exp)}}}}}"
    decimals = max(0, digits - 1 - mag)
    return f"{x:.{decimals}f}"


# p values below this print as "< 10^{-10}": a p value that small says only "far beyond any level", and
# its digits (chi2.sf of a huge chi2 is 1e-86 or exactly 0) are rounding noise, not information.
P_FLOOR = 1e-10


def p_value(p):
    """A p value for the text and tables: None/NaN -> '--'; two significant digits from 0.001 up
    (0.034, 0.51); below it as a power of ten (3.1e-5 -> \\ensuremath{3.1\\times10^{-5}});
    below P_FLOOR as \\ensuremath{<10^{-10}}. Never as a long decimal."""
    if p is None or (isinstance(p, float) and not math.isfinite(p)):
        return "--"
    if p < P_FLOOR:
        return f"\\ensuremath{{<10^{{{round(math.log10(P_FLOOR))}}}}}"
    if p < 1e-3:
        mant, exp = f"{p:.1e}".split("e")
        return f"\\ensuremath{{{mant}\\times10^{{{int(exp)}}}}}"
    return f(p, 2)


def p_is(p):
    """A p value for a sentence: \\ensuremath{p = 0.034}, or \\ensuremath{p < 10^{-10}} below P_FLOOR."""
    if p is None or not math.isfinite(p):
        return "\\ensuremath{p} = --"
    if p < P_FLOOR:
        return f"\\ensuremath{{p < 10^{{{round(math.log10(P_FLOOR))}}}}}"
    return f"\\ensuremath{{p = {p_value(p)}}}"


def g(x):
    """A parameter value as given: 0.3 -> 0.3, 1e6 -> $10^{6}$, 2.5e5 -> $2.5\times10^{5}$."""
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, str):
        try:  # PyYAML reads 1.0e6 (no exponent sign) as a string
            x = float(x)
        except ValueError:
            return esc(x)
    if isinstance(x, (int, float)) and math.isfinite(x) and x != 0 and abs(x) >= 1e5:
        e = int(math.floor(math.log10(abs(x))))
        m = x / 10 ** e
        return (f"\\ensuremath{{10^{{{e}}}}}" if abs(m - 1) < 1e-12
                else f"\\ensuremath{{{m:g}\\times10^{{{e}}}}}")
    if isinstance(x, float):
        return "%g" % x
    return esc(x)


def range_text(lo, hi, fmt):
    """'a' when both ends agree, else 'a--b'."""
    a, b = fmt(lo), fmt(hi)
    return a if a == b else f"{a}--{b}"


def fd(x, decimals=2):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "--"
    return f"{x:.{decimals}f}"


def macro(name, value):
    """\\newcommand{\\name}{value} (one line, no newline)."""
    return f"\\newcommand{{\\{name}}}{{{value}}}"


def macro_name(*parts):
    """A LaTeX macro name from arbitrary parts: letters only (digits spelled out)."""
    digits = "Zero One Two Three Four Five Six Seven Eight Nine".split()
    name = ""
    for p in parts:
        for ch in str(p):
            if ch.isalpha():
                name += ch
            elif ch.isdigit():
                name += digits[int(ch)]
            elif ch == ".":
                name += "p"
    return name


def finite(v):
    """v with every non-finite float replaced by None (JSON has no NaN)."""
    if isinstance(v, float):
        return v if math.isfinite(v) else None
    if isinstance(v, dict):
        return {k: finite(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [finite(x) for x in v]
    return v


def write(path, text):
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    with open(path + ".tmp", "w") as fh:
        fh.write(text)
    os.replace(path + ".tmp", path)
