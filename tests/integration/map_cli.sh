#!/usr/bin/env bash
# End-to-end test of the maps in `swarmplan sim` and of `swarmplan map`.
# Usage: map_cli.sh SWARMPLAN_BINARY SCRATCH_DIR
# Checks: a sim run directory holds map.bt (OctoMap's binary signature), coverage.json (its keys,
# consistent with summary.json's coverage and coverage_over_time) and, with --picture,
# coverage.png; `swarmplan map --run` draws that picture again byte for byte; `--map` draws a
# .bt alone and over a field, in PNG and SVG; `--cells` writes the cells as x,y,state rows that
# agree with summary.json; bad input exits 2 with one line on stderr and
# writes nothing.
set -uo pipefail

# shellcheck source=cli_checks.bash
source "$(dirname "$0")/cli_checks.bash"
cli_checks_begin "$@"
is_png() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]; }

# --- help ------------------------------------------------------------------------------
if out=$("$BIN" map --help 2>&1) && echo "$out" | grep -q "Usage" && echo "$out" | grep -q -- "--run"; then
  pass "help: swarmplan map --help"
else
  fail "help: swarmplan map --help did not print a usage"
fi

# --- a run with rocks, so that the sonars report obstacles (10 minutes: in 3, only about half
# of the seeds meet a rock) ---------------------------------------------------------------
if ! "$BIN" sim --scenario swarmathon-prelim-rocks --minutes 10 --seed 6 --picture --out run \
  >sim.out 2>sim.err; then
  fail "sim --picture: $(cat sim.err)"
fi
for f in summary.json trace.csv map.bt coverage.json run.png coverage.png; do
  if [ -s "run/$f" ]; then pass "run/$f written"; else fail "run/$f missing or empty"; fi
done
if head -1 run/map.bt | grep -q '^# Octomap OcTree binary file'; then
  pass "map.bt is an OctoMap binary file"
else
  fail "map.bt has no OctoMap header"
fi
is_png run/coverage.png && pass "coverage.png is a PNG" || fail "coverage.png is not a PNG"

# summary.json and coverage.json agree; coverage only grows.
if python3 - run <<'PY'
import json, sys
d = sys.argv[1]
s = json.load(open(d + "/summary.json"))
c = json.load(open(d + "/coverage.json"))
assert c["format"] == "swarmplan-coverage" and c["version"] == 1
for k in ("resolution", "origin", "cols", "rows", "field", "counts_rle", "fraction", "label"):
    assert k in c, k
over = s["coverage_over_time"]
assert len(over) == len(s["collected_over_time"]) and len(over) > 2
assert all(b[1] >= a[1] for a, b in zip(over, over[1:])), "coverage fell"
assert abs(over[-1][1] - s["coverage"]) < 1e-12
assert abs(c["fraction"] - s["coverage"]) < 1e-12, (c["fraction"], s["coverage"])
assert 0.0 < s["coverage"] < 1.0
assert sum(c["counts_rle"][1::2]) == c["cols"] * c["rows"]
assert s["map"]["obstacle_cells"] > 0, "no obstacle reached the map"
assert s["parameters"]["map.resolution"] == 0.1 and s["parameters"]["coverage.resolution"] == 0.1
PY
then
  pass "summary.json coverage fields agree with coverage.json"
else
  fail "summary.json / coverage.json disagree"
fi

# --- swarmplan map ---------------------------------------------------------------------
if "$BIN" map --run run --out again.png >map.out 2>map.err && cmp -s again.png run/coverage.png; then
  pass "map --run draws coverage.png again, byte for byte"
else
  fail "map --run: $(cat map.err) (or the picture differs)"
fi
if "$BIN" map --run run --out again.svg >/dev/null 2>map.err && grep -q "<svg" again.svg; then
  pass "map --run --out .svg"
else
  fail "map --run --out .svg: $(cat map.err)"
fi
if "$BIN" map --map run/map.bt --field swarmathon-prelim-rocks --seed 6 --out alone.png >/dev/null 2>map.err &&
  is_png alone.png && "$BIN" map --map run/map.bt --out bare.svg >/dev/null 2>>map.err && [ -s bare.svg ]; then
  pass "map --map over a field and alone"
else
  fail "map --map: $(cat map.err)"
fi

# The same seed gives the same map file and coverage.
"$BIN" sim --scenario swarmathon-prelim-rocks --minutes 10 --seed 6 --out run2 >/dev/null 2>&1
if cmp -s run/map.bt run2/map.bt && cmp -s run/coverage.json run2/coverage.json; then
  pass "same seed, same map.bt and coverage.json"
