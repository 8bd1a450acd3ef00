// plan.json and plan.geojson: exact round trip, the documented keys, rejection of malformed
// input naming the key, and GeoJSON geometry (closed rings, orientation, areas, kinds).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "swarmplan/formats/Export.hpp"
#include "swarmplan/formats/PlanFile.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldGeometry.hpp"
#include "swarmplan/maps/FieldIO.hpp"
#include "swarmplan/planners/plan/Plan.hpp"

namespace swarmplan::test {
namespace {

/// A 10 m x 6 m field (zone at the origin) with one square rock, split into two parts: part 0
/// (rover 1) is the left half, connected; part 1 (rover 0) is two pieces, disconnected, the
/// lower piece having the rock as a hole. Numbers are deliberately not round.
Plan handMadePlan() {
  Plan plan;
  plan.fieldName = "hand-made \"test\" field";
  plan.fieldRegion.outer = {{-5, -3}, {5, -3}, {5, 3}, {-5, 3}};
  plan.fieldRegion.holes = {{{2, -2}, {2, -1}, {3, -1}, {3, -2}}};  // clockwise
  plan.zone = CollectionZone{{0.0, 0.0}, 1.016};
  plan.coverage.pattern = CoveragePattern::SpiralOut;
  plan.coverage.swathWidth = 0.5137;
  plan.coverage.inset = 0.2;
  plan.coverage.heading = 0.1 + 1e-13;
  plan.partition.method = PartitionMethod::Balanced;
  plan.partition.certificate = {true, 3.3e-16, 0.1234567891234, 7.25, false, false};

  Part left;
  left.index = 0;
  left.rover = 1;
  left.pieces = {{{{-5, -3}, {0, -3}, {0, 3}, {-5, 3}}, {}}};
  left.area = 30.0;
  left.work = 71.0 / 3.0;
  left.connected = true;
  left.convex = true;

  Part right;
  right.index = 1;
  right.rover = 0;
  right.pieces = {{{{0, -3}, {5, -3}, {5, 0}, {0, 0}}, {{{2, -2}, {2, -1}, {3, -1}, {3, -2}}}},
                  {{{0, 0}, {5, 0}, {5, 3}, {0, 3}}, {}}};
  right.area = 29.0;
  right.work = std::sqrt(2.0) * 20.0;
  right.connected = false;
  right.convex = false;
  plan.partition.parts = {left, right};

  CoveragePath p0;
  p0.waypoints = {{-4.7, -2.7}, {-4.7, 2.7}, {-4.2, 2.7}, {-4.2, -2.7}, {-3.7, -2.7}};
  p0.length = 5.4 * 2 + 0.5 * 2 + 0.1;
  p0.turns = 4;
  p0.heading = kPi / 2;
  p0.certificate = {0.0, 0.987654321, 0.99, "0.01 m2 (1.0 %) out of reach: test"};
  CoveragePath p1;
  p1.waypoints = {{0.3, -2.7}, {4.7, -2.7}, {4.7, 2.7}, {0.3, 2.7}};
  p1.length = 4.4 * 2 + 5.4;
  p1.turns = 2;
  p1.heading = 0.0;
  p1.certificate = {1e-9, 0.5, 0.75, ""};
  plan.paths = {p0, p1};

  plan.routes = {{0, 1, p1.waypoints}, {1, 0, p0.waypoints}};
  return plan;
}

}  // namespace
}  // namespace swarmplan::test

