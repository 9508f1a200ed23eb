"""workflow/scripts/check_latex_log.py on a synthetic LaTeX log and synthetic sources."""

import contextlib
import io
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "workflow", "scripts"))
import check_latex_log as check  # noqa: E402

LOG = r"""This is pdfTeX, Version 3.141592653-2.6-1.40.24 (TeX Live 2022/Debian) (preloaded format=pdflatex)
(./sections/numerics.tex
Underfull \hbox (badness 10000) in paragraph at lines 12--14
[]\T1/cmr/m/n/10 some text

Overfull \hbox (23.4pt too wide) in paragraph at lines 120--125
[]\T1/cmr/m/n/10 a long line that runs into the margin
 []


Overfull \hbox (5.1pt too wide) in alignment at lines 3--18
[] [] [] []
(./generated/timestep_table.tex)
Overfull \vbox (12.0pt too high) has occurred while \output is active []

)
Output written on paper.pdf (20 pages, 123456 bytes).
"""


def run(argv):
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        rc = check.main(argv)
    return rc, out.getvalue()


class Log(unittest.TestCase):
    def test_every_overfull_box_is_named_with_its_log_line_and_underfull_is_fine(self):
        boxes = check.overfull_boxes(LOG.splitlines(keepends=True))
        self.assertEqual([n for n, _ in boxes], [6, 11, 14])
        self.assertIn("lines 120--125", boxes[0][1][0])
        self.assertIn("a long line", boxes[0][1][1])
        self.assertIn("too high", boxes[2][1][0])
        self.assertIn("(after opening ./sections/numerics.tex)", boxes[0][1][0])
        self.assertIn("(after opening ./generated/timestep_table.tex)", boxes[2][1][0])

    def test_a_log_with_overfull_boxes_fails_and_a_clean_one_passes(self):
        with tempfile.TemporaryDirectory() as d:
            bad, good = os.path.join(d, "bad.log"), os.path.join(d, "good.log")
            with open(bad, "w") as fh:
                fh.write(LOG)
            with open(good, "w") as fh:
                fh.write("\n".join(line for line in LOG.splitlines() if not line.startswith("Overfull")))
            rc, out = run(["--log", bad])
            self.assertEqual(rc, 1)
            self.assertIn("bad.log:6: Overfull \\hbox (23.4pt too wide) in paragraph at lines 120--125 (after", out)
            self.assertIn("3 overfull box(es)", out)
            self.assertEqual(run(["--log", good])[0], 0)


    def test_a_float_taller_than_the_page_fails(self):
        log = LOG.replace("Output written", "LaTeX Warning: Float too large for page by 171.57765pt on input line 71.\n\nOutput written")
        boxes = check.overfull_boxes(log.splitlines(keepends=True))
        self.assertEqual(len(boxes), 4)
        self.assertIn("Float too large for page by 171.57765pt", boxes[3][1][0])


class Sources(unittest.TestCase):
    def test_a_scaled_table_is_found_and_a_scaled_figure_or_a_comment_is_not(self):
        text = "\n".join([
            r"\begin{table}",
            r"\resizebox{\linewidth}{!}{\input{generated/pedflow_table.tex}}",
            r"\scalebox{0.8}{\begin{tabular}{ll} a & b \\ \end{tabular}}",
            r"\resizebox{0.5\linewidth}{!}{%",
            r"  \begin{tabular}{l} \{x\} \end{tabular}}",
            r"% \resizebox{\linewidth}{!}{\input{generated/old.tex}}",
            r"\resizebox{\linewidth}{!}{\includegraphics{figures/out/fig1.pdf}}",
            r"50\% \scalebox{2}{x}",
            r"\end{table}"])
        found = check.scaled_tables("sec.tex", text)
        self.assertEqual(found, ["sec.tex:2: \\resizebox around a table", "sec.tex:3: \\scalebox around a table",
                                 "sec.tex:4: \\resizebox around a table"])

    def test_the_build_fails_on_a_scaled_table_in_a_source(self):
        with tempfile.TemporaryDirectory() as d:
            log, tex = os.path.join(d, "paper.log"), os.path.join(d, "paper.tex")
            with open(log, "w") as fh:
                fh.write("no boxes\n")
            with open(tex, "w") as fh:
                fh.write("\\resizebox{\\linewidth}{!}{\\input{generated/exponents.tex}}\n")
            rc, out = run(["--log", log, "--sources", tex])
            self.assertEqual(rc, 1)
            self.assertIn("paper.tex:1: \\resizebox around a table", out)


if __name__ == "__main__":
    unittest.main()
