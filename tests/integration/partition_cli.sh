#!/usr/bin/env bash
# End-to-end test of `swarmplan partition`: a plan per method on the preliminary arena, on a
# field with rocks and on examples/ fields with holes; the JSON, GeoJSON and picture are
# checked with python3; every kind of bad input must give exit 2, one stderr line, no file.
# Usage: partition_cli.sh BINARY SCRATCH_DIR
set -u
BIN=${1:?usage: partition_cli.sh BINARY SCRATCH_DIR}
SCRATCH=${2:?usage: partition_cli.sh BINARY SCRATCH_DIR}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$SCRATCH"
mkdir -p "$SCRATCH"
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

# check_plan DIR EXPECTED_ROVERS EXPECTED_AREA(or -) : validates plan.json, plan.geojson, picture.
check_plan() {
  python3 - "$1" "$2" "$3" <<'PY'
import json, math, sys
d, rovers, area = sys.argv[1], int(sys.argv[2]), sys.argv[3]
p = json.load(open(d + "/plan.json"))
def ok(cond, what):
    if not cond:
        print("plan check failed: " + what, file=sys.stderr); sys.exit(1)
ok(p["format"] == "swarmplan-plan" and p["version"] == 1, "format/version")
ok(p["frame"].startswith("field ENU metres"), "frame")
ok(p["rovers"] == rovers, "rovers %s != %d" % (p["rovers"], rovers))
ok(len(p["parts"]) == rovers and len(p["routes"]) == rovers, "one part and route per rover")
for k in ("disjoint", "union_relative_error", "area_imbalance_percent", "work_imbalance_percent",
          "all_connected", "all_convex"):
    ok(k in p["certificate"], "certificate." + k)
for k in ("pattern", "swath_m", "inset_m", "heading_rad"):
    ok(k in p["coverage"], "coverage." + k)
ok(p["certificate"]["disjoint"] is True, "disjoint")
ok(p["certificate"]["union_relative_error"] < 1e-6, "union error")
total = sum(part["area_m2"] for part in p["parts"])
if area != "-":
    ok(abs(total - float(area)) < 1e-6 * float(area), "areas sum %.9f != %s" % (total, area))
xs = [v[0] for v in p["field"]["outer"]]; ys = [v[1] for v in p["field"]["outer"]]
owner = {}
for i, part in enumerate(p["parts"]):
    ok(part["index"] == i, "part index")
    ok(0 <= part["rover"] < rovers and part["rover"] not in owner, "part rover")
    owner[part["rover"]] = i
    ok(len(part["pieces"]) >= 1 and part["path"]["covered_fraction"] > 0.5, "pieces/coverage")
    # A lawnmower covers at least 99 % of what its swath can reach, and says what is left.
    pc = part["path"]
    if p["coverage"]["pattern"] == "lawnmower":
        ok(pc["covered_fraction"] >= 0.99 * pc["reachable_fraction"] - 1e-12,
           "part %d covered %.4f of reachable %.4f (%s)" % (i, pc["covered_fraction"],
                                                            pc["reachable_fraction"], pc["left"]))
    ok(pc["reachable_fraction"] <= 1.0 and (pc["left"] != "") ==
       (pc["covered_fraction"] < pc["reachable_fraction"] - 1e-3 or pc["reachable_fraction"] < 0.999),
       "part %d: left %r for covered %.4f, reachable %.4f" % (i, pc["left"], pc["covered_fraction"],
                                                              pc["reachable_fraction"]))
for k, r in enumerate(p["routes"]):
    ok(r["rover"] == k and owner[k] == r["part"], "route %d" % k)
    ok(len(r["waypoints"]) >= 2, "route %d has waypoints" % k)
    for x, y in r["waypoints"]:
        ok(min(xs) - 1e-6 <= x <= max(xs) + 1e-6 and min(ys) - 1e-6 <= y <= max(ys) + 1e-6,
           "waypoint (%g, %g) outside the field box" % (x, y))
g = json.load(open(d + "/plan.geojson"))
ok(g["type"] == "FeatureCollection", "geojson type")
def ring_area(r):
    return 0.5 * sum(r[i][0] * r[i + 1][1] - r[i + 1][0] * r[i][1] for i in range(len(r) - 1))
def check_polygon(rings):
    for j, r in enumerate(rings):
        ok(r[0] == r[-1] and len(r) >= 4, "ring closed")
        ok((ring_area(r) > 0) == (j == 0), "ring orientation")
    return sum(ring_area(r) for r in rings)
kinds = {}
for f in g["features"]:
    kind = f["properties"]["kind"]; kinds[kind] = kinds.get(kind, 0) + 1
    geom = f["geometry"]
    if kind == "part":
        ok(isinstance(f["properties"]["rover"], int), "part rover integer")
        part = p["parts"][f["properties"]["part"]]
        ok(f["properties"]["rover"] == part["rover"], "geojson part rover")
        polys = [geom["coordinates"]] if geom["type"] == "Polygon" else geom["coordinates"]
        ok(geom["type"] == ("Polygon" if part["connected"] else "MultiPolygon"), "part geometry type")
        a = sum(check_polygon(q) for q in polys)
        ok(abs(a - part["area_m2"]) < 1e-6 * max(1.0, part["area_m2"]), "part area in geojson")
    elif kind == "path":
        ok(geom["type"] == "LineString" and isinstance(f["properties"]["rover"], int), "path")
    elif kind == "field":
        check_polygon(geom["coordinates"])
ok(kinds.get("part") == rovers and kinds.get("path") == rovers, "feature kinds %s" % kinds)
png = open(d + "/plan.png", "rb").read(24)
ok(png[:8] == b"\x89PNG\r\n\x1a\n" and int.from_bytes(png[16:20], "big") > 0, "png")
PY
}

