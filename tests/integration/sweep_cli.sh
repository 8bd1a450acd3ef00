#!/usr/bin/env bash
# End-to-end test of `swarmplan sweep`.
# Usage: sweep_cli.sh SWARMPLAN_BINARY SCRATCH_DIR
# Checks: the same grid gives the same rows (all columns but wall_seconds) with 1 job, 2 jobs
# and under `mpirun -n 2` (skipped, and said so, when mpirun is missing); a sweep killed in the
# middle, and a runs.csv with a torn last row, resume without duplicates or losses; the summary
# files and plots are written; --profiles and --behaviours are axes of the grid (a cell per
# profile and behaviour); bad input exits 2 with one line on stderr and writes nothing.
set -uo pipefail

# shellcheck source=cli_checks.bash
source "$(dirname "$0")/cli_checks.bash"
cli_checks_begin "$@"

# A small grid of short rounds: 2 strategies x 2 distributions x 2 swarm sizes x 3 seeds.
GRID=(--scenarios swarmathon-prelim --strategies random-walk,ddsa --distributions uniform,power-law
  --rovers 3,4 --seeds 1-3 --minutes 1.5)
RUNS=24

# runs.csv without its last column (wall_seconds), which alone depends on the machine.
outcomes() { cut -d, -f1-24 "$1/runs.csv"; }

# --- help -------------------------------------------------------------------------------
if out=$("$BIN" sweep --help 2>&1) && echo "$out" | grep -q "Usage" && echo "$out" | grep -q -- "--seeds" &&
  echo "$out" | grep -q -- "--profiles .*gazebo" && echo "$out" | grep -q -- "--behaviours .*base-code"; then
  pass "help: swarmplan sweep --help, with --profiles and --behaviours"
else
  fail "help: swarmplan sweep --help did not print a usage"
fi

# --- one job and two jobs ---------------------------------------------------------------
if "$BIN" sweep "${GRID[@]}" --jobs 1 --out one >one.log 2>one.err; then
  pass "sweep --jobs 1 exits 0"
else
  fail "sweep --jobs 1: $(tail -3 one.err)"
fi
if "$BIN" sweep "${GRID[@]}" --jobs 2 --out two >two.log 2>two.err; then
  pass "sweep --jobs 2 exits 0"
else
  fail "sweep --jobs 2: $(tail -3 two.err)"
fi
rows=$(($(wc -l <one/runs.csv) - 1))
if [ "$rows" -eq "$RUNS" ]; then pass "runs.csv has $RUNS rows"; else fail "runs.csv has $rows rows, expected $RUNS"; fi
if [ "$(head -1 one/runs.csv)" = "$(head -1 two/runs.csv)" ] &&
  head -1 one/runs.csv | grep -q "^scenario,profile,behaviour,strategy,distribution,rovers,minutes,params,seed,.*collected,coverage,.*wall_seconds$"; then
  pass "runs.csv header has the key, the outcome and wall_seconds"
else
  fail "runs.csv header: $(head -1 one/runs.csv)"
fi
if diff <(outcomes one) <(outcomes two) >/dev/null; then
  pass "1 job and 2 jobs give the same rows"
else
  fail "1 job and 2 jobs differ: $(diff <(outcomes one) <(outcomes two) | head -4)"
fi
if [ "$(cut -d, -f2,3 one/runs.csv | tail -n +2 | sort -u)" = "swarmathon,swarmplan" ]; then
  pass "without --profiles/--behaviours every run has the scenario's own (swarmathon, swarmplan)"
else
  fail "profile and behaviour of a default sweep: $(cut -d, -f2,3 one/runs.csv | sort -u | head -4)"
fi
if [ "$(cut -d, -f12 one/runs.csv | tail -n +2 | sort -u | wc -l)" -gt 1 ]; then
  pass "the outcome varies over the grid (collected is not constant)"
else
  fail "collected is the same in every row"
fi

# --- the summary and the plots -----------------------------------------------------------
if python3 - one <<'PY'; then
import json, sys, math
d = sys.argv[1]
s = json.load(open(f"{d}/summary.json"))
rows = [l.rstrip("\n").split(",") for l in open(f"{d}/runs.csv")][1:]
cells = {}
for r in rows:
    cells.setdefault((r[0], r[1], r[2], r[4], r[5], r[3]), []).append(int(r[11]))
assert len(s["cells"]) == len(cells) == 8, len(s["cells"])
for c in s["cells"]:
    xs = cells[(c["scenario"], c["profile"], c["behaviour"], c["distribution"], str(c["rovers"]), c["strategy"])]
    mean = sum(xs) / len(xs)
    assert abs(c["collected"]["mean"] - mean) < 1e-9, (c, xs)
    assert c["collected"]["min"] == min(xs) and c["collected"]["max"] == max(xs)
    lo, hi = c["collected"]["ci95"]
    assert (lo is None and hi is None) or lo <= mean <= hi
