#!/usr/bin/env bash
# End-to-end test of fields from GIS files: one L-shaped WGS84 field with a rock, without a
# collection zone, as GeoJSON (written here), and as Shapefile, KML and GeoPackage (UTM 13N)
# written by GDAL's ogr2ogr. Each is partitioned; the plans must agree. What we write
# (plan.geojson, exported GeoJSON and KML, the LineString of `path`) is read back by ogr2ogr,
# an independent reader, whose coordinates, taken to the datum's ENU frame by a geodesic
# conversion written here in Python, must land on the plan's metres. Bad geographic input: exit 2, one line, no file.
# Needs gdal-bin (scripts/install-deps); without ogr2ogr the test fails, it does not skip.
# Usage: gis_cli.sh BINARY SCRATCH_DIR
set -u
BIN=${1:?usage: gis_cli.sh BINARY SCRATCH_DIR}
SCRATCH=${2:?usage: gis_cli.sh BINARY SCRATCH_DIR}
rm -rf "$SCRATCH"
mkdir -p "$SCRATCH"
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
command -v ogr2ogr >/dev/null || { echo "gis_cli: ogr2ogr not found (gdal-bin)" >&2; exit 1; }

S=$SCRATCH
cat >"$S/farm.geojson" <<'GJ'
{"type": "FeatureCollection", "features": [
 {"type": "Feature", "properties": {"name": "farm"}, "geometry": {"type": "Polygon",
  "coordinates": [[[-106.651, 35.084], [-106.6498, 35.084], [-106.6498, 35.0844],
                   [-106.6504, 35.0844], [-106.6504, 35.0848], [-106.651, 35.0848],
                   [-106.651, 35.084]],
                  [[-106.6508, 35.0842], [-106.6508, 35.0843], [-106.6507, 35.0843],
                   [-106.6507, 35.0842], [-106.6508, 35.0842]]]}}]}
GJ
ogr2ogr -f "ESRI Shapefile" "$S/farm.shp" "$S/farm.geojson" || fail "ogr2ogr shp"
ogr2ogr -f KML "$S/farm.kml" "$S/farm.geojson" || fail "ogr2ogr kml"
ogr2ogr -f GPKG -t_srs EPSG:32613 -nln parcels "$S/farm.gpkg" "$S/farm.geojson" || fail "ogr2ogr gpkg"
ogr2ogr -f LIBKML "$S/farm.kmz" "$S/farm.geojson" || fail "ogr2ogr kmz"

plan() {  # plan NAME ARGS...: partition into $S/NAME/
  local name=$1
  shift
  mkdir -p "$S/$name"
  "$BIN" partition --rovers 3 --swath 1 "$@" --out "$S/$name/plan.json" \
    --geojson "$S/$name/plan.geojson" >"$S/$name/stdout" 2>"$S/$name/stderr" ||
    fail "$name: exit $? ($(head -c 300 "$S/$name/stderr"))"
}
plan geojson --field "$S/farm.geojson"
plan shp --field "$S/farm.shp"
plan kml --field "$S/farm.kml"
plan kmz --field "$S/farm.kmz"
D=$(python3 -c "import json,sys; d=json.load(open(sys.argv[1]))['field']['datum']; print('%.12f,%.12f' % (d['latitude'], d['longitude']))" "$S/geojson/plan.json")
plan gpkg --field "$S/farm.gpkg" --layer parcels --feature farm --datum "$D"
grep -q "^datum: .*centroid" "$S/geojson/stdout" || fail "partition does not print the centroid datum"

# Exports of the GeoJSON plan use its datum without --datum.
P=$S/geojson/plan.json
for f in kml geojson qgc-plan; do
  "$BIN" export --plan "$P" --format "$f" --out "$S/export.$f" >/dev/null 2>"$S/export-$f.err" ||
    fail "export $f without --datum: $(cat "$S/export-$f.err")"
done
for f in plan.geojson export.geojson export.kml; do
  src=$S/$f
  [ "$f" = plan.geojson ] && src=$S/geojson/plan.geojson
  ogr2ogr -f CSV "$S/$f.csv" "$src" -lco GEOMETRY=AS_WKT >/dev/null 2>&1 || fail "ogr2ogr cannot read $f"
  ogrinfo -ro -al -so "$src" >"$S/$f.ogrinfo" 2>&1 || fail "ogrinfo cannot read $f"
done

