#!/usr/bin/env bash
# Regenerates everything: installs missing Debian packages (as root), builds the simulator, runs every
# simulation of the chosen profile, draws every figure and table, and builds paper/paper.pdf.
# Usage: bash tools/regenerate.sh [quick|full|ci]     (default: quick)
set -euo pipefail
cd "$(dirname "$0")/.."
profile=${1:-quick}
bash tools/install-deps.sh
start=$(date +%s)
snakemake --cores "$(nproc)" --configfile "config/${profile}.yaml" --rerun-incomplete
echo "exitflow: profile ${profile} done in $(( $(date +%s) - start )) s -> paper/paper.pdf" >&2
