#!/usr/bin/env bash
# End-to-end test of `swarmplan path`: a path around a rock on a GeoJSON field (checked with
# python3: a LineString in local metres that keeps the clearance from every wall and rock edge),
# the same seed gives the same file, the picture, an unreachable goal (exit 3, nothing written),
# and bad input (exit 2, one stderr line, nothing written).
# Usage: path_cli.sh BINARY SCRATCH_DIR
set -u
BIN=${1:?usage: path_cli.sh BINARY SCRATCH_DIR}
SCRATCH=${2:?usage: path_cli.sh BINARY SCRATCH_DIR}
rm -rf "$SCRATCH"
mkdir -p "$SCRATCH"
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

# A 12 m x 10 m field with a 2 m x 4 m rock between (-3, 0) and (3, 0), and a walled pocket:
# a goal at (4, -3.5) enclosed by rocks with 0.3 m gaps (too narrow for 2 x 0.214 m).
cat >"$SCRATCH/field.geojson" <<'GJ'
{"type": "Feature", "properties": {"frame": "local-metres", "zone": {"centre": [0, 4], "side": 1.0}},
 "geometry": {"type": "Polygon", "coordinates": [
   [[-6, -5], [6, -5], [6, 5], [-6, 5], [-6, -5]],
   [[-1, -2], [-1, 2], [1, 2], [1, -2], [-1, -2]],
   [[3, -4.7], [3, -4.3], [5, -4.3], [5, -4.7], [3, -4.7]],
   [[3, -2.7], [3, -2.3], [5, -2.3], [5, -2.7], [3, -2.7]],
   [[3, -4.0], [3, -3.0], [3.4, -3.0], [3.4, -4.0], [3, -4.0]],
   [[4.6, -4.0], [4.6, -3.0], [5, -3.0], [5, -4.0], [4.6, -4.0]]]}}
GJ

