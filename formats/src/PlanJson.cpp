// plan.json and plan.geojson: writing and reading a Plan (docs/PLAN_FORMAT.md). Apart from
// makePlan (Plan.cpp) so that a reader of plan.json needs no planner (tests/fuzz/).
#include "swarmplan/formats/PlanFile.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "swarmplan/formats/GeoJsonPosition.hpp"
#include "swarmplan/maps/Errors.hpp"

namespace swarmplan {

namespace {

// ordered_json keeps keys in the documented order (format and version first).
using json = nlohmann::ordered_json;

// ---------------------------------------------------------------------------------------------
// Writing

json pointJson(const Vec2& p) {
  return json::array({p.x(), p.y()});
}

json pointsJson(const std::vector<Vec2>& points) {
  json a = json::array();
  for (const Vec2& p : points) a.push_back(pointJson(p));
  return a;
}

json polygonJson(const PolygonWithHoles& polygon) {
  json holes = json::array();
  for (const Ring& h : polygon.holes) holes.push_back(pointsJson(h));
  return {{"outer", pointsJson(polygon.outer)}, {"holes", holes}};
}

// Non-finite values have no JSON spelling; null marks them and reads back as NaN.
json numberJson(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

// Pretty-prints with one item per line, except that arrays of numbers and arrays of such
// arrays (points, rings, waypoint lists) stay on one line: a plan stays readable and diffable.
bool isFlat(const json& v) {
  if (!v.is_array()) return !v.is_object();
  return std::all_of(v.begin(), v.end(), [](const json& e) { return e.is_primitive(); });
}

void writePretty(const json& v, int depth, std::string& out) {
  const std::string pad(static_cast<std::size_t>(depth + 1), ' ');
  const std::string closePad(static_cast<std::size_t>(depth), ' ');
  if (v.is_object() && !v.empty()) {
    out += "{\n";
    std::size_t i = 0;
    for (auto it = v.begin(); it != v.end(); ++it, ++i) {
      out += pad + json(it.key()).dump() + ": ";
      writePretty(it.value(), depth + 1, out);
      out += i + 1 < v.size() ? ",\n" : "\n";
    }
    out += closePad + "}";
  } else if (v.is_array() && !v.empty() &&
             !std::all_of(v.begin(), v.end(), [](const json& e) { return isFlat(e); })) {
    out += "[\n";
    for (std::size_t i = 0; i < v.size(); ++i) {
      out += pad;
      writePretty(v[i], depth + 1, out);
      out += i + 1 < v.size() ? ",\n" : "\n";
    }
    out += closePad + "]";
  } else {
    out += v.dump(-1, ' ', false);  // numbers in their shortest round-trip form
  }
}

// ---------------------------------------------------------------------------------------------
// Reading: every accessor names the source and the key path ("parts[2].path.turns").

class PlanReader {
 public:
  explicit PlanReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(source_ + ": key '" + key + "': " + what);
  }

  const json& member(const json& object, const std::string& path, const std::string& key) const {
    const std::string full = join(path, key);
    if (!object.is_object()) fail(path.empty() ? "(root)" : path, "expected an object");
    const auto it = object.find(key);
    if (it == object.end()) fail(full, "missing");
    return *it;
  }

  double number(const json& object, const std::string& path, const std::string& key) const {
    const json& v = member(object, path, key);
    if (v.is_null()) return std::nan("");
    if (!v.is_number()) fail(join(path, key), "expected a number, got " + v.dump());
    return v.get<double>();
  }

  double finiteNumber(const json& object, const std::string& path, const std::string& key) const {
    const double v = number(object, path, key);
    if (!std::isfinite(v)) fail(join(path, key), "expected a finite number");
    return v;
  }

  int integer(const json& object, const std::string& path, const std::string& key) const {
    const json& v = member(object, path, key);
    if (!v.is_number_integer()) fail(join(path, key), "expected an integer, got " + v.dump());
    const auto i = v.get<long long>();
    if (i < -1000000000LL || i > 1000000000LL) fail(join(path, key), "out of range: " + v.dump());
    return static_cast<int>(i);
  }

  bool boolean(const json& object, const std::string& path, const std::string& key) const {
    const json& v = member(object, path, key);
    if (!v.is_boolean()) fail(join(path, key), "expected true or false, got " + v.dump());
    return v.get<bool>();
  }

  std::string string(const json& object, const std::string& path, const std::string& key) const {
    const json& v = member(object, path, key);
    if (!v.is_string()) fail(join(path, key), "expected a string, got " + v.dump());
    return v.get<std::string>();
  }

  const json& array(const json& object, const std::string& path, const std::string& key) const {
    const json& v = member(object, path, key);
    if (!v.is_array()) fail(join(path, key), "expected an array");
    return v;
  }

  Vec2 point(const json& v, const std::string& key) const {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      fail(key, "expected a point [x, y], got " + v.dump());
    const Vec2 p(v[0].get<double>(), v[1].get<double>());
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) fail(key, "non-finite coordinate");
    return p;
  }

