#!/usr/bin/env bash
# End-to-end test of `swarmplan sim`, `strategies` and `scenarios`.
# Usage: sim_cli.sh SWARMPLAN_BINARY SCRATCH_DIR
# Checks: summary.json's keys and their consistency, trace.csv's header and shape, run.png's
# signature; every kind of bad input exits 2 with one line on stderr and leaves no output
# directory (and an existing one untouched); the same seed gives a byte-identical trace.
set -uo pipefail

# shellcheck source=cli_checks.bash
source "$(dirname "$0")/cli_checks.bash"
cli_checks_begin "$@"

# A short round keeps the test quick; the options below are what every run shares.
SHORT=(--minutes 2 --rovers 3 --distribution power-law --noise swarmathon)

# --- help on every command -------------------------------------------------------------
for cmd in "" sim strategies scenarios partition; do
  if [ "$cmd" = partition ] && ! "$BIN" --help 2>/dev/null | grep -q '^ *partition'; then
    continue  # the partition command is someone else's and may not be registered yet
  fi
  # shellcheck disable=SC2086
  if out=$("$BIN" $cmd --help 2>&1) && echo "$out" | grep -q "Usage"; then
    pass "help: swarmplan $cmd --help"
  else
    fail "help: swarmplan $cmd --help did not print a usage"
  fi
done

# --- listings ---------------------------------------------------------------------------
if out=$("$BIN" strategies) && echo "$out" | grep -q "random-walk" &&
  echo "$out" | grep -q "strategy.step_length"; then
  pass "strategies lists random-walk and its parameters"
else
  fail "strategies: missing random-walk or strategy.step_length"
fi
out=$("$BIN" scenarios 2>scenarios.err)
status=$?
if [ "$status" -eq 0 ] && grep -q "swarmathon-prelim" <<<"$out" &&
  grep -q "swarmathon-final" <<<"$out" && grep -q "swarmathon-prelim-rocks" <<<"$out"; then
  pass "scenarios lists the three presets"
else
  # Once seen failing under a full parallel ctest and never again: say what it printed.
  fail "scenarios: a preset is missing (exit $status, $(wc -l <<<"$out") lines," \
    "stderr: $(head -c 200 scenarios.err))"
fi
if out=$("$BIN" scenarios --parameters) && echo "$out" | grep -q "gps.noise_sigma"; then
  pass "scenarios --parameters lists parameter names"
else
  fail "scenarios --parameters: gps.noise_sigma missing"
fi

# --- a short run with a picture ---------------------------------------------------------
if "$BIN" sim "${SHORT[@]}" --seed 7 --out run1 --picture \
  --param strategy.step_length=0.6 --param gps.noise_sigma=0.3 >run1.log 2>&1; then
  pass "sim run exits 0"
else
  fail "sim run failed: $(cat run1.log)"
fi

if python3 - run1/summary.json <<'EOF'
import json, math, sys
s = json.load(open(sys.argv[1]))
keys = ["scenario", "strategy", "distribution", "noise", "rovers", "seed", "minutes",
        "sim_seconds", "wall_seconds", "cubes_total", "collected", "collected_over_time",
        "rovers_stats", "contacts", "parameters", "version"]
missing = [k for k in keys if k not in s]
assert not missing, f"missing keys {missing}"
assert s["rovers"] == 3 and s["seed"] == 7 and s["minutes"] == 2, "CLI values not applied"
assert s["strategy"] == "random-walk" and s["distribution"] == "power-law"
assert s["noise"] == "swarmathon"
assert abs(s["sim_seconds"] - 120.0) <= 0.2, f"sim_seconds {s['sim_seconds']} for 2 minutes"
assert s["wall_seconds"] >= 0
assert 0 <= s["collected"] <= s["cubes_total"], "collected outside [0, total]"
assert s["cubes_total"] == 256, f"power-law places 256 cubes, got {s['cubes_total']}"
cot = s["collected_over_time"]
assert isinstance(cot, list) and cot, "collected_over_time is empty"
for pair in cot:
    assert len(pair) == 2 and 0 <= pair[1] <= s["cubes_total"], f"bad sample {pair}"
times = [p[0] for p in cot]
assert times == sorted(times) and times[-1] <= s["sim_seconds"] + 1e-6, "times out of order"
stats = s["rovers_stats"]
assert len(stats) == 3, "one rovers_stats entry per rover"
assert sorted(r["id"] for r in stats) == [0, 1, 2]
for r in stats:
    for k in ["id", "distance_m", "pickups", "failed_grabs", "dropoffs", "final_state"]:
        assert k in r, f"rovers_stats lacks {k}"
    # 0.46 m/s is the rover's speed ceiling (body.max_speed).
    assert 0 <= r["distance_m"] <= s["parameters"]["body.max_speed"] * s["sim_seconds"] + 1e-6
    assert r["pickups"] >= 0 and r["failed_grabs"] >= 0 and r["dropoffs"] >= 0
