#!/usr/bin/env bash
# End-to-end test of `swarmplan layout` and `swarmplan sim --layout` (and `layout:` in scenario
# files, also through `swarmplan sweep`), on small world files written here in the structure of
# the competition's Gazebo worlds.
# Usage: layout_cli.sh SWARMPLAN_BINARY SCRATCH_DIR
# Checks: what `layout` prints (counts, piles by single linkage, the one warning line for
# unknown models), its CSV rows and picture; a round run from a layout starts from its cubes,
# collects, and accounts for every cube, and summary.json names the file; every bad layout
# exits 2 with one line on stderr and writes nothing.
set -uo pipefail

# shellcheck source=cli_checks.bash
source "$(dirname "$0")/cli_checks.bash"
cli_checks_begin "$@"

# A pile of 2 x 2 cubes 0.1 m apart, a pair 0.15 m apart (one pile at 0.16 m), four singles
# (two of them included, one moved by the <state> block), two rocks, an unknown model.
cat >round.world <<'XML'
<?xml version="1.0" ?>
<sdf version="1.6">
  <world name="default">
    <include><uri>model://sun</uri></include>
    <model name="ground_plane"><static>true</static></model>
    <model name="at0"><pose frame="">2.0 2.0 0.025 0 0 0</pose></model>
    <model name="at1"><pose frame="">2.1 2.0 0.025 0 0 0</pose></model>
    <model name="at2"><pose frame="">2.0 2.1 0.025 0 0 0</pose></model>
    <model name="at3"><pose frame="">2.1 2.1 0.025 0 0 0</pose></model>
    <model name="at4"><pose frame="">-2.0 1.5 0.025 0 0 0</pose></model>
    <model name="at5"><pose frame="">-2.0 1.65 0.025 0 0 0</pose></model>
    <model name="at6"><pose frame="">3.0 -2.0 0.025 0 0 0</pose></model>
    <model name="at7"><pose frame="">9.0 9.0 0.025 0 0 0</pose></model>
    <include><uri>model://at0</uri><name>at8</name><pose>-3.0 -3.0 0.025 0 0 0</pose></include>
    <include><uri>model://at0</uri><name>at9</name><pose>0.0 3.0 0.025 0 0 0</pose></include>
    <model name="rock_barrier"><pose frame="">4.0 0.0 0 0 0 0</pose></model>
    <include><uri>model://rock_barrier</uri><name>rock_barrier_0</name>
      <pose>-4.0 -1.0 0 0 0 1.2</pose></include>
    <model name="camera_stand"><pose frame="">0 6 0 0 0 0</pose></model>
    <state world_name="default">
      <model name="at7"><pose frame="">1.0 -3.0 0.025 0 0 0</pose></model>
    </state>
  </world>
</sdf>
XML

# --- help ---------------------------------------------------------------------------------
if out=$("$BIN" layout --help 2>&1) && echo "$out" | grep -q "Usage" &&
  echo "$out" | grep -q -- "--link"; then
  pass "help: swarmplan layout --help"
else
  fail "help: swarmplan layout --help did not print its usage"
fi
if "$BIN" --help 2>&1 | grep -q '^ *layout'; then
  pass "swarmplan --help lists layout"
else
  fail "swarmplan --help does not list layout"
fi

# --- layout: what it read, rows, picture ----------------------------------------------------
if "$BIN" layout round.world --out objects.csv --picture layout.png >layout.out 2>layout.err; then
  pass "layout exits 0"
else
  fail "layout failed: $(cat layout.err)"
fi
if grep -q "10 cubes, 2 rocks" layout.out &&
  grep -q "6 piles: 1 of 4, 1 of 2, 4 of 1" layout.out; then
  pass "layout prints the counts and the piles: $(tr '\n' ' ' <layout.out)"
else
  fail "layout output: $(cat layout.out)"