  std::vector<Vec2> points(const json& v, const std::string& key) const {
    if (!v.is_array()) fail(key, "expected an array of points [x, y]");
    std::vector<Vec2> out;
    out.reserve(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) out.push_back(point(v[i], index(key, i)));
    return out;
  }

  Ring ring(const json& v, const std::string& key) const {
    Ring r = points(v, key);
    // Accept GeoJSON-style closed rings too; rings are kept open in memory.
    if (r.size() > 1 && r.front() == r.back()) r.pop_back();
    if (r.size() < 3) fail(key, "a ring needs at least 3 distinct vertices");
    return r;
  }

  PolygonWithHoles polygon(const json& v, const std::string& key) const {
    PolygonWithHoles p;
    p.outer = ring(member(v, key, "outer"), join(key, "outer"));
    const json& holes = array(v, key, "holes");
    const std::string holesKey = join(key, "holes");
    for (std::size_t i = 0; i < holes.size(); ++i)
      p.holes.push_back(ring(holes[i], index(holesKey, i)));
    return p;
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string index(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
  }

 private:
  std::string source_;
};

json zoneJson(const std::optional<CollectionZone>& zone) {
  if (!zone) return nullptr;
  return {{"centre", pointJson(zone->centre)}, {"side", zone->side}};
}

}  // namespace

std::string planToJson(const Plan& plan) {
  json holes = json::array();
  for (const Ring& h : plan.fieldRegion.holes) holes.push_back(pointsJson(h));
  json field = {{"name", plan.fieldName},
                {"outer", pointsJson(plan.fieldRegion.outer)},
                {"holes", holes},
                {"zone", zoneJson(plan.zone)}};
  if (plan.datum)
    field["datum"] = {{"latitude", plan.datum->latitude},
                      {"longitude", plan.datum->longitude},
                      {"altitude", plan.datum->altitude}};

  const CoverageOptions& c = plan.coverage;
  json coverage = {{"pattern", toString(c.pattern)},
                   {"swath_m", c.swathWidth},
                   {"inset_m", c.inset},
                   {"heading_rad", c.heading ? numberJson(*c.heading) : json(nullptr)}};

  const PartitionCertificate& pc = plan.partition.certificate;
  json certificate = {{"disjoint", pc.disjoint},
                      {"union_relative_error", numberJson(pc.unionRelativeError)},
                      {"area_imbalance_percent", numberJson(pc.areaImbalancePercent)},
                      {"work_imbalance_percent", numberJson(pc.workImbalancePercent)},
                      {"all_connected", pc.allConnected},
                      {"all_convex", pc.allConvex}};

  json parts = json::array();
  for (std::size_t i = 0; i < plan.partition.parts.size(); ++i) {
    const Part& part = plan.partition.parts[i];
    json pieces = json::array();
    for (const PolygonWithHoles& p : part.pieces) pieces.push_back(polygonJson(p));
    const CoveragePath cp = i < plan.paths.size() ? plan.paths[i] : CoveragePath{};
    json path = {{"length_m", numberJson(cp.length)},
                 {"turns", cp.turns},
                 {"heading_rad", numberJson(cp.heading)},
                 {"max_excursion_m", numberJson(cp.certificate.maxExcursion)},
                 {"covered_fraction", numberJson(cp.certificate.coveredFraction)},
                 {"reachable_fraction", numberJson(cp.certificate.reachableFraction)},
                 {"left", cp.certificate.left}};
    parts.push_back({{"index", part.index},
                     {"rover", part.rover},
                     {"area_m2", numberJson(part.area)},
                     {"work_m", numberJson(part.work)},
                     {"connected", part.connected},
                     {"convex", part.convex},
                     {"pieces", pieces},
                     {"path", path}});
  }

  json routes = json::array();
  for (const RoverRoute& r : plan.routes)
    routes.push_back(
        {{"rover", r.rover}, {"part", r.part}, {"waypoints", pointsJson(r.waypoints)}});

  json doc = {{"format", "swarmplan-plan"},
              {"version", 1},
              {"field", field},
              {"frame", plan.datum && !plan.zone ? "field ENU metres, origin at the datum"
                        : plan.zone              ? "field ENU metres, origin at the zone centre"
                                                 : "field ENU metres, origin as in the field file"},
              {"method", toString(plan.partition.method)},
              {"rovers", static_cast<int>(plan.routes.size())},
              {"coverage", coverage},
              {"certificate", certificate},
              {"parts", parts},
              {"routes", routes}};
  std::string out;
  writePretty(doc, 0, out);
  return out + "\n";
}

Plan planFromJson(const std::string& text, const std::string& source) {
  const PlanReader in(source);
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for 1e999
    throw InputError(source + ": not valid JSON: " + e.what());
  }
  if (!doc.is_object()) in.fail("(root)", "expected an object");