namespace swarmplan::test {
namespace {

using nlohmann::json;

void expectSamePolygon(const PolygonWithHoles& a, const PolygonWithHoles& b) {
  ASSERT_EQ(a.outer.size(), b.outer.size());
  for (std::size_t i = 0; i < a.outer.size(); ++i) EXPECT_EQ(a.outer[i], b.outer[i]);
  ASSERT_EQ(a.holes.size(), b.holes.size());
  for (std::size_t h = 0; h < a.holes.size(); ++h) {
    ASSERT_EQ(a.holes[h].size(), b.holes[h].size());
    for (std::size_t i = 0; i < a.holes[h].size(); ++i) EXPECT_EQ(a.holes[h][i], b.holes[h][i]);
  }
}

// Exact (bit-for-bit) equality of every member.
void expectSamePlan(const Plan& a, const Plan& b) {
  EXPECT_EQ(a.fieldName, b.fieldName);
  expectSamePolygon(a.fieldRegion, b.fieldRegion);
  ASSERT_EQ(a.zone.has_value(), b.zone.has_value());
  if (a.zone) {
    EXPECT_EQ(a.zone->centre, b.zone->centre);
    EXPECT_EQ(a.zone->side, b.zone->side);
  }
  ASSERT_EQ(a.datum.has_value(), b.datum.has_value());
  if (a.datum) {
    EXPECT_EQ(a.datum->latitude, b.datum->latitude);
    EXPECT_EQ(a.datum->longitude, b.datum->longitude);
    EXPECT_EQ(a.datum->altitude, b.datum->altitude);
  }
  EXPECT_EQ(a.coverage.pattern, b.coverage.pattern);
  EXPECT_EQ(a.coverage.swathWidth, b.coverage.swathWidth);
  EXPECT_EQ(a.coverage.inset, b.coverage.inset);
  EXPECT_EQ(a.coverage.heading, b.coverage.heading);
  EXPECT_EQ(a.partition.method, b.partition.method);
  const PartitionCertificate& ca = a.partition.certificate;
  const PartitionCertificate& cb = b.partition.certificate;
  EXPECT_EQ(ca.disjoint, cb.disjoint);
  EXPECT_EQ(ca.unionRelativeError, cb.unionRelativeError);
  EXPECT_EQ(ca.areaImbalancePercent, cb.areaImbalancePercent);
  EXPECT_EQ(ca.workImbalancePercent, cb.workImbalancePercent);
  EXPECT_EQ(ca.allConnected, cb.allConnected);
  EXPECT_EQ(ca.allConvex, cb.allConvex);
  ASSERT_EQ(a.partition.parts.size(), b.partition.parts.size());
  for (std::size_t i = 0; i < a.partition.parts.size(); ++i) {
    const Part& pa = a.partition.parts[i];
    const Part& pb = b.partition.parts[i];
    EXPECT_EQ(pa.index, pb.index);
    EXPECT_EQ(pa.rover, pb.rover);
    EXPECT_EQ(pa.area, pb.area);
    EXPECT_EQ(pa.work, pb.work);
    EXPECT_EQ(pa.connected, pb.connected);
    EXPECT_EQ(pa.convex, pb.convex);
    ASSERT_EQ(pa.pieces.size(), pb.pieces.size());
    for (std::size_t k = 0; k < pa.pieces.size(); ++k)
      expectSamePolygon(pa.pieces[k], pb.pieces[k]);
  }
  ASSERT_EQ(a.paths.size(), b.paths.size());
  for (std::size_t i = 0; i < a.paths.size(); ++i) {
    const CoveragePath& pa = a.paths[i];
    const CoveragePath& pb = b.paths[i];
    ASSERT_EQ(pa.waypoints.size(), pb.waypoints.size());
    for (std::size_t k = 0; k < pa.waypoints.size(); ++k)
      EXPECT_EQ(pa.waypoints[k], pb.waypoints[k]);
    EXPECT_EQ(pa.length, pb.length);
    EXPECT_EQ(pa.turns, pb.turns);
    EXPECT_EQ(pa.heading, pb.heading);
    EXPECT_EQ(pa.certificate.maxExcursion, pb.certificate.maxExcursion);
    EXPECT_EQ(pa.certificate.coveredFraction, pb.certificate.coveredFraction);
  }
  ASSERT_EQ(a.routes.size(), b.routes.size());
  for (std::size_t i = 0; i < a.routes.size(); ++i) {
    EXPECT_EQ(a.routes[i].rover, b.routes[i].rover);
    EXPECT_EQ(a.routes[i].part, b.routes[i].part);
    ASSERT_EQ(a.routes[i].waypoints.size(), b.routes[i].waypoints.size());
    for (std::size_t k = 0; k < a.routes[i].waypoints.size(); ++k)
      EXPECT_EQ(a.routes[i].waypoints[k], b.routes[i].waypoints[k]);
  }
}

TEST(PlanJson, RoundTripIsExact) {
  const Plan plan = handMadePlan();
  const std::string text = planToJson(plan);
  const Plan back = planFromJson(text, "mem.json");
  expectSamePlan(plan, back);
  // Writing what was read gives the same bytes: nothing is lost or reordered.
  EXPECT_EQ(planToJson(back), text);
}

// Found with tests/fuzz (the same out_of_range as FieldIO's): a number too large for a double
// in plan.json is bad input, not an internal error.
TEST(PlanJson, ANumberTooLargeForADoubleIsAnInputError) {
  std::string text = planToJson(handMadePlan());
  text.replace(text.find("\"version\": 1"), 12, "\"version\": 1e999");
  try {
    (void)planFromJson(text, "big.json");
    ADD_FAILURE() << "no error for 1e999";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("big.json: not valid JSON"), std::string::npos)
        << e.what();
  }
}

TEST(PlanJson, EmptyHeadingRoundTripsAsNull) {
  Plan plan = handMadePlan();
  plan.coverage.heading.reset();
  plan.coverage.pattern = CoveragePattern::Lawnmower;
  plan.partition.method = PartitionMethod::Strips;
  const std::string text = planToJson(plan);
  EXPECT_TRUE(json::parse(text)["coverage"]["heading_rad"].is_null());
  expectSamePlan(plan, planFromJson(text, "mem.json"));
}

TEST(PlanJson, HasTheDocumentedKeysAndUnits) {
  const Plan plan = handMadePlan();
  const json doc = json::parse(planToJson(plan));
  EXPECT_EQ(doc.at("format"), "swarmplan-plan");
  EXPECT_EQ(doc.at("version"), 1);
  EXPECT_EQ(doc.at("frame"), "field ENU metres, origin at the zone centre");
  EXPECT_EQ(doc.at("method"), toString(PartitionMethod::Balanced));
  EXPECT_EQ(doc.at("rovers"), 2);
  EXPECT_EQ(doc.at("field").at("outer").size(), 4u);  // rings are open in plan.json
  EXPECT_EQ(doc.at("field").at("zone").at("side"), 1.016);
  EXPECT_EQ(doc.at("coverage").at("swath_m"), 0.5137);
  EXPECT_EQ(doc.at("certificate").at("area_imbalance_percent"), 0.1234567891234);
  for (const char* key : {"disjoint", "union_relative_error", "area_imbalance_percent",
                          "work_imbalance_percent", "all_connected", "all_convex"})
    EXPECT_TRUE(doc.at("certificate").contains(key)) << key;
  ASSERT_EQ(doc.at("parts").size(), 2u);
  const json& p1 = doc.at("parts").at(1);
  EXPECT_EQ(p1.at("rover"), 0);
  EXPECT_EQ(p1.at("pieces").size(), 2u);
  EXPECT_EQ(p1.at("pieces").at(0).at("holes").size(), 1u);
  EXPECT_FALSE(p1.at("connected").get<bool>());
  for (const char* key :
       {"length_m", "turns", "heading_rad", "max_excursion_m", "covered_fraction"})
    EXPECT_TRUE(p1.at("path").contains(key)) << key;
  ASSERT_EQ(doc.at("routes").size(), 2u);
  EXPECT_EQ(doc.at("routes").at(0).at("rover"), 0);
  EXPECT_EQ(doc.at("routes").at(0).at("part"), 1);
  EXPECT_EQ(doc.at("routes").at(0).at("waypoints").at(1), json::array({4.7, -2.7}));
}

struct Mutation {
  std::string name;
  std::string expectedKey;  ///< must appear in the error message
  std::function<void(json&)> apply;
};

TEST(PlanJson, MalformedInputIsRejectedNamingTheKey) {
  const json good = json::parse(planToJson(handMadePlan()));
  const std::vector<Mutation> mutations = {
      {"no format", "format", [](json& d) { d.erase("format"); }},
      {"wrong format", "format", [](json& d) { d["format"] = "qgc-plan"; }},
      {"future version", "version", [](json& d) { d["version"] = 2; }},
      {"version as text", "version", [](json& d) { d["version"] = "1"; }},
      {"no field", "field", [](json& d) { d.erase("field"); }},
      {"field name not text", "field.name", [](json& d) { d["field"]["name"] = 3; }},
      {"short outer ring", "field.outer",
       [](json& d) { d["field"]["outer"] = json::parse("[[0,0],[1,1]]"); }},
      {"bow-tie outer ring", "field",
       [](json& d) { d["field"]["outer"] = json::parse("[[-5,-3],[5,3],[5,-3],[-5,3]]"); }},
      {"hole outside", "field",
       [](json& d) { d["field"]["holes"][0] = json::parse("[[20,20],[20,21],[21,21],[21,20]]"); }},
      {"point with three numbers", "field.holes[0][2]",
       [](json& d) {
         d["field"]["holes"][0][2] = json::array({1, 2, 3});
       }},
      {"zone side text", "field.zone.side", [](json& d) { d["field"]["zone"]["side"] = "1"; }},
      {"unknown method", "method", [](json& d) { d["method"] = "zigzag"; }},
      {"zero rovers", "rovers", [](json& d) { d["rovers"] = 0; }},
      {"fractional rovers", "rovers", [](json& d) { d["rovers"] = 1.5; }},
      {"unknown pattern", "coverage.pattern", [](json& d) { d["coverage"]["pattern"] = "zigzag"; }},
      {"negative swath", "coverage.swath_m", [](json& d) { d["coverage"]["swath_m"] = -0.5; }},
      {"heading as text", "coverage.heading_rad",
       [](json& d) { d["coverage"]["heading_rad"] = "north"; }},
      {"no certificate flag", "certificate.disjoint",
       [](json& d) { d["certificate"].erase("disjoint"); }},
      {"parts not an array", "parts", [](json& d) { d["parts"] = json::object(); }},
      {"part index out of order", "parts[1].index", [](json& d) { d["parts"][1]["index"] = 5; }},
      {"part rover out of range", "parts[0].rover", [](json& d) { d["parts"][0]["rover"] = 2; }},
      {"part rover as text", "parts[1].rover", [](json& d) { d["parts"][1]["rover"] = "0"; }},
      {"two parts for one rover", "parts[1].rover",
       [](json& d) { d["parts"][1]["rover"] = d["parts"][0]["rover"]; }},
      {"piece outer missing", "parts[1].pieces[1].outer",
       [](json& d) { d["parts"][1]["pieces"][1].erase("outer"); }},
      {"no pieces", "parts[0].pieces", [](json& d) { d["parts"][0]["pieces"] = json::array(); }},
      {"negative turns", "parts[0].path.turns",
       [](json& d) { d["parts"][0]["path"]["turns"] = -1; }},
      {"path missing", "parts[0].path", [](json& d) { d["parts"][0].erase("path"); }},
      {"route missing", "routes", [](json& d) { d["routes"].erase(1); }},
      {"routes unsorted", "routes[0].rover",
       [](json& d) { std::swap(d["routes"][0], d["routes"][1]); }},
      {"route to no part", "routes[1].part", [](json& d) { d["routes"][1]["part"] = 7; }},
      {"route to another's part", "routes[1].part", [](json& d) { d["routes"][1]["part"] = 1; }},
      {"waypoint malformed", "routes[0].waypoints[3]",
       [](json& d) { d["routes"][0]["waypoints"][3] = json::array({1}); }},
  };
  // The unchanged document is accepted, so each failure below is the mutation's doing.
  EXPECT_NO_THROW((void)planFromJson(good.dump(), "good.json"));
  for (const Mutation& m : mutations) {
    json doc = good;
    m.apply(doc);
    try {
      (void)planFromJson(doc.dump(), "bad.json");
      ADD_FAILURE() << m.name << ": accepted";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("bad.json"), std::string::npos) << m.name << ": " << message;
      EXPECT_NE(message.find("'" + m.expectedKey), std::string::npos) << m.name << ": " << message;
    }
  }
}

