# PLACEHOLDER (written by the pipeline helper; the numerics helper replaces this file).
# Contract with the Snakefile: define NUMERICS_OUTPUTS, a list of files (figures, generated .tex)
# that paper/sections/numerics.tex needs; `rule all` and the paper rule depend on them.
NUMERICS_OUTPUTS = []