run_plan() {  # run_plan NAME ROVERS AREA ARGS...
  local name=$1 rovers=$2 area=$3
  shift 3
  local d="$SCRATCH/$name"
  mkdir -p "$d"
  if ! "$BIN" partition "$@" --out "$d/plan.json" --geojson "$d/plan.geojson" \
       --picture "$d/plan.png" >"$d/stdout" 2>"$d/stderr"; then
    fail "$name: exit $? ($(head -c 300 "$d/stderr"))"
    return
  fi
  grep -q "certificate:" "$d/stdout" || fail "$name: no certificate summary on stdout"
  [ -s "$d/stderr" ] && fail "$name: unexpected stderr: $(head -c 300 "$d/stderr")"
  check_plan "$d" "$rovers" "$area" || fail "$name: plan check"
}

# A 12 m x 10 m field with two rocks, written here so that the test needs no examples/.
cat >"$SCRATCH/holes.geojson" <<'GJ'
{"type": "Feature", "properties": {"frame": "local-metres", "zone": {"centre": [0, 0], "side": 1.0}},
 "geometry": {"type": "Polygon", "coordinates": [
   [[-6, -5], [6, -5], [6, 5], [-6, 5], [-6, -5]],
   [[2, 2], [2, 3], [3, 3], [3, 2], [2, 2]],
   [[-4, -3], [-4, -2], [-3, -2], [-3, -3], [-4, -3]]]}}
GJ

for method in strips sectors balanced; do
  run_plan "prelim-$method" 3 225 --field swarmathon-prelim --method "$method"
  run_plan "holes-$method" 4 118 --field "$SCRATCH/holes.geojson" --rovers 4 --method "$method"
  run_plan "rocks-$method" 5 - --field swarmathon-prelim-rocks --rovers 5 --seed 3 --method "$method"
done
run_plan "prelim-spiral" 3 225 --field swarmathon-prelim --pattern spiral --swath 0.5 --heading 30 --inset 0.3
run_plan "final" 6 - --field swarmathon-final

# The defaults: 3 rovers on the preliminary preset, sectors, the camera swath, the contact inset.
if [ -s "$SCRATCH/prelim-sectors/plan.json" ]; then
  python3 - "$SCRATCH/prelim-sectors/plan.json" <<'PY' || fail "defaults"
import json, sys
p = json.load(open(sys.argv[1]))
assert p["method"] == "sectors" and p["rovers"] == 3, p["method"]
assert p["coverage"]["pattern"] == "lawnmower" and p["coverage"]["heading_rad"] is None
assert 0.2 < p["coverage"]["swath_m"] < 1.0 and p["coverage"]["inset_m"] == 0.2, p["coverage"]
PY
fi

