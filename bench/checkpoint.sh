#!/usr/bin/env bash
# Checkpoint cost (issue 13): size of DIR/checkpoint.bin and time per write, for the 600-disk silo and a
# wide silo of 10^5 disks (bench.cpp's wide_silo_1e5). Each run writes 10 checkpoints; summary.json's
# `checkpoints` says how many, how large and how long (write_atomic: temp file + rename included).
# Usage: bash bench/checkpoint.sh [BUILD_DIR]    (prints a Markdown table)
set -euo pipefail
cd "$(dirname "$0")/.."
exitflow=${1:-build}/exitflow
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pitch=$(python3 -c "print(1.05 * 0.36)")
wide_width=$(python3 -c "print((100000 // 25 + 0.5) * $pitch)")
echo "| scene | N | checkpoint size (MB) | ms per write | writes |"
echo "|---|---:|---:|---:|---:|"
run() {  # name, t_end (s), sets...
  local name=$1 t_end=$2
  shift 2
  "$exitflow" run scenes/granular_silo.yaml --out "$work/$name" --quiet --set "$@" \
    integration.t_end="$t_end" measure.checkpoint_interval="$(python3 -c "print($t_end / 10)")" > /dev/null
  python3 - "$name" "$work/$name/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[2]))
c = s["checkpoints"]
print(f"| {sys.argv[1]} | {s['particles']} | {c['bytes'] / 1e6:.3f} | {1e3 * c['seconds'] / c['writes']:.2f} | {c['writes']} |")
PY
}
run silo_disks_600 1.0 bunker.settle_time=100
run wide_silo_1e5 0.05 particles.count=100000 bunker.width="$wide_width" bunker.height=12 driving.g=10 bunker.settle_time=100