# one comparison (ddsa vs random-walk) per distribution x swarm size
assert len(s["comparisons"]) == 4, len(s["comparisons"])
PY
  pass "summary.json: 8 cells whose means and extremes match runs.csv, 4 comparisons"
else
  fail "summary.json does not match runs.csv"
fi
if grep -q "| swarmathon-prelim | swarmathon | swarmplan | power-law | 4 | 1.5 |" one/summary.md && grep -q "Strategies compared" one/summary.md; then
  pass "summary.md has the cells and the comparisons"
else
  fail "summary.md: $(head -12 one/summary.md)"
fi
for png in collected_over_time collected_by_distribution; do
  if [ "$(head -c 4 "one/$png.png" | tail -c 3)" = "PNG" ]; then
    pass "$png.png is a PNG"
  else
    fail "$png.png missing or not a PNG"
  fi
done
if ls one | grep -q tmp; then fail "a temporary was left in the output: $(ls one)"; else pass "no temporaries left"; fi

# --- profiles and behaviours as axes ------------------------------------------------------
AXES=(--scenarios swarmathon-prelim --strategies random-walk,ddsa --distributions uniform,power-law
  --profiles ideal,swarmathon --behaviours swarmplan,base-code --seeds 1-2 --minutes 1)
if "$BIN" sweep "${AXES[@]}" --jobs 2 --no-plots --out axes >axes.log 2>axes.err &&
  python3 - axes <<'PY'; then
import json, sys
d = sys.argv[1]
s = json.load(open(f"{d}/summary.json"))
rows = [l.rstrip("\n").split(",") for l in open(f"{d}/runs.csv")][1:]
assert len(rows) == 2 * 2 * 2 * 2 * 2, len(rows)
want = {("ideal", "swarmplan"), ("ideal", "base-code"), ("swarmathon", "swarmplan"), ("swarmathon", "base-code")}
assert {(r[1], r[2]) for r in rows} == want, {(r[1], r[2]) for r in rows}
by = {}
for c in s["cells"]:
    by.setdefault((c["strategy"], c["distribution"]), set()).add((c["profile"], c["behaviour"]))
    assert c["collected"]["n"] == 2, c
assert len(by) == 4 and all(v == want for v in by.values()), by
assert len(s["cells"]) == 16, len(s["cells"])
# comparisons stay within a profile and behaviour: one pair per distribution x profile x behaviour
assert len(s["comparisons"]) == 8, len(s["comparisons"])
assert all("profile" in c and "behaviour" in c for c in s["comparisons"])
PY
  pass "--profiles ideal,swarmathon --behaviours swarmplan,base-code: 4 cells per strategy and distribution"
else
  fail "profile and behaviour axes: $(tail -2 axes.err)"
fi
# Resuming with one more profile runs only that profile's runs.
cp -r two grow
if "$BIN" sweep "${GRID[@]}" --profiles swarmathon,ideal --jobs 2 --no-plots --out grow >grow.log 2>grow.err &&
  grep -q "$((2 * RUNS)) runs in the grid, $RUNS run now" grow.log &&
  [ "$(grep -c '^swarmathon-prelim,ideal,swarmplan,' grow/runs.csv)" -eq "$RUNS" ] &&
  diff <(outcomes two) <(outcomes grow | grep -v '^swarmathon-prelim,ideal,') >/dev/null; then
  pass "adding --profiles ideal to a finished sweep runs only the ideal runs, and keeps the others"
else
  fail "growing a sweep by a profile: $(head -2 grow.log) $(tail -2 grow.err)"
fi
# --- interrupted sweeps resume -----------------------------------------------------------
# (a) killed in the middle: kill -9 once a few rows are in, then run the same command again.
"$BIN" sweep "${GRID[@]}" --jobs 2 --out killed >killed.log 2>killed.err &
pid=$!
for _ in $(seq 1 600); do
  [ -f killed/runs.csv ] && [ "$(wc -l <killed/runs.csv)" -ge 4 ] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.05
done
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
before=$(($(wc -l <killed/runs.csv) - 1))
if "$BIN" sweep "${GRID[@]}" --jobs 2 --out killed >killed2.log 2>killed2.err &&
  diff <(outcomes one) <(outcomes killed) >/dev/null; then
  pass "a sweep killed after $before rows resumes to the same rows"
else
  fail "killed sweep: $(tail -2 killed2.err) $(diff <(outcomes one) <(outcomes killed) | head -4)"
