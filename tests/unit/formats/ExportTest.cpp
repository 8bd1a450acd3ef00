// Plan exporters (docs/EXPORT.md): every format reads back to the waypoints it was given
// (exactly in local metres, within the format's precision through the datum), golden files
// for a small fixed plan, the format rules (RFC 7946 orientation and precision, QGC and WPL
// fields, nav_msgs/Path orientation), datum and --rover errors.
//
// The golden files are regenerated only on purpose:
//   SWARMPLAN_UPDATE_GOLDEN=1 build/tests/unit/test_planners --gtest_filter='ExportGolden.*'
// then review `git diff tests/unit/formats/golden`.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <string>

#include "swarmplan/formats/Export.hpp"
#include "swarmplan/maps/Errors.hpp"

#ifndef SWARMPLAN_GOLDEN_DIR
#error "SWARMPLAN_GOLDEN_DIR must name tests/unit/formats/golden"
#endif

namespace swarmplan::test {
namespace {

using nlohmann::json;

// The University of New Mexico (Albuquerque), where the Swarmathon finals were held.
const Datum kDatum{35.0844, -106.6504, 1587.0};

/// A 12 m x 8 m field with one rock, two rovers: rover 0 covers the east part (route of five
/// waypoints, part 1), rover 1 the west part (four waypoints, part 0). Coordinates are
/// deliberately not round.
Plan smallPlan() {
  Plan plan;
  plan.fieldName = "export <test> & field";
  plan.fieldRegion.outer = {{-6, -4}, {6, -4}, {6, 4}, {-6, 4}};
  plan.fieldRegion.holes = {{{2.5, -1.5}, {2.5, -0.5}, {3.5, -0.5}, {3.5, -1.5}}};
  plan.zone = CollectionZone{{0.0, 0.0}, 1.0};
  Part west;
  west.index = 0;
  west.rover = 1;
  west.pieces = {{{{-6, -4}, {0, -4}, {0, 4}, {-6, 4}}, {}}};
  west.area = 48.0;
  west.connected = true;
  west.convex = true;
  Part east;
  east.index = 1;
  east.rover = 0;
  east.pieces = {{{{0, -4}, {6, -4}, {6, 4}, {0, 4}}, {plan.fieldRegion.holes[0]}}};
  east.area = 47.0;
  east.connected = true;
  plan.partition.parts = {west, east};
  plan.routes = {
      {0, 1, {{0.7312, -3.6}, {5.6, -3.6}, {5.6, 3.6}, {0.7312, 3.6}, {0.7312, 0.123456789}}},
      {1, 0, {{-0.4, 3.6}, {-5.6, 3.6}, {-5.6, -3.6}, {-0.4, -3.6}}}};
  return plan;
}

ExportOptions withDatum(std::optional<double> speed = std::nullopt) {
  ExportOptions o;
  o.datum = kDatum;
  o.speed = speed;
  return o;
}

double maxDistance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    worst = std::max(worst, (a[i] - b[i]).norm());
  return worst;
}

// 7 decimals of a degree: at most half a unit of the last place in latitude and in longitude
// (longitude degrees are shorter by cos(lat)); WGS84 metres per degree of latitude < 111,700.
const double kSevenDecimalsBound = 0.5e-7 * 111700.0 * std::sqrt(2.0);

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// ---------------------------------------------------------------------------------------------
// Round trips

TEST(ExportRoundTrip, LocalFormatsReadBackBitForBit) {
  const Plan plan = smallPlan();
  for (ExportFormat format : {ExportFormat::Csv, ExportFormat::RosPath}) {
    for (const RoverRoute& route : plan.routes) {
      const std::string text = exportPlan(plan, format, {route.rover}, {});
      const ExportedPlan back = readExport(text, format, std::nullopt, "test");
      ASSERT_EQ(back.routes.size(), 1u) << toString(format);
      ASSERT_EQ(back.routes[0].waypoints.size(), route.waypoints.size());
      for (std::size_t i = 0; i < route.waypoints.size(); ++i)
        EXPECT_EQ(back.routes[0].waypoints[i], route.waypoints[i]) << toString(format) << " " << i;
    }
  }
}

TEST(ExportRoundTrip, CsvHoldsEveryRoverWithRoverAndPart) {
  const Plan plan = smallPlan();
  const ExportedPlan back =
      readExport(exportPlan(plan, ExportFormat::Csv, {1, 0}, {}), ExportFormat::Csv, {}, "test");
  ASSERT_EQ(back.routes.size(), 2u);
  EXPECT_EQ(back.routes[0].rover, 1);
  EXPECT_EQ(back.routes[0].part, 0);
  EXPECT_EQ(back.routes[1].rover, 0);
  EXPECT_EQ(back.routes[1].part, 1);
  EXPECT_EQ(maxDistance(back.routes[1].waypoints, plan.routes[0].waypoints), 0.0);
}

TEST(ExportRoundTrip, GeographicFormatsReadBackWithinAMillimetre) {
  const Plan plan = smallPlan();
  for (ExportFormat format : {ExportFormat::QgcPlan, ExportFormat::QgcWpl, ExportFormat::Kml}) {
    for (const RoverRoute& route : plan.routes) {
      const std::string text = exportPlan(plan, format, {route.rover}, withDatum(0.8));
      const ExportedPlan back = readExport(text, format, kDatum, "test");
      ASSERT_EQ(back.routes.size(), 1u) << toString(format);
      EXPECT_LT(maxDistance(back.routes[0].waypoints, route.waypoints), 1e-3) << toString(format);
    }
  }
}

// The out_of_range that tests/fuzz found in the field reader, in the readers of QGC .plan and
// GeoJSON exports: a number too large for a double is bad input, not an internal error.
TEST(ExportRoundTrip, ANumberTooLargeForADoubleIsAnInputError) {
  for (ExportFormat format : {ExportFormat::QgcPlan, ExportFormat::GeoJson}) {
    try {
      (void)readExport(R"({"fileType": "Plan", "version": 1e999})", format, kDatum, "big");
      ADD_FAILURE() << "no error for 1e999 in " << toString(format);
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos) << e.what();
    }
  }
}