  if (in.string(doc, "", "format") != "swarmplan-plan")
    in.fail("format", "expected \"swarmplan-plan\", got " + doc["format"].dump());
  const int version = in.integer(doc, "", "version");
  if (version != 1)
    in.fail("version", "unsupported version " + std::to_string(version) + " (this build reads 1)");
  if (doc.contains("frame") && !doc["frame"].is_string()) in.fail("frame", "expected a string");

  Plan plan;
  const json& field = in.member(doc, "", "field");
  plan.fieldName = in.string(field, "field", "name");
  plan.fieldRegion.outer = in.ring(in.member(field, "field", "outer"), "field.outer");
  const json& holes = in.array(field, "field", "holes");
  for (std::size_t i = 0; i < holes.size(); ++i)
    plan.fieldRegion.holes.push_back(in.ring(holes[i], PlanReader::index("field.holes", i)));
  // A plan of a field without a collection zone has "zone": null.
  const json& zone = in.member(field, "field", "zone");
  if (!zone.is_null()) {
    CollectionZone z;
    z.centre = in.point(in.member(zone, "field.zone", "centre"), "field.zone.centre");
    z.side = in.finiteNumber(zone, "field.zone", "side");
    plan.zone = z;
  }
  if (field.contains("datum") && !field["datum"].is_null()) {
    const json& d = field["datum"];
    Datum datum;
    datum.latitude = in.finiteNumber(d, "field.datum", "latitude");
    datum.longitude = in.finiteNumber(d, "field.datum", "longitude");
    datum.altitude = in.finiteNumber(d, "field.datum", "altitude");
    try {
      validateDatum(datum);
    } catch (const InputError& e) {
      in.fail("field.datum", e.what());
    }
    plan.datum = datum;
  }
  // Geometry errors (self-intersections, holes outside, zone outside) come from Field.
  (void)Field::createWithOptionalZone(plan.fieldName, plan.fieldRegion, plan.zone,
                                      source + ": key 'field'");

  const std::string methodName = in.string(doc, "", "method");
  try {
    plan.partition.method = parsePartitionMethod(methodName);
  } catch (const InputError& e) {
    in.fail("method", e.what());
  }
  const int rovers = in.integer(doc, "", "rovers");
  if (rovers < 1) in.fail("rovers", "must be at least 1, got " + std::to_string(rovers));

  const json& coverage = in.member(doc, "", "coverage");
  const std::string patternName = in.string(coverage, "coverage", "pattern");
  try {
    plan.coverage.pattern = parseCoveragePattern(patternName);
  } catch (const InputError& e) {
    in.fail("coverage.pattern", e.what());
  }
  plan.coverage.swathWidth = in.finiteNumber(coverage, "coverage", "swath_m");
  if (!(plan.coverage.swathWidth > 0.0)) in.fail("coverage.swath_m", "must be positive");
  plan.coverage.inset = in.finiteNumber(coverage, "coverage", "inset_m");
  if (plan.coverage.inset < 0.0) in.fail("coverage.inset_m", "must be zero or positive");
  if (!in.member(coverage, "coverage", "heading_rad").is_null())
    plan.coverage.heading = in.finiteNumber(coverage, "coverage", "heading_rad");

