"""The paper reads well or the build fails (issue 30, item 6): no overfull box, no scaled table.

    check_latex_log.py --log paper/paper.log --sources paper/paper.tex paper/sections/*.tex paper/generated/*.tex

Fails (exit 1) on every "Overfull \\hbox", "Overfull \\vbox" or "Float too large for page" (a table or
figure that runs off the page's foot) in the LaTeX log (underfull boxes are fine), printing the log's line number, the message (with the source lines it names) and TeX's excerpt of
the box; and on every \\resizebox or \\scalebox in a source whose argument holds a tabular or an \\input
(our tables are \\input from paper/generated/): a table must fit at the text size, not be shrunk to fit.
Stdlib only."""

import argparse
import re
import sys

OVERFULL = re.compile(r"^(Overfull \\[hv]box |LaTeX Warning: Float too large for page)")
OPENED = re.compile(r"\((\.?/[^\s()]+\.tex)")  # TeX writes "(./generated/x.tex" when it opens a file
SCALE = re.compile(r"\\(resizebox|scalebox)\b")


def overfull_boxes(log_lines):
    """[(log line number, [the message, the file TeX opened last before it, TeX's excerpt of the box])] of
    every overfull box. (The file is a hint: TeX's log does not say where one file ends.)"""
    found, opened = [], None
    for i, line in enumerate(log_lines):
        for m in OPENED.finditer(line):
            opened = m.group(1)
        if OVERFULL.match(line):
            text = [line.rstrip("\n") + (f" (after opening {opened})" if opened else "")]
            for nxt in log_lines[i + 1:i + 6]:  # the excerpt runs to the next blank line or " []"
                if not nxt.strip():
                    break
                text.append(nxt.rstrip("\n"))
            found.append((i + 1, text))
    return found


def group(text, i):
    """(content, end) of the brace group that starts at text[i] or after blanks and [options] there."""
    while i < len(text) and (text[i].isspace() or text[i] == "["):
        i = text.find("]", i) + 1 if text[i] == "[" else i + 1
    if i >= len(text) or text[i] != "{":
        return "", i
    depth, j = 0, i
    while j < len(text):
        if text[j] == "\\":  # \{ and \} are not braces
            j += 2
            continue
        depth += {"{": 1, "}": -1}.get(text[j], 0)
        if depth == 0:
            return text[i + 1:j], j + 1
        j += 1
    return text[i + 1:], len(text)


def scaled_tables(path, text):
    """['path:line: \\resizebox around a table'] for every scaled tabular or \\input in one source."""
    text = re.sub(r"(?<!\\)%.*", "", text)  # comments, not \%
    found = []
    for m in SCALE.finditer(text):
        i = m.end()
        for _ in range(2 if m.group(1) == "resizebox" else 1):  # \resizebox{w}{h}{..}, \scalebox{s}[v]{..}
            _, i = group(text, i)
        body, _ = group(text, i)
        if "tabular" in body or "\\input" in body:
            found.append(f"{path}:{text.count(chr(10), 0, m.start()) + 1}: \\{m.group(1)} around a table")
    return found


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--log", required=True, help="the LaTeX log (paper/paper.log)")
    ap.add_argument("--sources", nargs="*", default=[], help="the paper's .tex files")
    a = ap.parse_args(argv)
    with open(a.log, errors="replace") as fh:
        boxes = overfull_boxes(fh.readlines())
    scaled = []
    for path in a.sources:
        with open(path, errors="replace") as fh:
            scaled += scaled_tables(path, fh.read())
    for n, text in boxes:
        print(f"{a.log}:{n}: " + "\n    ".join(text))
    for s in scaled:
        print(s)
    print(f"check_latex_log: {len(boxes)} overfull box(es), {len(scaled)} scaled table(s)"
          f" in {a.log} and {len(a.sources)} source(s)")
    return 1 if boxes or scaled else 0


if __name__ == "__main__":
    sys.exit(main())