fi
# (b) a torn last row: the header, 7 rows and half of the 8th.
mkdir -p torn
head -8 one/runs.csv >torn/runs.csv
sed -n 9p one/runs.csv | head -c 40 >>torn/runs.csv
if "$BIN" sweep "${GRID[@]}" --jobs 2 --out torn >torn.log 2>torn.err &&
  grep -q "$RUNS runs in the grid, 17 run now" torn.log && grep -q "torn" torn.log &&
  diff <(outcomes one) <(outcomes torn) >/dev/null; then
  pass "a torn last row is dropped and run again; 17 runs, same rows, no duplicates"
else
  fail "torn runs.csv: $(cat torn.log torn.err | head -4) $(diff <(outcomes one) <(outcomes torn) | head -4)"
fi
# (c) a finished sweep run again does nothing.
if "$BIN" sweep "${GRID[@]}" --out one >again.log 2>&1 && grep -q " 0 run now" again.log &&
  [ "$(($(wc -l <one/runs.csv) - 1))" -eq "$RUNS" ]; then
  pass "a finished sweep run again runs nothing"
else
  fail "rerun of a finished sweep: $(cat again.log | head -3)"
fi

# --- MPI ----------------------------------------------------------------------------------
if command -v mpirun >/dev/null 2>&1; then
  MPI=(mpirun -n 2 --oversubscribe)
  [ "$(id -u)" -eq 0 ] && MPI+=(--allow-run-as-root)
  if "${MPI[@]}" "$BIN" sweep "${GRID[@]}" --out mpi >mpi.log 2>mpi.err; then
    if grep -q "2 ranks" mpi.log && diff <(outcomes one) <(outcomes mpi) >/dev/null; then
      pass "mpirun -n 2 gives the same rows as a threaded sweep ($(grep -o '([0-9]* ranks x [0-9]* threads\?)' mpi.log))"
    else
      fail "mpirun -n 2: $(head -2 mpi.log) $(diff <(outcomes one) <(outcomes mpi) | head -4)"
    fi
  else
    fail "mpirun -n 2 swarmplan sweep failed: $(tail -3 mpi.err)"
  fi
else
  echo "skip MPI: mpirun is not installed (apt-get install openmpi-bin libopenmpi-dev)"
fi

# --- bad input: exit 2, one line on stderr, nothing written ------------------------------
bad() {
  local what=$1
  shift
  local rc=0
  rm -rf badout
  "$BIN" sweep "$@" --out badout >/dev/null 2>bad.err || rc=$?
  if [ "$rc" -ne 2 ]; then
    fail "$what: exit code $rc, expected 2 ($(head -c 300 bad.err))"
  elif [ "$(wc -l <bad.err)" -ne 1 ]; then
    fail "$what: stderr is not one line: $(cat bad.err)"
  elif [ -e badout ]; then
    fail "$what: the output directory was created"
  else
    pass "$what -> exit 2: $(cat bad.err)"
  fi
}
bad "unknown strategy" --strategies random-walk,nope --seeds 1 --minutes 1
bad "unknown distribution" --distributions uniform,gauss --seeds 1 --minutes 1
bad "unknown scenario" --scenarios nowhere --seeds 1 --minutes 1
bad "descending seed range" --seeds 5-1 --minutes 1
bad "zero rovers" --rovers 0 --seeds 1 --minutes 1
bad "negative minutes" --minutes -1 --seeds 1
bad "unknown parameter" --param no.such=1 --seeds 1 --minutes 1
bad "out-of-range parameter" --param gps.noise_sigma=-1 --seeds 1 --minutes 1
bad "grid axis as --param" --param rovers=5 --seeds 1 --minutes 1
bad "behaviour as --param" --param behaviour=base-code --seeds 1 --minutes 1
bad "unknown profile" --profiles ideal,gazeebo --seeds 1 --minutes 1
bad "unknown behaviour" --behaviours swarmplan,basecode --seeds 1 --minutes 1
bad "empty profile item" --profiles ideal, --seeds 1 --minutes 1
bad "zero jobs is the default, negative is not" --jobs -2 --seeds 1 --minutes 1
echo "not,our,header" >foreign.csv
mkdir -p foreign && cp foreign.csv foreign/runs.csv
rc=0
"$BIN" sweep --seeds 1 --minutes 1 --strategies random-walk --out foreign >/dev/null 2>bad.err || rc=$?
if [ "$rc" -eq 2 ] && [ "$(wc -l <bad.err)" -eq 1 ] && [ "$(cat foreign/runs.csv)" = "not,our,header" ]; then
  pass "a runs.csv of another format -> exit 2, left as it was: $(cat bad.err)"
else
  fail "foreign runs.csv: rc $rc, $(cat bad.err)"
fi

cli_checks_end