fi
if [ "$(wc -l <layout.err)" -eq 1 ] &&
  grep -q "^swarmplan: warning: .*1 model not recognised.*camera_stand" layout.err; then
  pass "one warning line for the unknown model: $(cat layout.err)"
else
  fail "warning for the unknown model: $(cat layout.err)"
fi
if python3 - objects.csv <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
assert rows[0] == ["kind", "x", "y", "yaw"], rows[0]
kinds = [r[0] for r in rows[1:]]
assert kinds.count("cube") == 10 and kinds.count("rock") == 2, kinds
xy = {(float(r[1]), float(r[2])) for r in rows[1:] if r[0] == "cube"}
assert (1.0, -3.0) in xy and (9.0, 9.0) not in xy, "the <state> pose must win"
rock0 = [r for r in rows[1:] if r[0] == "rock"][1]
assert abs(float(rock0[3]) - 1.2) < 1e-12, rock0
PY
then
  pass "objects.csv: kind,x,y,yaw rows, the state's pose"
else
  fail "objects.csv is wrong"
fi
if [ "$(head -c 8 layout.png | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]; then
  pass "layout.png is a PNG"
else
  fail "layout.png is not a PNG"
fi
# The CSV reads back to the same layout; the link distance is an option.
if out=$("$BIN" layout objects.csv --link 0.2 2>&1) && echo "$out" | grep -q "10 cubes, 2 rocks" &&
  echo "$out" | grep -q "at 0.2 m): 6 piles"; then
  pass "objects.csv reads back (10 cubes, 2 rocks)"
else
  fail "objects.csv did not read back: $out"
fi
if out=$("$BIN" layout objects.csv --link 0.12 2>&1) &&
  echo "$out" | grep -q "7 piles: 1 of 4, 6 of 1"; then
  pass "--link 0.12 splits the 0.15 m pair"
else
  fail "--link 0.12: $out"
fi
printf 'kind,x,y\ncube,1,1\n' >one.csv
if out=$("$BIN" layout one.csv 2>&1) && echo "$out" | grep -q "one.csv: 1 cube, 0 rocks$" &&
  echo "$out" | grep -q "m): 1 pile: 1 of 1$"; then
  pass "one cube is counted in the singular: $(echo "$out" | head -2 | tr '\n' ' ')"
else
  fail "one cube: $out"
fi
if out=$("$BIN" layout round.world --scenario swarmathon-prelim 2>/dev/null) &&
  echo "$out" | grep -q "every cube inside"; then
  pass "layout --scenario checks the layout on the field"
else
  fail "layout --scenario: $out"
fi

# --- sim --layout and layout: in a scenario ---------------------------------------------------
if "$BIN" sim --layout round.world --minutes 3 --rovers 3 --strategy oracle --seed 2 --out run \
  >run.log 2>run.err; then
  pass "sim --layout exits 0"
else
  fail "sim --layout failed: $(cat run.err)"
fi
if python3 - run/summary.json <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert s["distribution"] == "layout", s["distribution"]
assert s["layout"]["file"].endswith("round.world"), s["layout"]
assert s["layout"]["cubes"] == 10 and s["layout"]["rocks"] == 2, s["layout"]
assert s["layout"]["unrecognised"] == ["camera_stand"], s["layout"]
assert s["cubes_total"] == 10, s["cubes_total"]
assert s["collected"] >= 1, f"the oracle collected {s['collected']} of 10 in 3 min"
PY
then
  pass "summary.json: the layout's 10 cubes, the file named, cubes collected"
else
  fail "summary.json of sim --layout"
fi
if grep -q "warning: .*camera_stand" run.err; then
  pass "sim --layout warns of the unknown model"
else
  fail "sim --layout: no warning ($(cat run.err))"
fi

printf 'layout: round.world\nminutes: 2\n' >round.yaml
if "$BIN" sim --scenario round.yaml --strategy oracle --out run2 >/dev/null 2>&1 &&
  python3 -c "import json; s=json.load(open('run2/summary.json')); assert s['cubes_total']==10 and s['distribution']=='layout'"; then
  pass "layout: in a scenario file"
else
  fail "layout: in a scenario file"
fi
# A sweep runs a layout's scenario once, whatever the distributions, beside a preset's.
if "$BIN" sweep --scenarios round.yaml,swarmathon-prelim --strategies random-walk \
  --distributions uniform,clustered --seeds 1 --minutes 1 --out sweep --no-plots >sweep.log 2>&1 &&
  python3 - sweep/runs.csv <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
layout = [r for r in rows if r["scenario"] == "round.yaml"]
assert len(layout) == 1 and layout[0]["distribution"] == "layout", layout
assert int(layout[0]["cubes_total"]) == 10, layout
assert len(rows) == 3, len(rows)
PY
then
  pass "sweep: the layout's scenario runs once (distribution layout)"
else
  fail "sweep with a layout scenario: $(tail -3 sweep.log)"
fi

# --- bad layouts: exit 2, one line, nothing written ------------------------------------------
sed 's/<\/world>//' round.world >malformed.world
sed 's/1.0 -3.0 0.025/9.0 9.0 0.025/' round.world >outside.world
sed 's/1.0 -3.0 0.025/0.2 -0.3 0.025/' round.world >inzone.world
sed 's/-3.0 -3.0 0.025/4.1 0.2 0.025/' round.world >inrock.world
sed 's/0.0 3.0 0.025/2.0 2.0 0.025/' round.world >twice.world
printf 'kind,x,y\nball,1,2\n' >badkind.csv
printf 'layout: outside.world\n' >outside.yaml

check_layout_bad() {
  local what=$1
  shift
  rm -f bad.csv bad.png
  local rc=0
  "$BIN" layout "$@" --out bad.csv --picture bad.png >bad.out 2>bad.err || rc=$?
  if [ "$rc" -ne 2 ]; then
    fail "layout $what: exit code $rc, expected 2 ($(head -c 300 bad.err))"
  elif [ "$(wc -l <bad.err)" -ne 1 ] || ! grep -q '^swarmplan: error: ' bad.err; then
    fail "layout $what: stderr is not one error line: $(head -c 300 bad.err)"
  elif [ -e bad.csv ] || [ -e bad.png ] || ls bad.csv.tmp-* bad.png.tmp-* >/dev/null 2>&1; then
    fail "layout $what: output left behind"
  else
    pass "layout $what -> exit 2: $(cat bad.err)"
  fi
}
check_layout_bad "malformed XML" malformed.world
check_layout_bad "a cube outside the field" outside.world --scenario swarmathon-prelim
check_layout_bad "a cube inside a rock" inrock.world
check_layout_bad "two cubes on one spot" twice.world
check_layout_bad "an unknown kind" badkind.csv
check_layout_bad "a missing file" nowhere.world
check_layout_bad "another extension" round.yaml

check_sim_bad() {
  local what=$1
  shift
  rm -rf bad-run
  local rc=0
  "$BIN" sim --minutes 1 "$@" --out bad-run >bad.out 2>bad.err || rc=$?
  if [ "$rc" -eq 2 ] && [ "$(wc -l <bad.err)" -eq 1 ] && grep -q '^swarmplan: error: ' bad.err &&
    [ ! -e bad-run ]; then
    pass "sim $what -> exit 2: $(cat bad.err)"
  else
    fail "sim $what: exit $rc, $(head -c 300 bad.err)"
  fi
}
check_sim_bad "--layout malformed XML" --layout malformed.world
check_sim_bad "--layout a cube outside the field" --layout outside.world
check_sim_bad "--layout a cube inside a rock" --layout inrock.world
check_sim_bad "--layout a cube inside the zone" --layout inzone.world
check_sim_bad "--layout two cubes on one spot" --layout twice.world
check_sim_bad "--layout with --distribution" --layout round.world --distribution uniform
check_sim_bad "layout: a cube outside the field" --scenario outside.yaml

cli_checks_end
