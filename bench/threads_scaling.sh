#!/usr/bin/env bash
# Threads against one thread (`swarmplan sim --threads`), at the density of the issue's
# 1,000-rover round: random-walk, the swarmathon noise, uniform cubes, 3 minutes, seed 1, for
# 100 to 1,000 rovers. Each row is the minimum over REPEATS interleaved runs of summary.json's
# wall_seconds, one thread and THREADS threads, and checks that both wrote the same trace.csv.
# Usage: bench/threads_scaling.sh [THREADS] [REPEATS]   (from the repository's root, after
# scripts/build; docs/PERFORMANCE.md)
set -euo pipefail
cd "$(dirname "$0")/.."
THREADS=${1:-2}
REPEATS=${2:-3}
BIN=build/apps/swarmplan
[ -x "$BIN" ] || { echo "bench/threads_scaling.sh: build first (./scripts/build)" >&2; exit 2; }
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "| rovers (arena side) | 1 thread | $THREADS threads | gain |"
echo "|---|---|---|---|"
# rovers, arena side (m), cubes: 0.1 rovers and 0.4 cubes per square metre.
for row in "100 50 1000" "200 45 800" "400 63 1600" "1000 100 4000"; do
  read -r rovers side cubes <<<"$row"
  one=999 many=999
  for _ in $(seq "$REPEATS"); do
    for t in 1 "$THREADS"; do
      rm -rf "$TMP/run$t"
      "$BIN" sim --scenario swarmathon-final --strategy random-walk --noise swarmathon \
        --distribution uniform --seed 1 --minutes 3 --rovers "$rovers" \
        --param arena.side="$side" --param cubes.count="$cubes" --threads "$t" \
        --out "$TMP/run$t" >/dev/null 2>&1
      w=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['wall_seconds'])" \
        "$TMP/run$t/summary.json")
      if [ "$t" = 1 ]; then
        one=$(python3 -c "print(min($one, $w))")
      else
        many=$(python3 -c "print(min($many, $w))")
      fi
    done
    cmp -s "$TMP/run1/trace.csv" "$TMP/run$THREADS/trace.csv" ||
      { echo "bench/threads_scaling.sh: $rovers rovers: the traces differ" >&2; exit 1; }
  done
  python3 -c "print(f'| {$rovers} ({$side} m) | {$one:.3f} s | {$many:.3f} s | x {$one / $many:.2f} |')"
done
