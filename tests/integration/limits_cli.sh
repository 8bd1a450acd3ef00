#!/usr/bin/env bash
# Bounded work (maps/include/swarmplan/maps/WorkLimits.hpp): every count or size past what the
# machine can do is refused before the work starts: exit 2, one stderr line naming the problem,
# nothing written. No check here measures time (figures go to docs/PERFORMANCE.md); the limits
# are checked before any allocation or loop that depends on them, which is what makes them fast.
# Usage: limits_cli.sh SWARMPLAN_BINARY SCRATCH_DIR
set -uo pipefail

# shellcheck source=cli_checks.bash
source "$(dirname "$0")/cli_checks.bash"
cli_checks_begin "$@"

# refused NAME PATTERN ARGS...: `swarmplan ARGS` exits 2 with one line matching PATTERN and
# leaves the folder out/ (where every command below writes) as empty as it was.
refused() {
  local name=$1 pattern=$2
  shift 2
  rm -rf out && mkdir out
  "$BIN" "$@" >"$name.stdout" 2>"$name.stderr"
  local rc=$?
  local line
  line=$(head -c 300 "$name.stderr")
  if [ "$rc" -ne 2 ]; then
    fail "$name: exit $rc, expected 2 ($line)"
  elif [ "$(wc -l <"$name.stderr")" -ne 1 ] || ! grep -q '^swarmplan: error: ' "$name.stderr"; then
    fail "$name: stderr is not one 'swarmplan: error:' line: $line"
  elif ! grep -qE -- "$pattern" "$name.stderr"; then
    fail "$name: the message does not say /$pattern/: $line"
  elif [ -n "$(ls -A out)" ]; then
    fail "$name: left files behind: $(ls -A out)"
  else
    pass "$name: $line"
  fi
}

# Sparse files: their size is seen before a byte is read, and they take no disk space.
truncate -s 300M huge.geojson huge.yaml huge.json huge.bt
# A circle of 6,000 vertices (over the 5,000 a field may have).
python3 - <<'PY'
import math
n = 6000
ring = ",".join("[%.6f, %.6f]" % (50 * math.cos(2 * math.pi * k / n), 50 * math.sin(2 * math.pi * k / n))
                for k in range(n))
open("many-vertices.yaml", "w").write("name: circle\nouter: [%s]\nzone: {centre: [0, 0], side: 1.0}\n" % ring)
PY

# --- partition: parts, swath, vertices, file size ----------------------------------------------
PART=(partition --field swarmathon-prelim --out out/plan.json --geojson out/plan.geojson)
refused partition-rovers-1e8 "100000000 rovers; a plan has at most 4096 parts" \
  "${PART[@]}" --rovers 100000000
refused partition-rovers-5000 "5000 rovers; a plan has at most 4096 parts" "${PART[@]}" --rovers 5000
refused partition-swath-tiny "swath lines; a plan has at most 200000" "${PART[@]}" --swath 0.0001
refused partition-vertices "6000 vertices in 1 rings; a field has at most 5000" \
  partition --field many-vertices.yaml --out out/plan.json
refused partition-file-size "huge.geojson: larger than 256 MiB" \
  partition --field huge.geojson --out out/plan.json

# --- sim: rovers, round length, tick, trace, cubes, rocks, scenario file size -------------------
refused sim-rovers "--rovers .*out of range \[1, 10000\]" sim --rovers 100000 --out out/run
refused sim-minutes "rover-steps; a round has at most 3e\+08" sim --minutes 1000000 --out out/run
refused sim-tick "rover-steps; a round has at most" \
  sim --rovers 100 --param world.tick=0.0001 --out out/run
refused sim-trace "rows; a round's trace has at most 2e\+07 \(raise world.trace_interval\)" \
  sim --rovers 100 --minutes 1000 --param world.trace_interval=0 --out out/run
refused sim-cubes "cubes.count.*out of range \[0, 100000\]" \
  sim --param cubes.count=1000000 --out out/run
refused sim-rocks "arena.rocks.*out of range \[0, 1000\]" sim --param arena.rocks=5000 --out out/run
refused sim-rock-vertices "1000 rocks of 256 sides make 256004 vertices; a field has at most 5000" \
  sim --param arena.rocks=1000 --param arena.rock_sides=256 --out out/run
refused sim-scenario-size "huge.yaml: larger than 256 MiB" sim --scenario huge.yaml --out out/run

# --- sweep: grid size, seeds, rovers, minutes, resumed runs.csv -----------------------------------
SWEEP=(sweep --strategies random-walk --distributions uniform --out out/sweep)
refused sweep-seed-range "more than 1000000 seeds; a sweep has at most 1000000 runs" \
  "${SWEEP[@]}" --seeds 0-100000000000
refused sweep-grid "grid has 2e\+06 runs .*; a sweep has at most 1000000" \
  sweep --strategies random-walk,ddsa --distributions uniform --seeds 1-1000000 --out out/sweep
refused sweep-rovers "--rovers '20000': a swarm has 1 to 10000 rovers" \
  "${SWEEP[@]}" --rovers 20000 --seeds 1
refused sweep-minutes "--minutes 1e\+07: must be in \(0, 1e\+06\]" \
  "${SWEEP[@]}" --minutes 1e7 --seeds 1
refused sweep-round "rover-steps; a round has at most" "${SWEEP[@]}" --minutes 200000 --seeds 1
# A sweep folder whose runs.csv is too large to resume: refused, and the folder left as it was.
mkdir -p resume && truncate -s 300M resume/runs.csv
"$BIN" sweep --strategies random-walk --distributions uniform --seeds 1 --minutes 0.1 \
  --out resume >resume.stdout 2>resume.stderr
rc=$?
if [ "$rc" -eq 2 ] && grep -q "runs.csv: larger than 256 MiB" resume.stderr &&
  [ "$(ls resume)" = "runs.csv" ] && [ "$(stat -c %s resume/runs.csv)" -eq $((300 << 20)) ]; then
  pass "sweep-resume-size: $(head -c 200 resume.stderr)"
else
  fail "sweep-resume-size: exit $rc, $(head -c 200 resume.stderr), folder: $(ls resume)"
fi

# --- map, export: picture width, map and plan file sizes -------------------------------------------
refused map-width "--width 20000: must be in \[200, 10000\]" \
  map --map huge.bt --width 20000 --out out/map.png
refused map-file-size "huge.bt.*larger than 256 MiB" map --map huge.bt --out out/map.png
refused export-plan-size "huge.json: larger than 256 MiB" \
  export --plan huge.json --format csv --out out/plan.csv

cli_checks_end