check_path() {  # check_path FILE CLEARANCE FROM_X FROM_Y TO_X TO_Y
  python3 - "$@" <<'PY'
import json, math, sys
f, c = sys.argv[1], float(sys.argv[2])
start, goal = (float(sys.argv[3]), float(sys.argv[4])), (float(sys.argv[5]), float(sys.argv[6]))
g = json.load(open(f))
field = json.load(open(sys.argv[1].rsplit("/", 1)[0] + "/field.geojson"))
def fail(what):
    print("path check failed: " + what, file=sys.stderr); sys.exit(1)
if g["type"] != "Feature" or g["geometry"]["type"] != "LineString": fail("not a LineString")
p = g["properties"]
if p["outcome"] != "exact" or p["frame"] != "field ENU metres": fail("properties %s" % p)
pts = g["geometry"]["coordinates"]
if len(pts) < 3: fail("the rock is in the way: expected a bend")
if pts[0] != list(start) or math.dist(pts[-1], goal) > 1e-3: fail("ends %s %s" % (pts[0], pts[-1]))
length = sum(math.dist(pts[i], pts[i + 1]) for i in range(len(pts) - 1))
if abs(length - p["length_m"]) > 1e-9: fail("length")
def pseg(q, a, b):
    dx, dy = b[0] - a[0], b[1] - a[1]
    L = dx * dx + dy * dy
    t = max(0.0, min(1.0, ((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / L)) if L > 0 else 0.0
    return math.hypot(a[0] + t * dx - q[0], a[1] + t * dy - q[1])
def cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
def crosses(a, b, c, d):
    return cross(a, b, c) * cross(a, b, d) < 0 and cross(c, d, a) * cross(c, d, b) < 0
def segseg(a, b, c, d):
    if crosses(a, b, c, d): return 0.0
    return min(pseg(a, c, d), pseg(b, c, d), pseg(c, a, b), pseg(d, a, b))
gap = min(segseg(pts[i], pts[i + 1], r[j], r[j + 1])
          for r in field["geometry"]["coordinates"] for j in range(len(r) - 1)
          for i in range(len(pts) - 1))
if gap < c - 1e-9: fail("gap %.6f < clearance %.6f" % (gap, c))
PY
}

# A path around the rock, with the default clearance (0.214 m) and with 0.5 m.
d="$SCRATCH/around"
mkdir -p "$d"
cp "$SCRATCH/field.geojson" "$d/"
if "$BIN" path --field "$d/field.geojson" --from -3,0 --to 3,0 --out "$d/a.geojson" \
     --picture "$d/a.png" >"$d/stdout" 2>"$d/stderr"; then
  check_path "$d/a.geojson" 0.214 -3 0 3 0 || fail "around: path check"
  grep -q "^path exact" "$d/stdout" || fail "around: no outcome line"
  [ -s "$d/stderr" ] && fail "around: unexpected stderr"
  head -c 8 "$d/a.png" | od -An -c | grep -q "P   N   G" || fail "around: picture is not a PNG"
else
  fail "around: exit $? ($(head -c 300 "$d/stderr"))"
fi
"$BIN" path --field "$d/field.geojson" --from -3,0 --to 3,0 --clearance 0.5 --planner PRMstar \
  --budget 5000 --out "$d/b.geojson" >/dev/null 2>&1 || fail "PRMstar with 0.5 m: exit $?"
[ -s "$d/b.geojson" ] && { check_path "$d/b.geojson" 0.5 -3 0 3 0 || fail "PRMstar: path check"; }

# The same seed gives the same file; the seed is recorded.
"$BIN" path --field "$d/field.geojson" --from -3,0 --to 3,0 --seed 7 --planner RRT \
  --out "$d/s1.geojson" >/dev/null 2>&1 || fail "seed 7: exit $?"
"$BIN" path --field "$d/field.geojson" --from -3,0 --to 3,0 --seed 7 --planner RRT \
  --out "$d/s2.geojson" >/dev/null 2>&1 || fail "seed 7 again: exit $?"
cmp -s "$d/s1.geojson" "$d/s2.geojson" || fail "the same seed gave different files"
grep -q '"seed": 7' "$d/s1.geojson" || fail "seed not recorded"

# No path: exit 3, the outcome on stdout, nothing written.
expect_no_path() {  # expect_no_path NAME WORD ARGS...
  local name=$1 word=$2
  shift 2
  "$BIN" path --field "$d/field.geojson" "$@" --out "$d/$name.geojson" >"$d/$name.out" 2>&1
  local rc=$?
  [ "$rc" -eq 3 ] || fail "$name: exit $rc, expected 3"
  grep -q "^path $word" "$d/$name.out" || fail "$name: outcome '$word' not printed"
  grep -q "^no path" "$d/$name.out" || fail "$name: no explanation"
  [ -e "$d/$name.geojson" ] && fail "$name: a file was written"
}
expect_no_path enclosed approximate --from -3,0 --to 4,-3.5 --budget 3000
expect_no_path in-rock invalid-goal --from -3,0 --to 0,0
expect_no_path start-in-rock invalid-start --from 0,1 --to 3,0
expect_no_path near-wall invalid-goal --from -3,0 --to 5.9,0

# Bad input: exit 2, one line on stderr, nothing written.
expect_bad() {  # expect_bad NAME ARGS...
  local name=$1
  shift
  "$BIN" path "$@" >"$SCRATCH/$name.out" 2>"$SCRATCH/$name.err"
  local rc=$?
  [ "$rc" -eq 2 ] || fail "$name: exit $rc, expected 2"
  [ "$(wc -l <"$SCRATCH/$name.err")" -eq 1 ] || fail "$name: stderr is not one line"
  [ -e "$SCRATCH/$name.geojson" ] && fail "$name: a file was written"
}
F=(--field "$d/field.geojson")
expect_bad from "${F[@]}" --from 1 --to 3,0 --out "$SCRATCH/from.geojson"
expect_bad to "${F[@]}" --from -3,0 --to 3,x --out "$SCRATCH/to.geojson"
expect_bad nan "${F[@]}" --from nan,0 --to 3,0 --out "$SCRATCH/nan.geojson"
expect_bad planner "${F[@]}" --from -3,0 --to 3,0 --planner AStar --out "$SCRATCH/planner.geojson"
expect_bad clearance "${F[@]}" --from -3,0 --to 3,0 --clearance -1 --out "$SCRATCH/clearance.geojson"
expect_bad budget "${F[@]}" --from -3,0 --to 3,0 --budget 0 --out "$SCRATCH/budget.geojson"
expect_bad seed "${F[@]}" --from -3,0 --to 3,0 --seed -1 --out "$SCRATCH/seed.geojson"
expect_bad nofield --field nowhere.geojson --from -3,0 --to 3,0 --out "$SCRATCH/nofield.geojson"
expect_bad picture "${F[@]}" --from -3,0 --to 3,0 --picture "$SCRATCH/p.gif" --out "$SCRATCH/picture.geojson"
expect_bad folder "${F[@]}" --from -3,0 --to 3,0 --out "$SCRATCH/no/such/folder.geojson"
"$BIN" path --help | grep -q -- "--planner" || fail "--help does not list --planner"
"$BIN" path --help | grep -q "RRTConnect" || fail "--help does not list the planners"

if [ "$failures" -gt 0 ]; then
  echo "path_cli.sh: $failures check(s) failed" >&2
  exit 1
fi
echo "path_cli.sh: all checks passed"