  const json& cert = in.member(doc, "", "certificate");
  PartitionCertificate& pc = plan.partition.certificate;
  pc.disjoint = in.boolean(cert, "certificate", "disjoint");
  pc.unionRelativeError = in.number(cert, "certificate", "union_relative_error");
  pc.areaImbalancePercent = in.number(cert, "certificate", "area_imbalance_percent");
  pc.workImbalancePercent = in.number(cert, "certificate", "work_imbalance_percent");
  pc.allConnected = in.boolean(cert, "certificate", "all_connected");
  pc.allConvex = in.boolean(cert, "certificate", "all_convex");

  const json& parts = in.array(doc, "", "parts");
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string key = PlanReader::index("parts", i);
    const json& pj = parts[i];
    Part part;
    part.index = in.integer(pj, key, "index");
    if (part.index != static_cast<int>(i))
      in.fail(key + ".index", "expected " + std::to_string(i) + " (parts are listed in order)");
    part.rover = in.integer(pj, key, "rover");
    if (part.rover < 0 || part.rover >= rovers)
      in.fail(key + ".rover",
              "expected 0.." + std::to_string(rovers - 1) + ", got " + std::to_string(part.rover));
    for (std::size_t j = 0; j < plan.partition.parts.size(); ++j)
      if (plan.partition.parts[j].rover == part.rover)
        in.fail(key + ".rover", "rover " + std::to_string(part.rover) + " already has part " +
                                    std::to_string(j) + " (one part per rover)");
    part.area = in.number(pj, key, "area_m2");
    part.work = in.number(pj, key, "work_m");
    part.connected = in.boolean(pj, key, "connected");
    part.convex = in.boolean(pj, key, "convex");
    const json& pieces = in.array(pj, key, "pieces");
    if (pieces.empty()) in.fail(key + ".pieces", "a part needs at least one piece");
    for (std::size_t k = 0; k < pieces.size(); ++k)
      part.pieces.push_back(in.polygon(pieces[k], PlanReader::index(key + ".pieces", k)));
    plan.partition.parts.push_back(std::move(part));

    const json& path = in.member(pj, key, "path");
    const std::string pathKey = key + ".path";
    CoveragePath cp;
    cp.length = in.number(path, pathKey, "length_m");
    cp.turns = in.integer(path, pathKey, "turns");
    if (cp.turns < 0) in.fail(pathKey + ".turns", "must be zero or positive");
    cp.heading = in.number(path, pathKey, "heading_rad");
    cp.certificate.maxExcursion = in.number(path, pathKey, "max_excursion_m");
    cp.certificate.coveredFraction = in.number(path, pathKey, "covered_fraction");
    // Plans written before the reach was certified have neither key.
    cp.certificate.reachableFraction = path.contains("reachable_fraction")
                                           ? in.number(path, pathKey, "reachable_fraction")
                                           : std::nan("");
    if (path.contains("left")) cp.certificate.left = in.string(path, pathKey, "left");
    plan.paths.push_back(std::move(cp));
  }

  const json& routes = in.array(doc, "", "routes");
  if (static_cast<int>(routes.size()) != rovers)
    in.fail("routes", "expected one route per rover (" + std::to_string(rovers) + "), got " +
                          std::to_string(routes.size()));
  for (std::size_t i = 0; i < routes.size(); ++i) {
    const std::string key = PlanReader::index("routes", i);
    RoverRoute r;
    r.rover = in.integer(routes[i], key, "rover");
    if (r.rover != static_cast<int>(i))
      in.fail(key + ".rover", "expected " + std::to_string(i) + " (routes are sorted by rover)");
    r.part = in.integer(routes[i], key, "part");
    if (r.part < 0 || r.part >= static_cast<int>(plan.partition.parts.size()))
      in.fail(key + ".part", "no such part: " + std::to_string(r.part));
    if (plan.partition.parts[static_cast<std::size_t>(r.part)].rover != r.rover)
      in.fail(key + ".part",
              "part " + std::to_string(r.part) + " is assigned to rover " +
                  std::to_string(plan.partition.parts[static_cast<std::size_t>(r.part)].rover));
    r.waypoints = in.points(in.member(routes[i], key, "waypoints"), key + ".waypoints");
    // A part's coverage path is its rover's route.
    plan.paths[static_cast<std::size_t>(r.part)].waypoints = r.waypoints;
    plan.routes.push_back(std::move(r));
  }
  return plan;
}