# `path` on the geographic field writes WGS84: around the rock, from and to in metres about
# the field's centroid (the same datum as the plan's).
"$BIN" path --field "$S/farm.geojson" --from -40,-10 --to 40,-20 --out "$S/path.geojson" \
  >"$S/path.stdout" 2>"$S/path.stderr" || fail "path: exit $? ($(head -c 300 "$S/path.stderr"))"
grep -q "^datum: .*centroid" "$S/path.stdout" || fail "path does not print the centroid datum"
ogr2ogr -f CSV "$S/path.geojson.csv" "$S/path.geojson" -lco GEOMETRY=AS_WKT >/dev/null 2>&1 ||
  fail "ogr2ogr cannot read path.geojson"
ogrinfo -ro -al -so "$S/path.geojson" >"$S/path.geojson.ogrinfo" 2>&1 || fail "ogrinfo cannot read path.geojson"

python3 - "$S" <<'PY' || fail "plan and coordinate checks"
import csv, json, math, re, sys
S = sys.argv[1]
def ok(cond, what):
    if not cond:
        print("gis check failed: " + what, file=sys.stderr); sys.exit(1)
plans = {k: json.load(open("%s/%s/plan.json" % (S, k))) for k in ("geojson", "shp", "kml", "kmz", "gpkg")}
base = plans["geojson"]
ok(base["field"]["zone"] is None, "a field without a zone plans with zone null")
dat = base["field"]["datum"]
ok(-106.651 < dat["longitude"] < -106.6498 and 35.084 < dat["latitude"] < 35.0848,
   "centroid datum inside the field's extent: %s" % dat)
ok(len(base["field"]["holes"]) == 1, "the rock comes from the inner ring")
# The same polygon from four files gives the same plan (routes within a centimetre).
for k, p in plans.items():
    ok(p["rovers"] == 3 and len(p["routes"]) == 3, k + ": rovers")
    for ra, rb in zip(base["routes"], p["routes"]):
        ok(len(ra["waypoints"]) == len(rb["waypoints"]), "%s: rover %d waypoint count %d vs %d"
           % (k, ra["rover"], len(rb["waypoints"]), len(ra["waypoints"])))
        for a, b in zip(ra["waypoints"], rb["waypoints"]):
            ok(math.hypot(a[0] - b[0], a[1] - b[1]) < 0.01, "%s: waypoint %s vs %s" % (k, b, a))
    for pa, pb in zip(base["parts"], p["parts"]):
        ok(abs(pa["area_m2"] - pb["area_m2"]) < 1e-3 * pa["area_m2"], k + ": part areas")

# WGS84 -> ECEF -> ENU at the datum (an independent conversion: GRS80/WGS84 ellipsoid).
A, F = 6378137.0, 1 / 298.257223563
E2 = F * (2 - F)
def ecef(lat, lon, h=0.0):
    la, lo = math.radians(lat), math.radians(lon)
    n = A / math.sqrt(1 - E2 * math.sin(la) ** 2)
    return ((n + h) * math.cos(la) * math.cos(lo), (n + h) * math.cos(la) * math.sin(lo),
            (n * (1 - E2) + h) * math.sin(la))
lat0, lon0, h0 = dat["latitude"], dat["longitude"], dat["altitude"]
o = ecef(lat0, lon0, h0)
def enu(lon, lat):
    p = ecef(lat, lon, 0.0)
    d = [p[i] - o[i] for i in range(3)]
    la, lo = math.radians(lat0), math.radians(lon0)
    e = -math.sin(lo) * d[0] + math.cos(lo) * d[1]
    n = (-math.sin(la) * math.cos(lo) * d[0] - math.sin(la) * math.sin(lo) * d[1]
         + math.cos(la) * d[2])
    return e, n
def wkt_points(w):
    return [tuple(map(float, t.split()[:2])) for t in re.findall(r"-?\d[^,()]*", w)]
def near_all(points, targets, tol, what):
    for x, y in points:
        e, n = enu(x, y)
        best = min(math.hypot(e - t[0], n - t[1]) for t in targets)
        ok(best < tol, "%s: (%.9f, %.9f) is %.4f m from the plan" % (what, x, y, best))
waypoints = [w for r in base["routes"] for w in r["waypoints"]]
outer = base["field"]["outer"] + [v for h in base["field"]["holes"] for v in h]
rows = list(csv.DictReader(open(S + "/plan.geojson.csv")))
kinds = [r["kind"] for r in rows]
ok(kinds.count("field") == 1 and kinds.count("part") == 3 and kinds.count("path") == 3,
   "plan.geojson features as GDAL reads them: %s" % kinds)
