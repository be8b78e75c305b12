#!/usr/bin/env bash
# A batch interrupted at any point by SIGINT, SIGTERM or SIGKILL and run again into the
# same -o ends consistent (README, "What lc3sim guarantees"): the re-run exits 0, its
# summary.csv equals an uninterrupted run's, every listed run has its metrics.json, no
# temporary file is left; SIGINT and SIGTERM stop lc3sim within a second.
#   scripts/interrupt_test.sh [LC3SIM]      (default build/lc3sim)
set -euo pipefail
cd "$(dirname "$0")/.."
lc3sim=${1:-build/lc3sim}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
inputs=(scenarios/ur10_point.yaml scenarios/baxter_mirror.yaml)
"$lc3sim" run "${inputs[@]}" -o "$work/reference" -j 2 > /dev/null
cases=0
for signal in INT TERM KILL; do
  for delay in 0.05 0.6 1.5; do
    out=$work/$signal-$delay
    "$lc3sim" run "${inputs[@]}" -o "$out" -j 2 > "$out.log" 2>&1 &
    pid=$!
    sleep "$delay"
    sent=$(date +%s.%N)
    kill -s "$signal" "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
    stopped=$(date +%s.%N)
    if [ "$signal" != KILL ] && awk -v a="$sent" -v b="$stopped" 'BEGIN { exit !(b - a > 1.0) }'; then
      echo "interrupt test: SIGTERM/SIGINT after ${delay} s took more than 1 s to stop" >&2; exit 1
    fi
    if ! "$lc3sim" run "${inputs[@]}" -o "$out" -j 2 > "$out.rerun.log" 2>&1; then
      echo "interrupt test: the re-run after SIG$signal at ${delay} s failed:" >&2
      cat "$out.rerun.log" >&2; exit 1
    fi
    cmp -s "$work/reference/summary.csv" "$out/summary.csv" || {
      echo "interrupt test: summary.csv after SIG$signal at ${delay} s differs from the reference" >&2
      diff "$work/reference/summary.csv" "$out/summary.csv" >&2 || true; exit 1; }
    if find "$out" -name '*.lc3sim-tmp.*' | grep -q .; then
      echo "interrupt test: temporary files left after SIG$signal at ${delay} s:" >&2
      find "$out" -name '*.lc3sim-tmp.*' >&2; exit 1
    fi
    for run in $(cut -d, -f1 "$out/summary.csv" | tail -n +2 | sort -u); do
      [ -s "$out/$run/metrics.json" ] || { echo "interrupt test: $run has no metrics.json" >&2; exit 1; }
    done
    cases=$((cases + 1))
  done
done
echo "interrupt test: $cases interrupted batches (SIGINT, SIGTERM, SIGKILL at 3 points each) re-run consistent"