std::string planToGeoJson(const Plan& plan) {
  // With a datum every position is written as [longitude, latitude] (RFC 7946, 7 decimals:
  // about 1 cm); without one in local metres, and the document says so.
  std::optional<LocalTangentPlane> plane;
  if (plan.datum) plane.emplace(*plan.datum);
  auto position = [&](const Vec2& p) {
    if (!plane) return pointJson(p);
    const std::array<double, 2> g = geoJsonPosition(*plane, p);
    return json::array({g[0], g[1]});
  };
  auto positions = [&](const std::vector<Vec2>& points) {
    json a = json::array();
    for (const Vec2& p : points) a.push_back(position(p));
    return a;
  };
  auto ringJson = [&](Ring ring, bool counterClockwise) {
    // Orientation in the local frame; the local tangent plane keeps it (east, north).
    if ((signedArea(ring) > 0.0) != counterClockwise) std::reverse(ring.begin(), ring.end());
    if (!ring.empty()) ring.push_back(ring.front());
    return positions(ring);
  };
  auto polygon = [&](const PolygonWithHoles& p) {
    json rings = json::array();
    rings.push_back(ringJson(p.outer, true));
    for (const Ring& h : p.holes) rings.push_back(ringJson(h, false));
    return rings;
  };

  json features = json::array();
  // The field first: FieldIO reads a FeatureCollection's first Polygon as the field, so
  // plan.geojson loads back as the field it was planned on.
  json fieldProperties = {{"kind", "field"}, {"name", plan.fieldName}};
  if (!plane) fieldProperties["frame"] = "local-metres";
  // The zone's centre in the document's coordinates (longitude, latitude with a datum), its
  // side always in metres, as FieldIO reads it.
  if (plan.zone)
    fieldProperties["zone"] = {{"centre", position(plan.zone->centre)}, {"side", plan.zone->side}};
  features.push_back(
      {{"type", "Feature"},
       {"geometry", {{"type", "Polygon"}, {"coordinates", polygon(plan.fieldRegion)}}},
       {"properties", fieldProperties}});

  for (std::size_t i = 0; i < plan.partition.parts.size(); ++i) {
    const Part& part = plan.partition.parts[i];
    json geometry;
    if (part.pieces.size() == 1) {
      geometry = {{"type", "Polygon"}, {"coordinates", polygon(part.pieces[0])}};
    } else {
      json polygons = json::array();
      for (const PolygonWithHoles& p : part.pieces) polygons.push_back(polygon(p));
      geometry = {{"type", "MultiPolygon"}, {"coordinates", polygons}};
    }
    features.push_back({{"type", "Feature"},
                        {"geometry", geometry},
                        {"properties",
                         {{"kind", "part"},
                          {"part", static_cast<int>(i)},
                          {"rover", part.rover},
                          {"area_m2", numberJson(part.area)},
                          {"work_m", numberJson(part.work)}}}});
  }

  for (std::size_t i = 0; i < plan.paths.size() && i < plan.partition.parts.size(); ++i) {
    const CoveragePath& path = plan.paths[i];
    if (path.waypoints.size() < 2) continue;  // a LineString needs two positions
    features.push_back(
        {{"type", "Feature"},
         {"geometry", {{"type", "LineString"}, {"coordinates", positions(path.waypoints)}}},
         {"properties",
          {{"kind", "path"},
           {"part", static_cast<int>(i)},
           {"rover", plan.partition.parts[i].rover},
           {"length_m", numberJson(path.length)},
           {"turns", path.turns}}}});
  }

  json doc = {{"type", "FeatureCollection"}};
  if (!plane) doc["frame"] = "local-metres";
  doc["features"] = features;
  return doc.dump() + "\n";
}

}  // namespace swarmplan