for r in rows:
    if r["kind"] == "field":
        near_all(wkt_points(r["WKT"]), outer, 0.02, "plan.geojson field")
    if r["kind"] == "path":
        near_all(wkt_points(r["WKT"]), waypoints, 0.02, "plan.geojson path")
# The path as GDAL reads it, back in metres: from and to where asked, the length it states,
# and clear of the rock by the clearance (less the 1 cm of 7 decimals).
path = json.load(open(S + "/path.geojson"))
pp = path["properties"]
ok(pp["frame"].startswith("WGS84") and pp["outcome"] == "exact", "path properties %s" % pp)
ok(all(abs(pp["datum"][k] - dat[k]) < 1e-12 for k in ("latitude", "longitude", "altitude")),
   "path datum %s is not the plan's %s" % (pp["datum"], dat))
rows = list(csv.DictReader(open(S + "/path.geojson.csv")))
ok(len(rows) == 1 and rows[0]["WKT"].startswith("LINESTRING"), "path.geojson as GDAL reads it")
pts = [enu(x, y) for x, y in wkt_points(rows[0]["WKT"])]
ok(len(pts) >= 3, "the rock is in the way: expected a bend, got %s" % pts)
ok(math.dist(pts[0], (-40, -10)) < 0.02 and math.dist(pts[-1], (40, -20)) < 0.02,
   "path ends %s %s" % (pts[0], pts[-1]))