TEST(PlanJson, TextThatIsNotAPlanIsRejected) {
  EXPECT_THROW((void)planFromJson("{\"format\": ", "cut.json"), InputError);
  EXPECT_THROW((void)planFromJson("[1, 2]", "array.json"), InputError);
  EXPECT_THROW((void)planFromJson("", "empty.json"), InputError);
}

// Area of a closed GeoJSON ring (first == last), signed: positive counter-clockwise.
double geoRingArea(const json& ring) {
  double a = 0.0;
  for (std::size_t i = 0; i + 1 < ring.size(); ++i)
    a += ring[i][0].get<double>() * ring[i + 1][1].get<double>() -
         ring[i + 1][0].get<double>() * ring[i][1].get<double>();
  return 0.5 * a;
}

// Checks RFC 7946 ring rules for one Polygon's coordinates and returns its free area.
double checkGeoPolygon(const json& rings, const std::string& what) {
  EXPECT_GE(rings.size(), 1u) << what;
  double free = 0.0;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const json& ring = rings[r];
    EXPECT_GE(ring.size(), 4u) << what;
    EXPECT_EQ(ring.front(), ring.back()) << what << " ring " << r << " is not closed";
    const double a = geoRingArea(ring);
    if (r == 0) {
      EXPECT_GT(a, 0.0) << what << ": outer ring not counter-clockwise";
    } else {
      EXPECT_LT(a, 0.0) << what << ": hole " << r << " not clockwise";
    }
    free += a;
  }
  return free;
}

