#!/usr/bin/env bash
# The pipeline survives a kill (issue 13): a small sweep is run once undisturbed and once killed with
# SIGKILL (Snakemake and the simulation it is running, the whole process group) while a run is half
# done. After `snakemake --unlock` and a rerun, the finished runs must not have been recomputed, the
# killed run must have resumed from its periodic checkpoint, and the aggregated CSV must equal the
# undisturbed one (but for the wall-clock column).
# Usage: pipeline_kill.sh BUILD_DIR   (from the repository root; CTest runs it; needs snakemake)
set -euo pipefail
repo=$(pwd)
build=$(realpath "$1")
git -C "$repo" rev-parse --git-dir > /dev/null 2>&1 || { echo "pipeline_kill: needs a git checkout (it copies the tracked files)"; exit 1; }
work=$(mktemp -d)
# On the way out, kill what is left of the killed pipeline's process group, if it was started (never
# group 0: that is this script's own group, and CTest's).
cleanup() {
  local g
  g=$(cat "$work/pgid" 2>/dev/null || true)
  if [[ "$g" =~ ^[1-9][0-9]*$ ]]; then kill -KILL -- "-$g" 2>/dev/null || true; fi
  rm -rf "$work"
}
trap cleanup EXIT

# A copy of the workflow (tracked and new files) whose build/ is this build: the build rule's outputs
# are made newer than the copied sources, so the copy runs the binaries that CTest just built.
make_copy() {
  mkdir -p "$1"
  (cd "$repo" && git ls-files -z --cached --others --exclude-standard Snakefile workflow config scenes |
     xargs -0 tar cf -) | tar xf - -C "$1"
  ln -s "$build" "$1/build"
  /usr/bin/python3 - "$1" <<'PY'
import sys, yaml
root = sys.argv[1]
c = yaml.safe_load(open(f"{root}/config/ci.yaml"))
c["experiments"]["kill"] = {
    "title": "kill test", "scene": "scenes/granular_silo.yaml", "param": "mu", "key": "contact.mu",
    "values": [0.3], "d": 0.36, "D_over_d": [5, 6, 7], "seeds": 2,
    "set": {"particles.diameter": 0.36, "measure.window": 10.0, "measure.checkpoint_interval": 0.5},
}
yaml.safe_dump(c, open(f"{root}/kill.yaml", "w"))
PY
}
smk() { (cd "$1" && snakemake data/kill.csv -c1 --rerun-incomplete --configfile kill.yaml); }
touch_build() { (cd "$1" && snakemake -c1 --configfile kill.yaml --touch build/exitflow > /dev/null 2>&1) || true; }

make_copy "$work/whole"
touch_build "$work/whole"
smk "$work/whole" > "$work/whole.log" 2>&1 || { cat "$work/whole.log"; exit 1; }
echo "undisturbed: $(grep -c "^rule simulate\|^localrule simulate" "$work/whole.log" || true) runs"

make_copy "$work/killed"
touch_build "$work/killed"
runs=$work/killed/data/runs/kill
setsid bash -c 'echo $$ > "$0/pgid"; cd "$0/killed" && exec snakemake data/kill.csv -c1 --configfile kill.yaml' \
  "$work" > "$work/killed.log" 2>&1 &
# Kill once two runs are done and a third has written a checkpoint but not finished.
victim=
for _ in $(seq 1200); do
  done_runs=$(find "$runs" -name summary.json 2>/dev/null | wc -l || true)
  for ck in $(find "$runs" -name checkpoint.bin 2>/dev/null || true); do
    d=$(dirname "$ck")
    [ -f "$d/summary.json" ] || victim=$d
  done
  [ "$done_runs" -ge 2 ] && [ -n "$victim" ] && break
  victim=
  sleep 0.05
done
[ -n "$victim" ] || { echo "FAIL: no run in progress with a checkpoint to kill"; cat "$work/killed.log"; exit 1; }
kill -KILL -- "-$(cat "$work/pgid")"
sleep 0.5
finished=$(find "$runs" -name summary.json | sort)
declare -A before
for f in $finished; do before[$f]=$(stat -c %y "$f"); done
echo "killed with $(echo "$finished" | wc -w) runs finished, ${victim#"$work"/killed/} in progress"

(cd "$work/killed" && snakemake --configfile kill.yaml --unlock > /dev/null 2>&1)
smk "$work/killed" > "$work/rerun.log" 2>&1 || { cat "$work/rerun.log"; exit 1; }

for f in $finished; do
  [ "$(stat -c %y "$f")" = "${before[$f]}" ] || { echo "FAIL: $f was recomputed"; exit 1; }
done
rel=${victim#"$work"/killed/}
log=$work/killed/logs/${rel#data/}.log
grep -q "resuming from" "$log" || { echo "FAIL: the killed run did not resume ($log)"; cat "$log"; exit 1; }
/usr/bin/python3 - "$work/whole/data/kill.csv" "$work/killed/data/kill.csv" <<'PY'
import csv, sys
a, b = ([{k: v for k, v in r.items() if k != "wall_seconds"} for r in csv.DictReader(open(f))] for f in sys.argv[1:])
if a != b:
    sys.exit(f"FAIL: aggregated CSVs differ:\n{a}\n{b}")
PY
echo "OK: finished runs kept, the killed run resumed, data/kill.csv identical to the undisturbed pipeline's"
