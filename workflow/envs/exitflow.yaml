# The software the rules use, for `snakemake --use-conda` (conda-forge names).
# The supported route is Debian 12's packages (docs/pipeline.md: cmake g++ libeigen3-dev
# libgtest-dev gnuplot-nox latexmk texlive-latex-extra python3-yaml python3-scipy snakemake); this
# file documents the same tools for machines without them and is not exercised by CI (no network there).
channels:
  - conda-forge
dependencies:
  - python >=3.9
  - pyyaml
  - numpy
  - scipy
  - cmake >=3.16
  - make
  - ninja
  - cxx-compiler
  - eigen >=3.3
  - gtest
  - gnuplot
  - texlive-core
