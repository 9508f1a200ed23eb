#!/usr/bin/env bash
# Regenerates everything: installs missing Debian packages (as root), builds the simulator, runs every
# simulation of the chosen profile, draws every figure and table, and builds paper/paper.pdf.
# Usage: bash tools/regenerate.sh [quick|full|ci]     (default: quick)
#
# Progress: one line when the count of finished jobs changes, at most one every 10 s (and the last),
# with the time so far and an estimate of the time left (elapsed x jobs left / jobs done: jobs differ
# in length, so it is rough early on). Snakemake's whole output goes to logs/regenerate-PROFILE.log;
# its error messages are also shown here. The exit status is snakemake's.
set -euo pipefail
cd "$(dirname "$0")/.."
profile=${1:-quick}
bash tools/install-deps.sh
start=$(date +%s)
mkdir -p logs
log="logs/regenerate-${profile}.log"
echo "exitflow: profile ${profile}; snakemake's full log: ${log}" >&2

mmss() { printf '%dm%02ds' $(($1 / 60)) $(($1 % 60)); }

# Reads snakemake's output ("N of M steps (P%) done") and prints the progress lines.
progress() {
  local line jobs=0 total=0 shown=-1 last=0 elapsed
  while IFS= read -r line; do
    if [[ $line =~ ^([0-9]+)\ of\ ([0-9]+)\ steps\ \([0-9]+%\)\ done ]]; then
      jobs=${BASH_REMATCH[1]} total=${BASH_REMATCH[2]}
    elif [[ $line == *Error* || $line == *Exiting* ]]; then
      echo "  $line" >&2
    fi
    if ((jobs > 0 && jobs != shown && (EPOCHSECONDS - last >= 10 || jobs == total))); then
      elapsed=$((EPOCHSECONDS - start))
      printf 'exitflow: %d/%d jobs (%d%%), %s elapsed, about %s left\n' "$jobs" "$total" $((100 * jobs / total)) \
        "$(mmss "$elapsed")" "$(mmss $((elapsed * (total - jobs) / jobs)))" >&2
      shown=$jobs last=$EPOCHSECONDS
    fi
  done
}

rc=0
snakemake --cores "$(nproc)" --configfile "config/${profile}.yaml" --rerun-incomplete 2>&1 |
  tee "$log" | progress || rc=${PIPESTATUS[0]}
if [ "$rc" -ne 0 ]; then
  echo "exitflow: snakemake failed (exit status ${rc}) after $(mmss $(($(date +%s) - start))); see ${log}" >&2
  exit "$rc"
fi
echo "exitflow: profile ${profile} done in $(( $(date +%s) - start )) s -> paper/paper.pdf" >&2