else
  fail "same seed gave a different map.bt or coverage.json"
fi

# --- bad input ---------------------------------------------------------------------------
printf 'not an octree\n' >garbage.bt
mkdir -p emptyrun
check_bad() {
  local what=$1
  shift
  rm -f bad.png
  local rc=0
  "$BIN" map "$@" >bad.out 2>bad.err || rc=$?
  if [ "$rc" -ne 2 ]; then
    fail "$what: exit code $rc, expected 2 ($(head -c 300 bad.err))"
  elif [ "$(wc -l <bad.err)" -ne 1 ] || ! grep -q '^swarmplan: error: ' bad.err; then
    fail "$what: stderr is not one 'swarmplan: error:' line: $(head -c 300 bad.err)"
  elif ls bad.png bad.png.tmp* >/dev/null 2>&1; then
    fail "$what: output left behind"
  else
    pass "$what -> exit 2: $(cat bad.err)"
  fi
}
check_bad "neither --run nor --map" --out bad.png
check_bad "both --run and --map" --run run --map run/map.bt --out bad.png
check_bad "no --out" --run run
check_bad "--out not a picture" --run run --out bad.jpg
check_bad "--run not a directory" --run nowhere --out bad.png
check_bad "--run without coverage.json" --run emptyrun --out bad.png
check_bad "--map missing" --map nowhere.bt --out bad.png
check_bad "--map not an octree" --map garbage.bt --out bad.png
check_bad "--map wrong extension" --map run/summary.json --out bad.png
check_bad "--field unknown" --map run/map.bt --field no-such-field --out bad.png
check_bad "--field with --run" --run run --field swarmathon-prelim --out bad.png
check_bad "--width out of range" --run run --width 5 --out bad.png
check_bad "--out into a missing folder" --run run --out no/such/dir/bad.png

# --- the map's cells as CSV, readable without OctoMap ---------------------------------------
if "$BIN" map --map run/map.bt --cells cells.csv >cells.out 2>cells.err &&
  "$BIN" map --run run --cells cells-run.csv --out cells-run.png >/dev/null 2>&1; then
  pass "map --cells writes cells.csv (with and without a picture)"
else
  fail "map --cells: $(cat cells.err)"
fi
cmp -s cells.csv cells-run.csv && pass "--map and --run give the same cells" ||
  fail "--map and --run cells differ"
is_png cells-run.png && pass "--cells with --out also draws the picture" ||
  fail "--cells with --out drew no picture"
# Every row a cell centre of the map's resolution, states visited/occupied only, ordered; the
# counts those of summary.json's map.
if python3 - run/summary.json cells.csv <<'PY'
import csv, json, sys
summary = json.load(open(sys.argv[1]))["map"]
rows = list(csv.reader(open(sys.argv[2])))
assert rows[0] == ["x", "y", "state"], rows[0]
body = rows[1:]
res = summary["resolution"]
seen = {"visited": 0, "occupied": 0}
keys = []
for x, y, state in body:
    assert state in seen, state
    seen[state] += 1
    for v in (float(x), float(y)):
        k = v / res - 0.5
        assert abs(k - round(k)) < 1e-6, (x, y)
    keys.append((float(x), float(y), state))
assert keys == sorted(keys), "rows not ordered by x, y, state"
assert seen["occupied"] == summary["obstacle_cells"], (seen, summary)
assert seen["visited"] == summary["visited_cells"], (seen, summary)
assert seen["occupied"] > 0, "no obstacle cell in a rocky round: the check shows nothing"
PY
then
  pass "cells.csv: centres, states and counts agree with summary.json"
else
  fail "cells.csv disagrees with summary.json"
fi
check_cells_bad() {
  local what=$1
  shift
  rm -f bad.csv
  local rc=0
  "$BIN" map "$@" >bad.out 2>bad.err || rc=$?
  if [ "$rc" -ne 2 ] || [ "$(wc -l <bad.err)" -ne 1 ]; then
    fail "$what: exit $rc, stderr $(head -c 300 bad.err)"
  elif ls bad.csv bad.csv.tmp* bad.png >/dev/null 2>&1; then
    fail "$what: output left behind"
  else
    pass "$what -> exit 2: $(cat bad.err)"
  fi
}
check_cells_bad "--cells not .csv" --map run/map.bt --cells bad.txt
check_cells_bad "--cells into a missing folder" --map run/map.bt --cells no/such/bad.csv
check_cells_bad "--cells with a bad --out: nothing written" --map run/map.bt --cells bad.csv \
  --out bad.jpg

cli_checks_end
