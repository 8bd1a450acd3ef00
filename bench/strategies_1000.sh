#!/usr/bin/env bash
# Every built-in strategy with a large swarm: ROVERS rovers (default 1,000) for MINUTES
# (default 1) in a 100 m arena with 4,000 uniform cubes, seed 1, one thread. Prints a row per
# strategy with summary.json's wall_seconds and the cubes collected. The strategies that listen
# to the swarm hear n^2 messages a pose period; this is the check that nothing costs more.
# Usage: bench/strategies_1000.sh [ROVERS] [MINUTES] [STRATEGY...]   (from the repository's
# root, after scripts/build; docs/PERFORMANCE.md)
set -euo pipefail
cd "$(dirname "$0")/.."
ROVERS=${1:-1000}
MINUTES=${2:-1}
shift $(($# < 2 ? $# : 2))
STRATEGIES=("$@")
BIN=build/apps/swarmplan
[ -x "$BIN" ] || { echo "bench/strategies_1000.sh: build first (./scripts/build)" >&2; exit 2; }
# Every registered strategy unless some are named (as bench/sweep_1000.sh lists them).
[ ${#STRATEGIES[@]} -gt 0 ] || mapfile -t STRATEGIES < <("$BIN" strategies | awk '/^[a-z]/{print $1}')
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "| strategy | $ROVERS rovers, $MINUTES min: wall_seconds | collected |"
echo "|---|---|---|"
for s in "${STRATEGIES[@]}"; do
  rm -rf "$TMP/run"
  "$BIN" sim --scenario swarmathon-final --strategy "$s" --rovers "$ROVERS" --minutes "$MINUTES" \
    --param arena.side=100 --param cubes.count=4000 --distribution uniform --seed 1 \
    --out "$TMP/run" >/dev/null
  python3 -c "import json,sys; j=json.load(open(sys.argv[1])); \
print('| %s | %.2f s | %d |' % (sys.argv[2], j['wall_seconds'], j['collected']))" \
    "$TMP/run/summary.json" "$s"
done