TEST(PlanGeoJson, OneFeaturePerPartAndPathWithKindsAndRovers) {
  const Plan plan = handMadePlan();
  const json doc = json::parse(planToGeoJson(plan));
  EXPECT_EQ(doc.at("type"), "FeatureCollection");
  int parts = 0;
  int paths = 0;
  for (const json& f : doc.at("features")) {
    EXPECT_EQ(f.at("type"), "Feature");
    const json& props = f.at("properties");
    const std::string kind = props.at("kind");
    if (kind == "part") {
      ++parts;
      const int index = props.at("part");
      const Part& part = plan.partition.parts.at(static_cast<std::size_t>(index));
      EXPECT_TRUE(props.at("rover").is_number_integer());
      EXPECT_EQ(props.at("rover"), part.rover);
      const json& g = f.at("geometry");
      double free = 0.0;
      if (part.connected) {
        ASSERT_EQ(g.at("type"), "Polygon");
        free = checkGeoPolygon(g.at("coordinates"), "part " + std::to_string(index));
      } else {
        ASSERT_EQ(g.at("type"), "MultiPolygon");
        EXPECT_EQ(g.at("coordinates").size(), part.pieces.size());
        for (const json& poly : g.at("coordinates"))
          free += checkGeoPolygon(poly, "part " + std::to_string(index));
      }
      EXPECT_NEAR(free, part.area, 1e-9) << "part " << index;
    } else if (kind == "path") {
      ++paths;
      const int index = props.at("part");
      EXPECT_EQ(props.at("rover"), plan.partition.parts.at(static_cast<std::size_t>(index)).rover);
      const json& g = f.at("geometry");
      ASSERT_EQ(g.at("type"), "LineString");
      const auto& wp = plan.paths.at(static_cast<std::size_t>(index)).waypoints;
      ASSERT_EQ(g.at("coordinates").size(), wp.size());
      for (std::size_t i = 0; i < wp.size(); ++i) {
        EXPECT_EQ(g["coordinates"][i][0], wp[i].x());
        EXPECT_EQ(g["coordinates"][i][1], wp[i].y());
      }
    } else {
      EXPECT_EQ(kind, "field");
    }
  }
  EXPECT_EQ(parts, 2);
  EXPECT_EQ(paths, 2);
}