length = sum(math.dist(pts[i], pts[i + 1]) for i in range(len(pts) - 1))
ok(abs(length - pp["length_m"]) < 0.05, "path length %.4f vs %.4f" % (length, pp["length_m"]))
def pseg(q, a, b):
    dx, dy = b[0] - a[0], b[1] - a[1]
    t = max(0.0, min(1.0, ((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / (dx * dx + dy * dy)))
    return math.hypot(a[0] + t * dx - q[0], a[1] + t * dy - q[1])
def side(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
def segseg(a, b, c, d):  # 0 when they cross, else the nearest end to the other segment
    if side(a, b, c) * side(a, b, d) < 0 and side(c, d, a) * side(c, d, b) < 0: return 0.0
    return min(pseg(a, c, d), pseg(b, c, d), pseg(c, a, b), pseg(d, a, b))
rock = base["field"]["holes"][0]
gap = min(segseg(pts[i], pts[i + 1], rock[j - 1], rock[j])
          for j in range(len(rock)) for i in range(len(pts) - 1))
ok(gap > pp["clearance_m"] - 0.02, "path %.4f m from the rock" % gap)
for f, tol in (("export.geojson", 0.02), ("export.kml", 0.001)):
    rows = list(csv.DictReader(open("%s/%s.csv" % (S, f))))
    lines = [r for r in rows if r["WKT"].startswith("LINESTRING")]
    ok(len(lines) == 3, "%s: %d routes as GDAL reads them" % (f, len(lines)))
    count = 0
    for r in lines:
        pts = wkt_points(r["WKT"])
        count += len(pts)
        near_all(pts, waypoints, tol, f)
    ok(count == len(waypoints), "%s: %d positions for %d waypoints" % (f, count, len(waypoints)))
PY

# Bad input: exit 2, one stderr line "swarmplan: error: ...", nothing written.
expect_error() {  # expect_error NAME EXPECTED_TEXT ARGS...
  local name=$1 text=$2
  shift 2
  local d="$S/err-$name"
  mkdir -p "$d/out"
  "$BIN" partition "$@" --out "$d/out/plan.json" --geojson "$d/out/plan.geojson" \
    >"$d/stdout" 2>"$d/stderr"
  local rc=$?
  [ "$rc" -eq 2 ] || fail "$name: exit $rc, expected 2 ($(head -c 200 "$d/stderr"))"
  [ "$(wc -l <"$d/stderr")" -eq 1 ] || fail "$name: stderr is not one line: $(cat "$d/stderr")"
  grep -q '^swarmplan: error: ' "$d/stderr" || fail "$name: no 'swarmplan: error:' prefix"
  grep -q -- "$text" "$d/stderr" || fail "$name: stderr does not say '$text': $(cat "$d/stderr")"
  [ -z "$(ls -A "$d/out")" ] || fail "$name: left files behind: $(ls -A "$d/out")"
}
polygon() { echo "{\"type\": \"Polygon\", \"coordinates\": [$1]}" >"$S/$2"; }
polygon '[[179.99, 10], [-179.99, 10], [-179.99, 10.01], [179.99, 10.01], [179.99, 10]]' bad1.geojson
polygon '[[0, 89.99], [120, 89.99], [-120, 89.99], [0, 89.99]]' bad2.geojson
polygon '[[0, 89.99], [10, 90], [20, 89.99], [0, 89.99]]' bad3.geojson
polygon '[[-7.5, -7.5], [207.5, -7.5], [207.5, 7.5], [-7.5, -7.5]]' bad4.geojson
echo '{"type": "Polygon", "crs": {"type": "name", "properties": {"name": "EPSG:3857"}},
 "coordinates": [[[0, 0], [10, 0], [10, 10], [0, 0]]]}' >"$S/bad5.geojson"
cp "$S/farm.shp" "$S/bad6.shp"; cp "$S/farm.shx" "$S/bad6.shx"; cp "$S/farm.dbf" "$S/bad6.dbf"
cp "$S/farm.shp" "$S/bad7.shp"; cp "$S/farm.shx" "$S/bad7.shx"; cp "$S/farm.dbf" "$S/bad7.dbf"
echo 'PROJCS["bare",GEOGCS["WGS 84",DATUM["WGS_1984",SPHEROID["WGS 84",6378137,298.257223563]],PRIMEM["Greenwich",0],UNIT["degree",0.0174532925199433]],PROJECTION["Transverse_Mercator"],PARAMETER["latitude_of_origin",0],PARAMETER["central_meridian",-105],PARAMETER["scale_factor",0.9996],PARAMETER["false_easting",500000],PARAMETER["false_northing",0]]' >"$S/bad7.prj"
expect_error antimeridian "crosses the antimeridian" --field "$S/bad1.geojson"
expect_error pole "encloses the north pole" --field "$S/bad2.geojson"
expect_error pole-touch "touches a pole" --field "$S/bad3.geojson"
expect_error range "out of range" --field "$S/bad4.geojson"
expect_error crs "unknown CRS" --field "$S/bad5.geojson"
expect_error no-prj "unknown CRS" --field "$S/bad6.shp"
expect_error no-unit "without linear units" --field "$S/bad7.shp"
expect_error layer "no layer named" --field "$S/farm.gpkg" --layer fields
expect_error feature "no Polygon feature named" --field "$S/farm.geojson" --feature barn
expect_error datum "latitude" --field "$S/farm.geojson" --datum 95,10

# GDAL is a plugin loaded only to read a GDAL format: the CLI itself does not link it, and a
# plugin that cannot be loaded is a one-line error naming it (the Shapefile above read through it).
if ldd "$BIN" | grep -q libgdal; then fail "the CLI links libgdal: $(ldd "$BIN" | grep libgdal)"; fi
SWARMPLAN_GDAL_PLUGIN="$S/no-such-plugin.so" expect_error no-plugin "cannot load GDAL's adapter $S/no-such-plugin.so" \
  --field "$S/farm.shp"
# a shared library that is not the plugin: the CLI's own zlib
ZLIB=$(ldd "$BIN" | awk '/libz\.so/ {print $3; exit}')
SWARMPLAN_GDAL_PLUGIN="$ZLIB" expect_error not-a-plugin "is not swarmplan's GDAL adapter" --field "$S/farm.shp"

# A C-shaped local field around the origin (which lies outside it).
cat >"$S/c.geojson" <<'GJ'
{"type": "Polygon", "frame": "local-metres", "coordinates": [[[-8, -8], [8, -8], [8, -4],
  [-4, -4], [-4, 4], [8, 4], [8, 8], [-8, 8], [-8, -8]]]}
GJ
# Planning it needs no zone, though the origin lies outside the field.
plan c-shape --field "$S/c.geojson"
python3 -c "import json,sys; p=json.load(open(sys.argv[1])); assert p['field']['zone'] is None and 'datum' not in p['field']" \
  "$S/c-shape/plan.json" || fail "c-shape: plan.json zone and datum"
# A simulated round still needs a zone inside the field, and says so.
printf 'field: {geojson: c.geojson, zone: {centre: [4, 0]}}\nminutes: 1\n' >"$S/c-round.yaml"
"$BIN" sim --scenario "$S/c-round.yaml" --out "$S/c-sim" >"$S/c-sim.out" 2>"$S/c-sim.err"
rc=$?
[ "$rc" -eq 2 ] || fail "sim on a zone outside the field: exit $rc"
grep -q "collection zone" "$S/c-sim.err" || fail "sim does not name the zone: $(cat "$S/c-sim.err")"

if [ "$failures" -ne 0 ]; then
  echo "gis_cli: $failures failure(s)" >&2
  exit 1
fi
echo "gis_cli: all checks passed"