TEST(ExportRoundTrip, GeoJsonWithDatumReadsBackWithinItsSevenDecimals) {
  const Plan plan = smallPlan();
  const std::string text = exportPlan(plan, ExportFormat::GeoJson, {0, 1}, withDatum());
  const ExportedPlan back = readExport(text, ExportFormat::GeoJson, kDatum, "test");
  ASSERT_EQ(back.routes.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(back.routes[k].rover, plan.routes[k].rover);
    EXPECT_EQ(back.routes[k].part, plan.routes[k].part);
    EXPECT_LT(maxDistance(back.routes[k].waypoints, plan.routes[k].waypoints), kSevenDecimalsBound);
  }
  // Without the datum a geographic file cannot be read back into metres.
  EXPECT_THROW((void)readExport(text, ExportFormat::GeoJson, std::nullopt, "test"), InputError);
}

TEST(ExportRoundTrip, GeoJsonWithoutDatumIsLocalMetresAndSaysSo) {
  const Plan plan = smallPlan();
  const std::string text = exportPlan(plan, ExportFormat::GeoJson, {0, 1}, {});
  const json root = json::parse(text);
  for (const json& f : root["features"])
    EXPECT_NE(f["properties"]["frame"].get<std::string>().find("local ENU metres"),
              std::string::npos);
  const ExportedPlan back = readExport(text, ExportFormat::GeoJson, std::nullopt, "test");
  ASSERT_EQ(back.routes.size(), 2u);
  EXPECT_LT(maxDistance(back.routes[0].waypoints, plan.routes[0].waypoints), 1e-7);
}

