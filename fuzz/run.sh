#!/usr/bin/env bash
# Fuzzes the scene reader for SECONDS seconds (default 60): builds fuzz/scene_fuzzer with clang++ in
# build-fuzz (ASan + UBSan, coverage of the engine library), runs it on a copy of fuzz/corpus, and
# prints the inputs tried and the findings. Exit status 0: no finding; 1: a finding (kept in
# build-fuzz/fuzz-findings/; copy it to fuzz/regressions/ once fixed); other: the build failed.
# Usage: bash fuzz/run.sh [SECONDS]      (BUILD_DIR may be set; one process, niced)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
build=${BUILD_DIR:-build-fuzz}
CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEXITFLOW_SANITIZE=ON \
  -DEXITFLOW_PARTS=fuzz >/dev/null
cmake --build "$build" -j"$(nproc)" --target scene_fuzzer >/dev/null

# The corpus grows in a scratch copy (seeds and the kept findings), so the committed files stay small.
work="$build/fuzz-corpus"
findings="$build/fuzz-findings"
mkdir -p "$work" "$findings"
cp fuzz/corpus/* fuzz/regressions/* "$work/"
log="$build/fuzz.log"
status=0
nice "$build/fuzz/scene_fuzzer" "$work" -max_total_time="$seconds" -max_len=4096 -timeout=5 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$findings/" >"$log" 2>&1 || status=$?

execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
echo "fuzz: $seconds s, $execs inputs tried (execs), corpus $(ls "$work" | wc -l) files"
if [ "$status" -ne 0 ]; then
  echo "fuzz: FINDING (libFuzzer exit $status); the input is in $findings/:"
  ls -1 "$findings"
  grep -E 'FINDING|ERROR: |runtime error|SUMMARY' "$log" | head -20 || true
  echo "full log: $log"
  exit 1
fi
echo "fuzz: no finding"
