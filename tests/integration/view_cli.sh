#!/usr/bin/env bash
# End-to-end test of `swarmplan sim --replay` and `swarmplan view` (the pages themselves are
# tested in a browser by tests/browser/view_pages.mjs).
# Usage: view_cli.sh SWARMPLAN_BINARY SCRATCH_DIR
# Checks: --help of view; sim --replay writes replay.bin and replay.html and leaves trace.csv
# and summary.json (wall_seconds aside) as a run without it has them; view --run makes the
# same page again from the folder; a page holds no address outside itself; the pages of a
# 30-minute 3-rover round stay under 3 MB; bad input (a folder that is not a run, a trace cut
# in a line or at a frame, a corrupt replay.bin, a plan that does not parse, two sources)
# exits 2 with one line on stderr and writes nothing.
set -uo pipefail

# shellcheck source=cli_checks.bash
source "$(dirname "$0")/cli_checks.bash"
cli_checks_begin "$@"

if out=$("$BIN" view --help 2>&1) && echo "$out" | grep -q -- "--run" && echo "$out" | grep -q -- "--plan" &&
  echo "$out" | grep -q -- "--sweep"; then
  pass "help: swarmplan view --help"
else
  fail "help: swarmplan view --help"
fi
"$BIN" sim --help | grep -q -- "--replay" && pass "help: sim --replay" || fail "help: sim has no --replay"

# --- the same round with and without --replay ----------------------------------------------
"$BIN" sim --minutes 3 --seed 4 --out plain >/dev/null 2>sim.err || fail "sim: $(cat sim.err)"
"$BIN" sim --minutes 3 --seed 4 --replay --out replay >/dev/null 2>sim.err || fail "sim --replay: $(cat sim.err)"
for f in replay.bin replay.html; do
  [ -s "replay/$f" ] && pass "replay/$f written" || fail "replay/$f missing"
  [ ! -e "plain/$f" ] && pass "plain/$f not written without --replay" || fail "plain/$f written without --replay"
done
cmp -s plain/trace.csv replay/trace.csv && pass "trace.csv the same with --replay" || fail "trace.csv differs with --replay"
strip_wall() { grep -v '"wall_seconds"' "$1"; }
if [ "$(strip_wall plain/summary.json)" = "$(strip_wall replay/summary.json)" ]; then
  pass "summary.json the same with --replay (wall_seconds aside)"
else
  fail "summary.json differs with --replay"
fi
cmp -s plain/map.bt replay/map.bt && pass "map.bt the same with --replay" || fail "map.bt differs"

"$BIN" view --run replay --out again.html >/dev/null 2>view.err || fail "view --run: $(cat view.err)"
cmp -s again.html replay/replay.html && pass "view --run makes sim's page again" || fail "view --run page differs from sim's"
"$BIN" view --run plain --out plain.html >/dev/null 2>view.err && [ -s plain.html ] &&
  pass "view --run on a run without replay.bin" || fail "view --run without replay.bin: $(cat view.err)"
if grep -Eo '(src|href)="[^"#]+"' replay/replay.html | grep -q .; then
  fail "replay.html refers to another file: $(grep -Eo '(src|href)="[^"#]+"' replay/replay.html | head -3)"
else
  pass "replay.html loads nothing by address"
fi
grep -q "default-src 'none'" replay/replay.html && pass "replay.html forbids every request (CSP)" ||
  fail "replay.html has no Content-Security-Policy"

# --- the size budget: a 30-minute 3-rover round under 3 MB ----------------------------------
"$BIN" sim --minutes 30 --rovers 3 --seed 1 --replay --out long >/dev/null 2>sim.err || fail "sim 30 min: $(cat sim.err)"
size=$(stat -c %s long/replay.html)
[ "$size" -lt 3000000 ] && pass "30-minute 3-rover page: $size bytes < 3 MB" || fail "30-minute page: $size bytes"

# --- bad input: exit 2, one line, nothing written -------------------------------------------
expect_error() {  # NAME OUTFILE ARGS...
  local name=$1 outfile=$2
  shift 2
  "$BIN" "$@" >bad.out 2>bad.err
  local rc=$?
  if [ "$rc" -eq 2 ] && [ "$(wc -l <bad.err)" -eq 1 ] && grep -q '^swarmplan: error: ' bad.err &&
    [ ! -e "$outfile" ]; then
    pass "$name: exit 2, '$(cat bad.err)'"
  else
    fail "$name: exit $rc, stderr '$(cat bad.err)', $outfile $([ -e "$outfile" ] && echo written || echo absent)"
  fi
}
mkdir -p empty
expect_error "view --run on a folder that is not a run" empty/replay.html view --run empty
expect_error "view --run on a missing folder" x.html view --run nowhere --out x.html
cp -r replay cut
head -c $(($(stat -c %s replay/trace.csv) - 7)) replay/trace.csv >cut/trace.csv
rm cut/replay.html
expect_error "view --run on a trace cut in a line" cut/replay.html view --run cut
head -n -6 replay/trace.csv >cut/trace.csv
expect_error "view --run on a trace cut at a frame" cut/replay.html view --run cut
cp replay/trace.csv cut/trace.csv
head -c 100 replay/replay.bin >cut/replay.bin
expect_error "view --run with a corrupt replay.bin" cut/replay.html view --run cut
echo '{"format": "swarmplan-plan", "version": 1, "field": ' >broken.json
expect_error "view --plan on a plan that does not parse" broken.html view --plan broken.json --out broken.html
expect_error "view with two sources" two.html view --run replay --plan broken.json --out two.html
expect_error "view --sweep on a folder that is not a sweep" empty/sweep.html view --sweep empty
# An existing file keeps its contents when view fails.
echo keep >kept.html
"$BIN" view --plan broken.json --out kept.html >/dev/null 2>&1
[ "$(cat kept.html)" = keep ] && pass "a failed view leaves an existing --out as it was" || fail "kept.html changed"

cli_checks_end