# The checked-in example fields (GeoJSON and field YAML), with holes where they have them.
for f in "$ROOT"/examples/*.geojson "$ROOT"/examples/*.field.yaml; do
  [ -e "$f" ] || continue
  run_plan "example-$(basename "$f")" 3 - --field "$f" --rovers 3
done

# The plan.geojson loads back as the field it was made on.
if [ -s "$SCRATCH/holes-sectors/plan.geojson" ]; then
  d="$SCRATCH/reload"
  mkdir -p "$d"
  "$BIN" partition --field "$SCRATCH/holes-sectors/plan.geojson" --rovers 4 \
    --out "$d/plan.json" --geojson "$d/plan.geojson" --picture "$d/plan.png" >/dev/null 2>&1 \
    || fail "reload: plan.geojson is not a readable field"
  [ -s "$d/plan.json" ] && { check_plan "$d" 4 118 || fail "reload: plan check"; }
fi

# SVG pictures by extension.
mkdir -p "$SCRATCH/svg"
"$BIN" partition --field swarmathon-prelim --out "$SCRATCH/svg/plan.json" \
  --picture "$SCRATCH/svg/plan.svg" >/dev/null 2>&1 || fail "svg: exit"
grep -q "<svg" "$SCRATCH/svg/plan.svg" 2>/dev/null || fail "svg: not an SVG"

# Bad input: exit 2, exactly one stderr line "swarmplan: error: ...", nothing written.
cat >"$SCRATCH/bowtie.geojson" <<'GJ'
{"type": "Polygon", "frame": "local-metres", "coordinates": [[[-5, -5], [5, 5], [5, -5], [-5, 5], [-5, -5]]]}
GJ
cat >"$SCRATCH/hole-outside.geojson" <<'GJ'
{"type": "Polygon", "frame": "local-metres", "coordinates": [[[-5, -5], [5, -5], [5, 5], [-5, 5], [-5, -5]],
  [[7, 7], [7, 8], [8, 8], [8, 7], [7, 7]]]}
GJ
cat >"$SCRATCH/holes-overlap.geojson" <<'GJ'
{"type": "Polygon", "frame": "local-metres", "coordinates": [[[-5, -5], [5, -5], [5, 5], [-5, 5], [-5, -5]],
  [[2, 2], [2, 4], [4, 4], [4, 2], [2, 2]], [[3, 3], [3, 4.5], [4.5, 4.5], [4.5, 3], [3, 3]]]}
GJ
cat >"$SCRATCH/zero-area.geojson" <<'GJ'
{"type": "Polygon", "frame": "local-metres", "coordinates": [[[-5, -5], [0, 0], [5, 5], [-5, -5]]]}
GJ
printf '{"type": "Polygon", "coordinates": [[[0, 0], [1, ' >"$SCRATCH/truncated.geojson"

expect_error() {  # expect_error NAME ARGS...
  local name=$1
  shift
  local d="$SCRATCH/err-$name"
  mkdir -p "$d/out"
  "$BIN" partition "$@" >"$d/stdout" 2>"$d/stderr"
  local rc=$?
  [ "$rc" -eq 2 ] || fail "$name: exit $rc, expected 2 ($(head -c 200 "$d/stderr"))"
  [ "$(wc -l <"$d/stderr")" -eq 1 ] || fail "$name: stderr is not one line: $(cat "$d/stderr")"
  grep -q '^swarmplan: error: ' "$d/stderr" || fail "$name: no 'swarmplan: error:' prefix"
  [ -z "$(ls -A "$d/out")" ] || fail "$name: left files behind: $(ls -A "$d/out")"
}
outs() { echo --out "$SCRATCH/err-$1/out/plan.json" --geojson "$SCRATCH/err-$1/out/plan.geojson" \
              --picture "$SCRATCH/err-$1/out/plan.png"; }
# shellcheck disable=SC2046
{
  expect_error bowtie --field "$SCRATCH/bowtie.geojson" $(outs bowtie)
  expect_error hole-outside --field "$SCRATCH/hole-outside.geojson" $(outs hole-outside)
  expect_error holes-overlap --field "$SCRATCH/holes-overlap.geojson" $(outs holes-overlap)
  expect_error zero-area --field "$SCRATCH/zero-area.geojson" $(outs zero-area)
  expect_error truncated --field "$SCRATCH/truncated.geojson" $(outs truncated)
  expect_error missing-file --field "$SCRATCH/no-such-field.geojson" $(outs missing-file)
  expect_error unknown-preset --field swarmathon-nowhere $(outs unknown-preset)
  expect_error rovers-zero --field swarmathon-prelim --rovers 0 $(outs rovers-zero)
  expect_error rovers-negative --field swarmathon-prelim --rovers -3 $(outs rovers-negative)
  expect_error rovers-huge --field swarmathon-prelim --rovers 100000 $(outs rovers-huge)
  expect_error rovers-text --field swarmathon-prelim --rovers three $(outs rovers-text)
  expect_error swath-zero --field swarmathon-prelim --swath 0 $(outs swath-zero)
  expect_error swath-negative --field swarmathon-prelim --swath -0.5 $(outs swath-negative)
  expect_error inset-negative --field swarmathon-prelim --inset -1 $(outs inset-negative)
  expect_error seed-negative --field swarmathon-prelim-rocks --seed -1 $(outs seed-negative)
  expect_error method --field swarmathon-prelim --method zigzag $(outs method)
  expect_error pattern --field swarmathon-prelim --pattern zigzag $(outs pattern)
  expect_error no-field $(outs no-field)
  expect_error picture-jpg --field swarmathon-prelim --out "$SCRATCH/err-picture-jpg/out/plan.json" \
    --picture "$SCRATCH/err-picture-jpg/out/plan.jpg"
  expect_error picture-dir --field swarmathon-prelim --out "$SCRATCH/err-picture-dir/out/plan.json" \
    --picture "$SCRATCH/err-picture-dir/out/no-such-dir/plan.png"
  expect_error out-dir --field swarmathon-prelim --out "$SCRATCH/err-out-dir/out/no-such-dir/plan.json" \
    --picture "$SCRATCH/err-out-dir/out/plan.png"
}

# A failure in any output leaves files of an earlier run exactly as they were.
d="$SCRATCH/keep"
mkdir -p "$d"
if "$BIN" partition --field swarmathon-prelim --out "$d/plan.json" --geojson "$d/plan.geojson" \
     --picture "$d/plan.png" >/dev/null 2>&1; then
  before=$(cd "$d" && md5sum plan.json plan.geojson plan.png)
  for bad in "--geojson $d/no-such-dir/plan.geojson --picture $d/plan.png" \
             "--geojson $d/plan.geojson --picture $d/no-such-dir/plan.png"; do
    # shellcheck disable=SC2086
    "$BIN" partition --field swarmathon-prelim --rovers 4 --out "$d/plan.json" $bad \
      >/dev/null 2>&1 && fail "keep: a run with an unwritable output succeeded"
    [ "$(cd "$d" && md5sum plan.json plan.geojson plan.png)" = "$before" ] ||
      fail "keep: a failed run changed the outputs of the previous one ($bad)"
    [ "$(ls -A "$d")" = "$(printf 'plan.geojson\nplan.json\nplan.png')" ] ||
      fail "keep: temporaries left behind: $(ls -A "$d")"
  done
else
  fail "keep: first run failed"
fi

# Any finite heading is a direction: 370 degrees plans exactly as 10 degrees, 1e300 works.
"$BIN" partition --field swarmathon-prelim --heading 370 --out "$SCRATCH/h370.json" >/dev/null 2>&1 &&
  "$BIN" partition --field swarmathon-prelim --heading 10 --out "$SCRATCH/h10.json" >/dev/null 2>&1 &&
  cmp -s "$SCRATCH/h370.json" "$SCRATCH/h10.json" || fail "heading 370 differs from heading 10"
"$BIN" partition --field swarmathon-prelim --heading 1e300 --out "$SCRATCH/hbig.json" >/dev/null 2>&1 ||
  fail "heading 1e300 failed"

# --help names every option and succeeds.
help=$("$BIN" partition --help 2>&1) || fail "--help: non-zero exit"
for opt in --field --rovers --method --swath --heading --inset --pattern --seed --out --geojson --picture; do
  grep -q -- "$opt" <<<"$help" || fail "--help does not mention $opt"
done

if [ "$failures" -ne 0 ]; then
  echo "partition_cli: $failures failure(s)" >&2
  exit 1
fi
echo "partition_cli: all checks passed"
