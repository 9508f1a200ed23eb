#!/usr/bin/env bash
# A real run stopped by SIGTERM (what SLURM sends at its time limit) and by SIGINT (Ctrl-C): exit code
# 75, a checkpoint, no summary.json; `exitflow run --resume DIR` (with another thread count) then ends
# with the same exits.csv and summary as the run that was never stopped.
# Usage: checkpoint_signal.sh EXITFLOW_BINARY   (from the repository root; CTest runs it)
set -euo pipefail
exitflow=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scene=scenes/granular_silo.yaml
sets=(--set particles.count=300 bunker.width=5 bunker.height=10 bunker.exit_width=1.2 particles.diameter=0.3
      measure.transient=1 measure.window=12 measure.checkpoint_interval=0.2)

"$exitflow" run "$scene" --out "$work/whole" "${sets[@]}" --quiet > /dev/null

for sig in TERM INT; do
  dir=$work/stopped_$sig
  "$exitflow" run "$scene" --out "$dir" "${sets[@]}" --quiet > /dev/null 2> "$work/err_$sig" &
  pid=$!
  # Wait for the first periodic checkpoint, so that the run is really stepping, then signal it.
  for _ in $(seq 600); do [ -f "$dir/checkpoint.bin" ] && break; sleep 0.05; done
  kill -s "$sig" "$pid"
  rc=0
  wait "$pid" || rc=$?
  if [ -f "$dir/summary.json" ]; then echo "FAIL: the run finished before SIG$sig reached it (make it longer)"; exit 1; fi
  [ "$rc" -eq 75 ] || { echo "FAIL: SIG$sig: exit code $rc, expected 75"; cat "$work/err_$sig"; exit 1; }
  [ -s "$dir/checkpoint.bin" ] || { echo "FAIL: SIG$sig: no checkpoint"; exit 1; }
  grep -q "exitflow run --resume" "$work/err_$sig" || { echo "FAIL: SIG$sig: no hint how to resume"; exit 1; }
  threads=1; [ "$sig" = TERM ] && threads=2   # the unit test resumes with both counts too
  "$exitflow" run --resume "$dir" --set contact.threads=$threads --quiet > /dev/null
  cmp "$work/whole/exits.csv" "$dir/exits.csv" || { echo "FAIL: SIG$sig: exits.csv differs after resume"; exit 1; }
  python3 - "$work/whole/summary.json" "$dir/summary.json" <<'PY'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
machine = {"wall_seconds", "particle_steps_per_second", "stage_seconds", "scene_sha256", "checkpoints"}
diff = {k: (a.get(k), b.get(k)) for k in a.keys() | b.keys() if k not in machine and a.get(k) != b.get(k)}
if diff:
    sys.exit(f"FAIL: summary differs after resume: {diff}")
PY
  [ ! -e "$dir/checkpoint.bin" ] || { echo "FAIL: the finished run kept its checkpoint"; exit 1; }
  echo "SIG$sig: exit 75, resumed, exits.csv and summary identical"
done