assert sum(r["dropoffs"] for r in stats) >= 0
assert set(s["contacts"]) == {"wall", "rover", "rock", "rock_while_carrying"}
p = s["parameters"]
assert math.isclose(p["strategy.step_length"], 0.6), "--param strategy.* not applied"
assert math.isclose(p["gps.noise_sigma"], 0.3), "--param not applied"
assert p["rovers"] == 3
EOF
then
  pass "summary.json has every key, consistent values and the --param values"
else
  fail "summary.json check"
fi

header=$(head -n 1 run1/trace.csv 2>/dev/null)
if python3 - run1/trace.csv <<'EOF'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
assert len(rows) > 1, "trace has no data rows"
header = rows[0]
assert len(header) >= 3, f"header too short: {header}"
assert any("rover" in h.lower() for h in header), f"no rover column: {header}"
assert all(h.strip() for h in header), "empty column name"
bad = [i for i, r in enumerate(rows) if len(r) != len(header)]
assert not bad, f"rows {bad[:5]} have a different number of fields than the header"
EOF
then
  pass "trace.csv header ($header) and rectangular rows"
else
  fail "trace.csv check (header: $header)"
fi

if [ "$(head -c 8 run1/run.png 2>/dev/null | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]; then
  pass "run.png has the PNG signature"
else
  fail "run.png missing or not a PNG"
fi
if ls -d run1.tmp-* run1.old-* >/dev/null 2>&1; then
  fail "a temporary directory was left beside run1"
else
  pass "no temporaries left after a successful run"
fi

# --- determinism: same seed, same trace; another seed, another trace -------------------
"$BIN" sim "${SHORT[@]}" --seed 7 --out run2 --param strategy.step_length=0.6 \
  --param gps.noise_sigma=0.3 >/dev/null 2>&1
if cmp -s run1/trace.csv run2/trace.csv; then
  pass "same seed gives a byte-identical trace.csv"
else
  fail "same seed gave different traces"
fi
if python3 - run1/summary.json run2/summary.json <<'EOF'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
a.pop("wall_seconds"); b.pop("wall_seconds")
assert a == b, "summaries differ beyond wall_seconds"
EOF
then
  pass "same seed gives the same summary (apart from wall_seconds)"
else
  fail "same seed gave different summaries"
fi
"$BIN" sim "${SHORT[@]}" --seed 8 --out run3 --param strategy.step_length=0.6 \
  --param gps.noise_sigma=0.3 >/dev/null 2>&1
if [ -f run3/trace.csv ] && ! cmp -s run1/trace.csv run3/trace.csv; then
  pass "another seed gives another trace"
else
  fail "seeds 7 and 8 gave the same trace (or run3 failed)"
fi

# --- threads: a crowd with --threads 2 writes what one thread writes ---------------------
CROWD=(--scenario swarmathon-final --rovers 200 --minutes 0.5 --param arena.side=40
  --distribution uniform --seed 4)
"$BIN" sim "${CROWD[@]}" --out crowd1 >/dev/null 2>&1
"$BIN" sim "${CROWD[@]}" --threads 2 --out crowd2 >/dev/null 2>crowd2.err
same=1
for f in trace.csv map.bt coverage.json; do
  cmp -s "crowd1/$f" "crowd2/$f" || same=0
done
if [ "$same" = 1 ] && python3 - crowd1/summary.json crowd2/summary.json <<'EOF'
import json, os, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
assert a["threads"] == 1, a["threads"]
# Two threads, or the CPUs this process may use if fewer.
assert b["threads"] == min(2, len(os.sched_getaffinity(0))), b["threads"]
for s in (a, b):
    s.pop("wall_seconds"); s.pop("threads")
assert a == b, "summaries differ beyond wall_seconds and threads"
EOF
then
  pass "--threads 2 writes the same trace, map, coverage and summary as one thread"
else
  fail "--threads 2 changed the outputs ($(cat crowd2.err))"
fi
"$BIN" sim "${SHORT[@]}" --threads 200 --out capped >/dev/null 2>capped.err
cpus=$(python3 -c 'import os; print(len(os.sched_getaffinity(0)))')
if [ "$cpus" -ge 200 ]; then
  pass "--threads 200: this machine has 200 CPUs or more, nothing to cap"
elif [ -f capped/summary.json ] && grep -q 'warning: --threads 200' capped.err &&
  [ "$(wc -l <capped.err)" -eq 1 ]; then
  pass "--threads above the CPUs runs with the CPUs and says so in one line"
else
  fail "--threads 200: $(cat capped.err)"
fi

# --- an existing DIR is replaced on success ---------------------------------------------
mkdir -p replaced && echo old >replaced/marker
if "$BIN" sim "${SHORT[@]}" --seed 1 --out replaced >/dev/null 2>&1 &&
  [ ! -e replaced/marker ] && [ -f replaced/summary.json ]; then
  pass "an existing DIR is replaced on success"
else
  fail "existing DIR not replaced on success"
fi

# --- bad input: exit 2, one line on stderr, nothing written -----------------------------
printf 'preset: swarmathon-prelim\nrovers: [1, 2\n' >malformed.yaml
printf 'preset: no-such-preset\n' >badpreset.yaml
printf 'preset: swarmathon-prelim\nparams:\n  no_such.param: 1\n' >badkey.yaml
mkdir -p keep && echo precious >keep/marker

check_bad() {
  local what=$1
  shift
  local dir=bad-out
  rm -rf "$dir"
  local rc=0
  "$BIN" "$@" --out "$dir/nested" >bad.out 2>bad.err || rc=$?
  local lines
  lines=$(wc -l <bad.err)
  if [ "$rc" -ne 2 ]; then
    fail "$what: exit code $rc, expected 2 ($(head -c 300 bad.err))"
  elif [ "$lines" -ne 1 ] || ! grep -q '^swarmplan: error: ' bad.err; then
    fail "$what: stderr is not one 'swarmplan: error:' line: $(head -c 300 bad.err)"
  elif [ -e "$dir" ] || ls -d "$dir".tmp-* >/dev/null 2>&1; then
    fail "$what: output left behind"
  else
    pass "$what -> exit 2: $(cat bad.err)"
  fi
  # The same input must leave an existing directory exactly as it was.
  rc=0
  "$BIN" "$@" --out keep >/dev/null 2>&1 || rc=$?
  if [ "$rc" -ne 2 ] || [ "$(ls keep)" != "marker" ] || [ "$(cat keep/marker)" != precious ] ||
    ls -d keep.tmp-* >/dev/null 2>&1; then
    fail "$what: an existing --out directory was changed"
  fi
}

check_bad "unknown strategy" sim "${SHORT[@]}" --strategy no-such-strategy
check_bad "unknown distribution" sim --minutes 2 --distribution gaussian
check_bad "unknown noise profile" sim --minutes 2 --noise loud
check_bad "unknown scenario preset" sim "${SHORT[@]}" --scenario no-such-preset
check_bad "rovers < 1" sim --minutes 2 --rovers 0
check_bad "negative rovers" sim --minutes 2 --rovers -3
check_bad "minutes = 0" sim --rovers 3 --minutes 0
check_bad "negative minutes" sim --rovers 3 --minutes -1
check_bad "minutes beyond the parameter's range" sim --rovers 3 --minutes 1e300
check_bad "rovers beyond the parameter's range" sim --minutes 2 --rovers 200000
check_bad "negative seed" sim "${SHORT[@]}" --seed -1
check_bad "non-numeric seed" sim "${SHORT[@]}" --seed abc
check_bad "unknown --param" sim "${SHORT[@]}" --param no_such.param=1
check_bad "unknown strategy --param" sim "${SHORT[@]}" --param strategy.no_such=1
check_bad "--param without =" sim "${SHORT[@]}" --param gps.noise_sigma
check_bad "--param not a number" sim "${SHORT[@]}" --param gps.noise_sigma=abc
check_bad "--param out of range" sim "${SHORT[@]}" --param rovers=0
check_bad "unreadable scenario file" sim "${SHORT[@]}" --scenario does/not/exist.yaml
check_bad "malformed scenario file" sim "${SHORT[@]}" --scenario malformed.yaml
check_bad "scenario file with unknown preset" sim "${SHORT[@]}" --scenario badpreset.yaml
check_bad "scenario file with unknown key" sim "${SHORT[@]}" --scenario badkey.yaml
check_bad "unknown option" sim "${SHORT[@]}" --no-such-option 1
check_bad "--fail of a rover that does not exist" sim "${SHORT[@]}" --fail 9@10
check_bad "--fail without a time" sim "${SHORT[@]}" --fail 1
check_bad "--threads 0" sim "${SHORT[@]}" --threads 0
check_bad "--threads over 256" sim "${SHORT[@]}" --threads 999
check_bad "unknown partition method" sim "${SHORT[@]}" --strategy partitioned --param strategy.method=wedges

# --out naming a file is bad input too, and the file stays as it was.
echo data >afile
rc=0
"$BIN" sim "${SHORT[@]}" --out afile >/dev/null 2>bad.err || rc=$?
if [ "$rc" -eq 2 ] && [ "$(wc -l <bad.err)" -eq 1 ] && [ "$(cat afile)" = data ]; then
  pass "--out naming a file -> exit 2: $(cat bad.err)"
else
  fail "--out naming a file: rc $rc, $(cat bad.err)"
fi

# A rover stopped with --fail: its rows read "stopped" from that time, summary.json lists it.
rm -rf failed
if "$BIN" sim "${SHORT[@]}" --strategy partitioned --fail 1@30 --out failed >/dev/null 2>&1 &&
  grep -q '^30.000,1,.*,stopped,' failed/trace.csv && ! grep -q '^29.000,1,.*,stopped,' failed/trace.csv &&
  grep -q '"rover": 1' failed/summary.json; then
  pass "--fail 1@30 stops rover 1 at 30 s (trace.csv, summary.json)"
else
  fail "--fail 1@30: no stopped rows from 30 s or no failures in summary.json"
fi

cli_checks_end