TEST(PlanGeoJson, RingsAreClosedAndOrientedWhateverTheInputOrientation) {
  Plan plan = handMadePlan();
  // Clockwise outer rings and counter-clockwise holes in the input.
  for (Part& part : plan.partition.parts)
    for (PolygonWithHoles& piece : part.pieces) {
      std::reverse(piece.outer.begin(), piece.outer.end());
      for (Ring& h : piece.holes) std::reverse(h.begin(), h.end());
    }
  const json doc = json::parse(planToGeoJson(plan));
  for (const json& f : doc.at("features")) {
    const json& g = f.at("geometry");
    if (g.at("type") == "Polygon")
      (void)checkGeoPolygon(g.at("coordinates"), f.dump().substr(0, 60));
    if (g.at("type") == "MultiPolygon")
      for (const json& poly : g.at("coordinates")) (void)checkGeoPolygon(poly, "multipolygon");
  }
}

TEST(PlanGeoJson, LoadsBackAsTheFieldItWasPlannedOn) {
  const Plan plan = handMadePlan();
  const Field field = parseGeoJsonField(planToGeoJson(plan), "plan.geojson");
  EXPECT_NEAR(field.area(), 59.0, 1e-9);  // 10 x 6 minus the 1 m^2 rock
  EXPECT_EQ(field.holes().size(), 1u);
  EXPECT_EQ(field.zone().side, 1.016);
}