TEST(ExportRoundTrip, TheDatumIsTheFieldOrigin) {
  const LocalTangentPlane plane(kDatum);
  const GeoPoint origin = plane.toGeographic({0.0, 0.0});
  EXPECT_NEAR(origin.latitude, kDatum.latitude, 1e-12);
  EXPECT_NEAR(origin.longitude, kDatum.longitude, 1e-12);
  EXPECT_NEAR(origin.altitude, kDatum.altitude, 1e-9);
  // East is +longitude, north is +latitude; 100 m north is about 100 / 110,950 degrees here.
  const GeoPoint north = plane.toGeographic({0.0, 100.0});
  const GeoPoint east = plane.toGeographic({100.0, 0.0});
  EXPECT_NEAR(north.latitude - kDatum.latitude, 100.0 / 110950.0, 2e-6);
  EXPECT_GT(east.longitude, kDatum.longitude);
  EXPECT_NEAR(north.longitude, kDatum.longitude, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Format rules

TEST(ExportGeoJson, Rfc7946OrientationPrecisionAndNoCrs) {
  const Plan plan = smallPlan();
  const std::string text = exportPlan(plan, ExportFormat::GeoJson, {0, 1}, withDatum());
  EXPECT_EQ(text.find("\"crs\""), std::string::npos);
  // No number with more than 7 decimals.
  EXPECT_FALSE(std::regex_search(text, std::regex(R"(\.[0-9]{8,})")));
  const json root = json::parse(text);
  int parts = 0;
  int routes = 0;
  for (const json& f : root["features"]) {
    const std::string kind = f["properties"]["kind"];
    parts += kind == "part";
    routes += kind == "route";
    if (f["geometry"]["type"] != "Polygon") continue;
    const json& rings = f["geometry"]["coordinates"];
    for (std::size_t r = 0; r < rings.size(); ++r) {
      Ring ring;
      for (const json& p : rings[r]) ring.emplace_back(p[0].get<double>(), p[1].get<double>());
      ASSERT_GE(ring.size(), 4u);
      EXPECT_EQ(ring.front(), ring.back()) << "closed ring";
      ring.pop_back();
      // [lon, lat]: near the datum, not swapped.
      EXPECT_NEAR(ring[0].x(), kDatum.longitude, 1e-3);
      EXPECT_NEAR(ring[0].y(), kDatum.latitude, 1e-3);
      if (r == 0) {
        EXPECT_GT(signedArea(ring), 0.0) << kind << ": outer counter-clockwise";
      } else {
        EXPECT_LT(signedArea(ring), 0.0) << kind << ": hole clockwise";
      }
    }
  }
  EXPECT_EQ(parts, 2);
  EXPECT_EQ(routes, 2);
}

TEST(ExportQgcPlan, GroundRoverArduPilotFenceHomeAndSpeed) {
  const Plan plan = smallPlan();
  const json root = json::parse(exportPlan(plan, ExportFormat::QgcPlan, {1}, withDatum(0.6)));
  EXPECT_EQ(root["fileType"], "Plan");
  EXPECT_EQ(root["version"], 1);
  const json& mission = root["mission"];
  EXPECT_EQ(mission["vehicleType"], 10);
  EXPECT_EQ(mission["firmwareType"], 3);
  EXPECT_EQ(mission["cruiseSpeed"], 0.6);
  EXPECT_EQ(mission["plannedHomePosition"],
            json::array({kDatum.latitude, kDatum.longitude, kDatum.altitude}));
  const json& items = mission["items"];
  ASSERT_EQ(items.size(), 1 + plan.routes[1].waypoints.size());
  EXPECT_EQ(items[0]["command"], 178);
  EXPECT_EQ(items[0]["params"][1], 0.6);
  for (std::size_t i = 1; i < items.size(); ++i) {
    EXPECT_EQ(items[i]["type"], "SimpleItem");
    EXPECT_EQ(items[i]["command"], 16);
    EXPECT_EQ(items[i]["frame"], 3);
    EXPECT_EQ(items[i]["doJumpId"], static_cast<int>(i) + 1);
  }
  const json& fence = root["geoFence"]["polygons"];
  ASSERT_EQ(fence.size(), 2u);  // the wall line (inclusion) and the rock (exclusion)
  EXPECT_EQ(fence[0]["inclusion"], true);
  EXPECT_EQ(fence[0]["polygon"].size(), plan.fieldRegion.outer.size());
  EXPECT_EQ(fence[1]["inclusion"], false);
  // Without --speed: no speed item, the planned cruise speed.
  const json plain = json::parse(exportPlan(plan, ExportFormat::QgcPlan, {1}, withDatum()));
  EXPECT_EQ(plain["mission"]["items"].size(), plan.routes[1].waypoints.size());
  EXPECT_EQ(plain["mission"]["cruiseSpeed"], ExportOptions{}.plannedSpeed);
}

TEST(ExportQgcWpl, HomeFirstThenWaypointsLatBeforeLon) {
  const Plan plan = smallPlan();
  const std::string text = exportPlan(plan, ExportFormat::QgcWpl, {0}, withDatum(1.25));
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "QGC WPL 110");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::string item;
    std::istringstream fields(line);
    while (std::getline(fields, item, '\t')) f.push_back(item);
    ASSERT_EQ(f.size(), 12u) << line;
    rows.push_back(f);
  }
  ASSERT_EQ(rows.size(), 2 + plan.routes[0].waypoints.size());
  EXPECT_EQ(rows[0][0], "0");
  EXPECT_EQ(rows[0][2], "0");  // home: frame 0
  EXPECT_EQ(rows[0][3], "16");
  EXPECT_NEAR(std::stod(rows[0][8]), kDatum.latitude, 1e-9);
  EXPECT_NEAR(std::stod(rows[0][9]), kDatum.longitude, 1e-9);
  EXPECT_EQ(rows[1][3], "178");  // DO_CHANGE_SPEED, param2 m/s
  EXPECT_EQ(rows[1][5], "1.25");
  for (std::size_t i = 2; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][0], std::to_string(i));
    EXPECT_EQ(rows[i][2], "3");
    EXPECT_EQ(rows[i][3], "16");
    EXPECT_NEAR(std::stod(rows[i][8]), kDatum.latitude, 1e-3);  // latitude first
    EXPECT_NEAR(std::stod(rows[i][9]), kDatum.longitude, 1e-3);
  }
  const ExportedPlan back = readExport(text, ExportFormat::QgcWpl, kDatum, "test");
  ASSERT_TRUE(back.speed.has_value());
  EXPECT_EQ(*back.speed, 1.25);
  ASSERT_TRUE(back.home.has_value());
  EXPECT_EQ(back.home->altitude, kDatum.altitude);
}

