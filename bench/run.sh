#!/usr/bin/env bash
# The performance suite of issue 6, in one command:
#
#   bash bench/run.sh [--quick] [--threads N] [--repeat R] [--lammps] [extra exitflow-bench options]
#
# Builds Release into build/ (if needed), runs build/exitflow-bench and appends its rows to
# bench/results/<hostname>.csv (date, host, commit, compiler, threads, case, throughput by wall and by
# CPU time, stage fractions, contacts and memory per particle). --lammps also runs the LAMMPS
# side-by-side comparison (bench/lammps/compare.py; needs Debian's `lammps` and `python3-lammps`).
# Each case runs 3 times and the fastest is kept (--repeat R to change it).
# Timings on a shared machine are noisy: compare the cpu columns, or instruction counts
# (valgrind --tool=callgrind build/exitflow-bench --quick --only silo_disks).
set -euo pipefail
cd "$(dirname "$0")/.."
lammps=0
args=()
for a in "$@"; do
  if [[ $a == --lammps ]]; then lammps=1; else args+=("$a"); fi
done
build=${EXITFLOW_BUILD:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j2 --target exitflow exitflow-bench >/dev/null
mkdir -p bench/results
commit=$(git describe --always --dirty 2>/dev/null || echo unknown)
"$build/exitflow-bench" --commit "$commit" --csv "bench/results/$(hostname).csv" --repeat 3 "${args[@]}"
if (( lammps )); then
  if command -v lmp >/dev/null; then
    python3 bench/lammps/compare.py --exitflow "$build/exitflow"
  else
    echo "lmp not installed: skipping the LAMMPS comparison"
  fi
fi