TEST(PlanJson, ADatumAndNoZoneRoundTrip) {
  Plan plan = handMadePlan();
  plan.zone.reset();
  plan.datum = Datum{35.08443211, -106.65045678, 1587.25};
  const std::string text = planToJson(plan);
  const json doc = json::parse(text);
  EXPECT_TRUE(doc.at("field").at("zone").is_null());
  EXPECT_EQ(doc.at("field").at("datum").at("latitude"), 35.08443211);
  const Plan back = planFromJson(text, "mem.json");
  expectSamePlan(plan, back);
  EXPECT_EQ(planToJson(back), text);
  // A datum out of range is refused naming the key.
  json bad = doc;
  bad["field"]["datum"]["latitude"] = 91.0;
  try {
    (void)planFromJson(bad.dump(), "bad.json");
    ADD_FAILURE() << "accepted latitude 91";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("field.datum"), std::string::npos) << e.what();
  }
}

TEST(PlanGeoJson, WithADatumItIsWgs84AndLandsOnThePlan) {
  Plan plan = handMadePlan();
  plan.datum = Datum{35.0844, -106.6504, 1587.0};
  const json doc = json::parse(planToGeoJson(plan));
  EXPECT_FALSE(doc.contains("frame"));  // RFC 7946: WGS84, no crs, no frame of ours
  const LocalTangentPlane plane(*plan.datum);
  int positions = 0;
  for (const json& f : doc.at("features")) {
    if (f.at("properties").at("kind") != "path") continue;
    const int part = f.at("properties").at("part");
    const std::vector<Vec2>& wps = plan.paths.at(static_cast<std::size_t>(part)).waypoints;
    const json& coords = f.at("geometry").at("coordinates");
    ASSERT_EQ(coords.size(), wps.size());
    for (std::size_t i = 0; i < wps.size(); ++i) {
      const double lon = coords[i][0], lat = coords[i][1];
      EXPECT_NEAR(lat, 35.0844, 1e-3);
      EXPECT_NEAR(lon, -106.6504, 1e-3);
      // 7 decimals: within about a centimetre of the waypoint.
      EXPECT_LT((plane.toLocal({lat, lon, 0.0}) - wps[i]).norm(), 0.015);
      ++positions;
    }
  }
  EXPECT_GT(positions, 0);
  // Read back as a field (WGS84, the default of a file) about the same datum, it is the
  // plan's field within the 7 decimals.
  const FieldGeometry g = parseGeoJsonGeometry(planToGeoJson(plan), "p", "", FieldCrs::Wgs84);
  EXPECT_EQ(g.crs, FieldCrs::Wgs84);
  ASSERT_EQ(g.region.outer.size(), plan.fieldRegion.outer.size());
  ASSERT_TRUE(g.zone);
  EXPECT_LT(plane.toLocal({g.zone->centre.y(), g.zone->centre.x(), 0.0}).norm(), 0.015);
}

TEST(PlanGeoJson, WithoutADatumItSaysLocalMetres) {
  const json doc = json::parse(planToGeoJson(handMadePlan()));
  EXPECT_EQ(doc.at("frame"), "local-metres");
  EXPECT_EQ(doc.at("features").at(0).at("properties").at("frame"), "local-metres");
}

}  // namespace
}  // namespace swarmplan::test