TEST(ExportRosPath, FrameMapAndOrientationAlongTheRoute) {
  const Plan plan = smallPlan();
  const std::string text = exportPlan(plan, ExportFormat::RosPath, {0}, {});
  EXPECT_NE(text.find("frame_id: \"map\""), std::string::npos);
  // Each pose's quaternion is a yaw about z that points at the next waypoint.
  std::regex quaternion(R"(orientation:\n\s+x: 0\.0\n\s+y: 0\.0\n\s+z: (\S+)\n\s+w: (\S+))");
  const auto& w = plan.routes[0].waypoints;
  std::size_t i = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), quaternion);
       it != std::sregex_iterator(); ++it, ++i) {
    const double yaw = 2.0 * std::atan2(std::stod((*it)[1]), std::stod((*it)[2]));
    const std::size_t a = i + 1 < w.size() ? i : i - 1;
    const Vec2 leg = w[a + 1] - w[a];
    EXPECT_NEAR(std::remainder(yaw - std::atan2(leg.y(), leg.x()), 2 * kPi), 0.0, 1e-12) << i;
  }
  EXPECT_EQ(i, w.size());
}

TEST(ExportKml, Kml22LonLatAltCoordinates) {
  const Plan plan = smallPlan();
  const std::string text = exportPlan(plan, ExportFormat::Kml, {0, 1}, withDatum());
  EXPECT_NE(text.find("xmlns=\"http://www.opengis.net/kml/2.2\""), std::string::npos);
  EXPECT_NE(text.find("export &lt;test&gt; &amp; field"), std::string::npos);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, std::regex(R"(<coordinates>([-0-9.]+),([-0-9.]+),0)")));
  EXPECT_NEAR(std::stod(m[1]), kDatum.longitude, 1e-3);  // longitude first
  EXPECT_NEAR(std::stod(m[2]), kDatum.latitude, 1e-3);
  const ExportedPlan back = readExport(text, ExportFormat::Kml, kDatum, "test");
  ASSERT_EQ(back.routes.size(), 2u);
  EXPECT_EQ(back.routes[0].rover, 0);
  EXPECT_EQ(back.routes[1].part, 0);
}

// ---------------------------------------------------------------------------------------------
// Rover selection and errors

TEST(ExportSelection, OnlyTheSelectedRoversAreWritten) {
  const Plan plan = smallPlan();
  const ExportedPlan one =
      readExport(exportPlan(plan, ExportFormat::GeoJson, {1}, {}), ExportFormat::GeoJson, {}, "t");
  ASSERT_EQ(one.routes.size(), 1u);
  EXPECT_EQ(one.routes[0].rover, 1);
  const json root = json::parse(exportPlan(plan, ExportFormat::GeoJson, {1}, {}));
  for (const json& f : root["features"]) {
    if (f["properties"]["kind"] == "part") {
      EXPECT_EQ(f["properties"]["rover"], 1);
    }
  }
  const ExportedPlan wpl = readExport(exportPlan(plan, ExportFormat::QgcWpl, {1}, withDatum()),
                                      ExportFormat::QgcWpl, kDatum, "t");
  EXPECT_LT(maxDistance(wpl.routes[0].waypoints, plan.routes[1].waypoints), 1e-3);
}

TEST(ExportSelection, SingleRoverFormatsRefuseSeveralRovers) {
  const Plan plan = smallPlan();
  for (ExportFormat f : exportFormats()) {
    if (holdsManyRovers(f)) {
      EXPECT_NO_THROW((void)exportPlan(plan, f, {0, 1}, withDatum())) << toString(f);
    } else {
      EXPECT_THROW((void)exportPlan(plan, f, {0, 1}, withDatum()), InputError) << toString(f);
    }
    EXPECT_THROW((void)exportPlan(plan, f, {2}, withDatum()), InputError) << "no rover 2";
    EXPECT_THROW((void)exportPlan(plan, f, {}, withDatum()), InputError) << "no rover at all";
  }
}

