# PLACEHOLDER (written by the pipeline helper; the cross-check helper replaces this file).
# Contract with the Snakefile: define CROSSCHECK_OUTPUTS, a list of files (figures, generated .tex)
# that paper/sections/crosscheck.tex needs; `rule all` and the paper rule depend on them.
CROSSCHECK_OUTPUTS = []
