#!/usr/bin/env bash
# Installs the Debian 12 packages exitflow needs, when run as root; otherwise prints what to install.
# Why each is there: README.md, "Dependencies".
set -euo pipefail
packages=(
  # build and libraries of the simulator
  git cmake make ninja-build g++ pkg-config
  libeigen3-dev libyaml-cpp-dev libcli11-dev libfmt-dev nlohmann-json3-dev libssl-dev
  googletest libgtest-dev libbenchmark-dev libbox2d-dev libhwy-dev
  # the Python module (python/) and its tests (tests/pymodule)
  python3-dev pybind11-dev python3-pytest
  # workflow, figures, paper
  snakemake python3-yaml python3-numpy python3-scipy gnuplot-nox
  latexmk texlive-latex-base texlive-latex-recommended texlive-latex-extra texlive-fonts-recommended
  poppler-utils
  # movies (render/: Cairo draws, ffmpeg encodes), the ParaView read-back test and its screenshot (xvfb)
  libcairo2-dev ffmpeg python3-vtk9 xvfb
  # the SLURM test of the cluster profile
  slurm-wlm munge
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
if [ "$(id -u)" -ne 0 ]; then
  echo "exitflow: missing Debian packages; install them with:" >&2
  echo "  sudo apt-get install -y ${missing[*]}" >&2
  exit 1
fi
echo "exitflow: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