TEST(ExportDatum, GeographicFormatsRefuseAMissingDatum) {
  const Plan plan = smallPlan();
  for (ExportFormat f : {ExportFormat::QgcPlan, ExportFormat::QgcWpl, ExportFormat::Kml}) {
    EXPECT_TRUE(needsDatum(f));
    try {
      (void)exportPlan(plan, f, {0}, {});
      ADD_FAILURE() << toString(f) << " wrote without a datum";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--datum"), std::string::npos) << e.what();
    }
  }
  for (ExportFormat f : {ExportFormat::GeoJson, ExportFormat::Csv, ExportFormat::RosPath})
    EXPECT_FALSE(needsDatum(f));
}

TEST(ExportDatum, ParsesAndRefusesOutOfRange) {
  const Datum d = parseDatum("35.0844,-106.6504,1587");
  EXPECT_EQ(d.latitude, 35.0844);
  EXPECT_EQ(d.longitude, -106.6504);
  EXPECT_EQ(d.altitude, 1587.0);
  EXPECT_EQ(parseDatum(" -90, 180").altitude, 0.0);
  for (const char* bad :
       {"", "35", "1,2,3,4", "91,0", "-90.0001,0", "0,180.5", "0,-181", "a,0", "0,b", "0,0,c",
        "nan,0", "0,inf", "0,0,nan", "0,0,inf", "1,,2", "1,2,", "1e999,0"}) {
    try {
      (void)parseDatum(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.find('\n'), std::string::npos);
      EXPECT_NE(m.find(std::string("'") + bad + "'"), std::string::npos) << m;
    }
  }
  EXPECT_THROW((void)LocalTangentPlane(Datum{95.0, 0.0, 0.0}), InputError);
}

TEST(ExportErrors, BadSpeedAndUnknownFormat) {
  const Plan plan = smallPlan();
  for (double s : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()})
    EXPECT_THROW((void)exportPlan(plan, ExportFormat::QgcWpl, {0}, withDatum(s)), InputError);
  EXPECT_THROW((void)parseExportFormat("gpx"), UnknownNameError);
  for (ExportFormat f : exportFormats()) EXPECT_EQ(parseExportFormat(toString(f)), f);
}

TEST(ExportErrors, ReadersNameTheSourceAndLine) {
  const auto message = [](const std::string& text, ExportFormat f) {
    try {
      (void)readExport(text, f, kDatum, "bad.file");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(message("QGC WPL 120\n", ExportFormat::QgcWpl),
            "bad.file: line 1: expected the header 'QGC WPL 110'");
  EXPECT_EQ(message("QGC WPL 110\n0\t1\t0\t16\n", ExportFormat::QgcWpl),
            "bad.file: line 2: expected 12 fields, got 4");
  EXPECT_EQ(message("x,y,rover\n1,2,0\n1,zz,0\n", ExportFormat::Csv),
            "bad.file: line 3: y 'zz' is not a finite number");
  EXPECT_EQ(message("x,rover\n", ExportFormat::Csv), "bad.file: line 1: no column 'y'");
  EXPECT_NE(message("{", ExportFormat::QgcPlan).find("bad.file: not valid JSON"),
            std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Golden files: the bytes each format writes for the small plan (rover 0; geojson, kml and csv
// with both rovers), with the datum and --speed 0.8.

TEST(ExportGolden, EveryFormatMatchesItsGoldenFile) {
  const Plan plan = smallPlan();
  const bool update = std::getenv("SWARMPLAN_UPDATE_GOLDEN") != nullptr;
  for (ExportFormat f : exportFormats()) {
    const std::vector<int> rovers =
        holdsManyRovers(f) ? std::vector<int>{0, 1} : std::vector<int>{0};
    const std::string text = exportPlan(plan, f, rovers, withDatum(0.8));
    const std::string path = std::string(SWARMPLAN_GOLDEN_DIR) + "/small" + fileExtension(f);
    if (update) {
      std::ofstream(path, std::ios::binary) << text;
      continue;
    }
    const std::string golden = readFile(path);
    ASSERT_FALSE(golden.empty()) << path << " is missing: see the top of this file";
    EXPECT_EQ(text, golden) << toString(f) << " differs from " << path;
  }
  // Local geojson too (no datum).
  const std::string path = std::string(SWARMPLAN_GOLDEN_DIR) + "/small-local.geojson";
  const std::string text = exportPlan(plan, ExportFormat::GeoJson, {0, 1}, {});
  if (update) {
    std::ofstream(path, std::ios::binary) << text;
  } else {
    EXPECT_EQ(text, readFile(path));
  }
}

}  // namespace
}  // namespace swarmplan::test
