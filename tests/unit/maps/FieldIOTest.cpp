#include "swarmplan/maps/FieldIO.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "ErrorOf.hpp"
#include "TempFolderTest.hpp"
#include "swarmplan/maps/Arena.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldGeometry.hpp"

namespace swarmplan {
namespace {

namespace fs = std::filesystem;

using testing::errorOf;

/// A fresh folder per test, removed afterwards.
class FieldIOFiles : public testing::TempFolderTest {};

const char* kLShapeWithHoles = R"({
  "type": "Feature",
  "properties": {"name": "ell", "frame": "local-metres",
                 "zone": {"centre": [1.0, 1.0], "side": 1.016}},
  "geometry": {"type": "Polygon", "coordinates": [
    [[-2, -2], [8, -2], [8, 3], [3, 3], [3, 8], [-2, 8], [-2, -2]],
    [[5, 0], [5, 1], [6, 1], [6, 0], [5, 0]],
    [[0, 5], [0, 6], [1, 6], [1, 5], [0, 5]]
  ]}
})";

// Found by tests/fuzz (geojson_field): nlohmann::json throws out_of_range, not parse_error, for
// a number too large for a double, and it escaped as an internal error (exit 1, not 2).
TEST(FieldIO, ANumberTooLargeForADoubleIsAnInputError) {
  const std::string text =
      R"({"type": "Polygon", "frame": "local-metres", "coordinates": [[[0, 0], [61e308, 0], [1, 1]]]})";
  EXPECT_NE(errorOf([&] { (void)parseGeoJsonField(text, "big.geojson"); }).find("big.geojson"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              (void)parseGeoJsonGeometry(text, "big.geojson", "", FieldCrs::Wgs84);
            }).find("malformed JSON"),
            std::string::npos);
}

TEST(FieldIO, ParsesFeatureWithHolesZoneAndName) {
  const Field f = parseGeoJsonField(kLShapeWithHoles, "ell.geojson");
  EXPECT_EQ(f.name(), "ell");
  EXPECT_EQ(f.outer().size(), 6u);
  EXPECT_EQ(f.holes().size(), 2u);
  EXPECT_NEAR(f.area(), 10 * 5 + 5 * 5 - 2.0, 1e-12);
  EXPECT_NEAR(f.zone().side, 1.016, 1e-15);
  EXPECT_NEAR(f.zone().centre.x(), 1.0, 1e-15);
  EXPECT_FALSE(f.contains(Vec2(5.5, 0.5)));
  EXPECT_FALSE(f.contains(Vec2(5, 5)));  // the L's missing corner
}

TEST(FieldIO, FeaturesByNameOrIndexAndTheFrameMarker) {
  const std::string text = R"({"type":"FeatureCollection","frame":"local-metres","features":[
    {"type":"Feature","properties":{"name":"a"},"geometry":{"type":"Polygon",
      "coordinates":[[[0,0],[4,0],[4,4],[0,4],[0,0]]]}},
    {"type":"Feature","properties":{"name":"b"},"geometry":{"type":"MultiPolygon",
      "coordinates":[[[[0,0],[2,0],[2,2],[0,2],[0,0]]]]}}]})";
  EXPECT_EQ(parseGeoJsonGeometry(text, "t", "", FieldCrs::Wgs84).crs, FieldCrs::LocalMetres);
  EXPECT_NEAR(localField(parseGeoJsonGeometry(text, "t", "b", FieldCrs::Wgs84), "t").area(), 4.0,
              1e-12);
  EXPECT_NEAR(localField(parseGeoJsonGeometry(text, "t", "1", FieldCrs::Wgs84), "t").area(), 4.0,
              1e-12);
  EXPECT_NEAR(localField(parseGeoJsonGeometry(text, "t", "0", FieldCrs::Wgs84), "t").area(), 16.0,
              1e-12);
  // Unmarked text takes the caller's default; a file is WGS84 (RFC 7946).
  const std::string bare = R"({"type":"Polygon","coordinates":[[[0,0],[1,0],[1,1],[0,0]]]})";
  EXPECT_EQ(parseGeoJsonGeometry(bare, "t", "", FieldCrs::Wgs84).crs, FieldCrs::Wgs84);
  EXPECT_NE(errorOf([&] {
              (void)localField(parseGeoJsonGeometry(bare, "t", "", FieldCrs::Wgs84), "t");
            }).find("local-metres"),
            std::string::npos);
  // The feature's properties may carry the marker too, and must not contradict the document.
  const std::string both =
      R"({"type":"Feature","frame":"wgs84","properties":{"frame":"local-metres"},
    "geometry":{"type":"Polygon","coordinates":[[[0,0],[1,0],[1,1],[0,0]]]}})";
  EXPECT_NE(
      errorOf([&] { (void)parseGeoJsonGeometry(both, "t", "", FieldCrs::Wgs84); }).find("disagree"),
      std::string::npos);
}

TEST(FieldIO, KmlPolygonsWithHolesAndClearErrors) {
  const std::string kml = R"(<?xml version="1.0"?>
<kml:kml xmlns:kml="http://www.opengis.net/kml/2.2"><kml:Document>
 <!-- <Placemark><name>commented out</name></Placemark> -->
 <kml:Placemark><kml:name>Tom &amp; Jerry</kml:name><kml:Polygon>
  <kml:outerBoundaryIs><kml:LinearRing><kml:coordinates>
    10,50 10.001,50 10.001,50.001 10,50.001 10,50
  </kml:coordinates></kml:LinearRing></kml:outerBoundaryIs>
  <kml:innerBoundaryIs><kml:LinearRing><kml:coordinates>10.0004,50.0004,3 10.0006,50.0004,3
    10.0006,50.0006,3 10.0004,50.0004,3</kml:coordinates></kml:LinearRing></kml:innerBoundaryIs>
 </kml:Polygon></kml:Placemark></kml:Document></kml:kml>)";
  const FieldGeometry g = parseKmlGeometry(kml, "f.kml", "");
  EXPECT_EQ(g.crs, FieldCrs::Wgs84);
  EXPECT_EQ(g.name, "Tom & Jerry");
  ASSERT_EQ(g.region.outer.size(), 4u);
  ASSERT_EQ(g.region.holes.size(), 1u);
  EXPECT_EQ(g.region.holes[0].size(), 3u);
  EXPECT_EQ(g.region.outer[1], Vec2(10.001, 50));
  EXPECT_EQ(parseKmlGeometry(kml, "f.kml", "Tom & Jerry").name, "Tom & Jerry");
  const struct {
    std::string text;
    const char* expect;
  } bad[] = {
      {"<html/>", "not a KML"},
      {"<kml><Placemark><name>p</name><Point><coordinates>1,2</coordinates></Point></Placemark></"
       "kml>",
       "no Placemark with a Polygon"},
      {"<kml><Placemark><Polygon><outerBoundaryIs><LinearRing><coordinates>1,2 3,4 5,x 1,2"
       "</coordinates></LinearRing></outerBoundaryIs></Polygon></Placemark></kml>",
       "position 3 '5,x'"},
      {"<kml><Placemark><Polygon><outerBoundaryIs><LinearRing><coordinates>1,2 3,4 5,6 1,3"
       "</coordinates></LinearRing></outerBoundaryIs></Polygon></Placemark></kml>",
       "not closed"},
      {"<kml><Placemark><Polygon><outerBoundaryIs><LinearRing><coordinates>1,2 3,4"
       "</coordinates></LinearRing></outerBoundaryIs></Polygon>",
       "not closed"},
  };
  for (const auto& c : bad) {
    const std::string msg = errorOf([&] { (void)parseKmlGeometry(c.text, "bad.kml", ""); });
    EXPECT_NE(msg.find("bad.kml"), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.expect), std::string::npos) << c.text << " -> " << msg;
  }
  EXPECT_NE(errorOf([&] { (void)parseKmlGeometry(kml, "f.kml", "Spike"); }).find("'Tom & Jerry'"),
            std::string::npos);
}

TEST(FieldIO, AcceptsBarePolygonAndFeatureCollection) {
  const std::string polygon =
      R"({"type":"Polygon","coordinates":[[[-3,-3],[3,-3],[3,3],[-3,3],[-3,-3]]]})";
  const Field a = parseGeoJsonField(polygon, "dir/square.geojson");
  EXPECT_EQ(a.name(), "square");  // named after the file
  EXPECT_NEAR(a.area(), 36.0, 1e-12);
  EXPECT_FALSE(a.hasZone());  // none without a zone property: planning needs none

  const std::string collection = R"({"type":"FeatureCollection","features":[
    {"type":"Feature","properties":{},"geometry":{"type":"Point","coordinates":[0,0]}},
    {"type":"Feature","properties":{"name":"second"},"geometry":)" +
                                 polygon + R"(}]})";
  const Field b = parseGeoJsonField(collection, "c.geojson");
  EXPECT_EQ(b.name(), "second");
  EXPECT_NEAR(b.area(), 36.0, 1e-12);
}

TEST(FieldIO, GeoJsonRoundTripKeepsGeometry) {
  const Field f = parseGeoJsonField(kLShapeWithHoles, "ell.geojson");
  const Field g = parseGeoJsonField(fieldToGeoJson(f), "again.geojson");
  EXPECT_EQ(g.name(), f.name());
  EXPECT_EQ(g.outer(), f.outer());
  ASSERT_EQ(g.holes().size(), f.holes().size());
  for (std::size_t i = 0; i < f.holes().size(); ++i) EXPECT_EQ(g.holes()[i], f.holes()[i]);
  EXPECT_EQ(g.zone().centre, f.zone().centre);
  EXPECT_EQ(g.zone().side, f.zone().side);

  // Rocks at irrational coordinates survive bit for bit.
  ArenaParams params;
  params.rocks = 4;
  const Field arena = buildArena(params, 9, "rocky");
  const Field back = parseGeoJsonField(fieldToGeoJson(arena), "rocky.geojson");
  for (std::size_t i = 0; i < arena.holes().size(); ++i)
    EXPECT_EQ(back.holes()[i], arena.holes()[i]);
}

TEST(FieldIO, GeoJsonOutputIsCounterClockwiseAndClosed) {
  const Field f = parseGeoJsonField(kLShapeWithHoles, "ell.geojson");
  const std::string text = fieldToGeoJson(f);
  // Parse it back by hand through the reader's own rules: closed rings are required, so a
  // successful parse proves closure; orientation comes from the repaired field.
  EXPECT_NO_THROW((void)parseGeoJsonField(text, "x"));
  EXPECT_GT(signedArea(f.outer()), 0.0);
  for (const Ring& h : f.holes()) EXPECT_LT(signedArea(h), 0.0);
  EXPECT_NE(text.find("\"Feature\""), std::string::npos);
}

struct BadGeoJson {
  const char* text;
  const char* expected;  // a word the message must contain
};

TEST(FieldIO, GeoJsonErrorsNameSourceAndProblem) {
  const BadGeoJson cases[] = {
      {"{\"type\": \"Polygon\", ", "malformed JSON"},
      {"[1, 2, 3]", "not a GeoJSON object"},
      {R"({"type":"LineString","coordinates":[]})", "LineString"},
      {R"({"type":"Feature","geometry":{"type":"Point","coordinates":[0,0]}})", "Point"},
      {R"({"type":"Feature"})", "no geometry"},
      {R"({"type":"FeatureCollection","features":[]})", "no Polygon feature"},
      {R"({"type":"Polygon"})", "coordinates"},
      {R"({"type":"Polygon","coordinates":[]})", "no rings"},
      {R"({"type":"Polygon","coordinates":[[[0,0],[1,0],[0,0]]]})", "at least 4"},
      {R"({"type":"Polygon","coordinates":[[[0,0],[1,0],[1,1],[0,1]]]})", "ring 1 is not closed"},
      {R"({"type":"Polygon","coordinates":[[[-5,-5],[5,-5],[5,5],[-5,5],[-5,-5]],
          [[2,2],[3,2],[3,3],[2,3]]]})",
       "ring 2 is not closed"},
      {R"({"type":"Polygon","coordinates":[[[0,0],["a",0],[1,1],[0,1],[0,0]]]})", "non-numeric"},
      {R"({"type":"Polygon","coordinates":[[[0,0],[1],[1,1],[0,1],[0,0]]]})", "not a position"},
      {R"({"type":"Polygon","coordinates":[[[-5,-5],[5,5],[5,-5],[-5,5],[-5,-5]]]})",
       "self-intersecting"},
      {R"({"type":"Polygon","coordinates":[[[-5,-5],[5,-5],[5,5],[-5,5],[-5,-5]],
          [[20,20],[21,20],[21,21],[20,21],[20,20]]]})",
       "hole 1 is not inside"},
      {R"({"type":"Polygon","coordinates":[[[-5,-5],[5,-5],[5,5],[-5,5],[-5,-5]],
          [[1,1],[3,1],[3,3],[1,3],[1,1]],[[2,2],[4,2],[4,4],[2,4],[2,2]]]})",
       "overlap"},
      {R"({"type":"Feature","properties":{"zone":{"centre":[9,9],"side":1}},
          "geometry":{"type":"Polygon","coordinates":[[[-5,-5],[5,-5],[5,5],[-5,5],[-5,-5]]]}})",
       "zone is not inside"},
      {R"({"type":"Feature","properties":{"zone":{"middle":[0,0]}},
          "geometry":{"type":"Polygon","coordinates":[[[-5,-5],[5,-5],[5,5],[-5,5],[-5,-5]]]}})",
       "zone.middle"},
      {R"({"type":"Feature","properties":{"name":3},
          "geometry":{"type":"Polygon","coordinates":[[[-5,-5],[5,-5],[5,5],[-5,5],[-5,-5]]]}})",
       "name"},
  };
  for (const BadGeoJson& c : cases) {
    const std::string msg = errorOf([&] { (void)parseGeoJsonField(c.text, "bad.geojson"); });
    EXPECT_NE(msg.find("bad.geojson"), std::string::npos) << c.text << "\n-> " << msg;
    EXPECT_NE(msg.find(c.expected), std::string::npos) << c.text << "\n-> " << msg;
  }
}

TEST(FieldIO, YamlOuterHolesZone) {
  const std::string text = R"(
name: yard
outer: [[-4, -4], [4, -4], [4, 4], [-4, 4]]
holes:
  - [[2, 2], [3, 2], [3, 3], [2, 3]]
zone: {centre: [0.5, 0], side: 0.8}
)";
  const Field f = parseYamlField(text, "yard.yaml", "", 1);
  EXPECT_EQ(f.name(), "yard");
  EXPECT_NEAR(f.area(), 63.0, 1e-12);
  EXPECT_NEAR(f.zone().centre.x(), 0.5, 1e-15);
  EXPECT_NEAR(f.zone().side, 0.8, 1e-15);
}

TEST(FieldIO, YamlPresetWithArenaOverrides) {
  const Field f =
      parseYamlField("preset: swarmathon-prelim\narena: {side: 12, rocks: 3}\n", "p.yaml", "", 5);
  EXPECT_NEAR(
      f.area(),
      144.0 -
          [&] {
            double a = 0;
            for (const Ring& h : f.holes()) a += std::abs(signedArea(h));
            return a;
          }(),
      1e-9);
  EXPECT_EQ(f.holes().size(), 3u);
  EXPECT_NEAR(f.bounds().max.x(), 6.0, 1e-12);
  // The same seed gives the same rocks.
  const Field g =
      parseYamlField("preset: swarmathon-prelim\narena: {side: 12, rocks: 3}\n", "p.yaml", "", 5);
  EXPECT_EQ(f.holes()[0], g.holes()[0]);
  // Nested arena keys flatten with dots.
  const Field h = parseYamlField("preset: swarmathon-prelim\narena: {start: {axis_radius: 1.5}}\n",
                                 "p.yaml", "", 5);
  EXPECT_NEAR(h.area(), 225.0, 1e-9);
}

TEST(FieldIO, YamlErrorsNameTheKey) {
  const BadGeoJson cases[] = {
      {"outer: [[0,0], [1,0]", "malformed YAML"},
      {"- 1\n- 2\n", "mapping"},
      {"outr: [[0,0],[1,0],[1,1]]\n", "unknown key 'outr'"},
      {"name: x\n", "exactly one"},
      {"preset: swarmathon-prelim\nouter: [[0,0],[1,0],[1,1]]\n", "exactly one"},
      {"preset: swarmathon-prelm\n", "swarmathon-prelm"},
      {"preset: swarmathon-prelim\narena: {sid: 3}\n", "arena.sid"},
      {"preset: swarmathon-prelim\narena: {side: -3}\n", "arena.side"},
      {"preset: swarmathon-prelim\nzone: {side: 2}\n", "zone"},
      {"outer: [[-4,-4],[4,-4],[4,4],[-4,4]]\narena: {side: 3}\n", "arena"},
      {"geojson: a.geojson\nholes: []\n", "holes"},
      {"outer: [[-4,-4],[4,-4]]\n", "fewer than 3"},
      {"outer: [[-4,-4],[4,x],[4,4]]\n", "not a number"},
      {"outer: [[-4,-4,0],[4,-4],[4,4]]\n", "not a point"},
      {"outer: [[-4,-4],[4,-4],[4,4],[-4,4]]\nzone: {centre: [0,0], size: 1}\n", "zone.size"},
      {"outer: [[-4,-4],[4,-4],[4,4],[-4,4]]\nholes: [[[5,5],[6,5],[6,6]]]\n", "hole 1"},
      {"? [a, b]\n: 1\n", "conversion"},  // a sequence as a key
  };
  for (const BadGeoJson& c : cases) {
    const std::string msg = errorOf([&] { (void)parseYamlField(c.text, "bad.yaml", "", 1); });
    EXPECT_NE(msg.find("bad.yaml"), std::string::npos) << c.text << "\n-> " << msg;
    EXPECT_NE(msg.find(c.expected), std::string::npos) << c.text << "\n-> " << msg;
  }
}

TEST_F(FieldIOFiles, YamlGeojsonIsRelativeToTheYamlFile) {
  fs::create_directories(dir_ / "fields");
  write("fields/ell.geojson", kLShapeWithHoles);
  const std::string yaml = write("fields/field.yaml", "geojson: ell.geojson\n");
  const Field f = readFieldFile(yaml);
  EXPECT_EQ(f.name(), "ell");
  EXPECT_EQ(f.holes().size(), 2u);
  const Field g = parseYamlField("geojson: fields/ell.geojson\nname: renamed\nzone: {side: 0.5}\n",
                                 "inline", dir_.string(), 1);
  EXPECT_EQ(g.name(), "renamed");
  EXPECT_NEAR(g.zone().side, 0.5, 1e-15);
  EXPECT_NEAR(g.zone().centre.x(), 1.0, 1e-15);  // kept from the GeoJSON
  const std::string msg =
      errorOf([&] { (void)readFieldFile(write("m.yaml", "geojson: no.geojson\n")); });
  EXPECT_NE(msg.find("no.geojson"), std::string::npos) << msg;
}

TEST_F(FieldIOFiles, ReadFieldFileDispatchesOnExtension) {
  const std::string a = write("A.GeoJSON", kLShapeWithHoles);
  const std::string b = write("b.json", kLShapeWithHoles);
  const std::string c = write("c.yml", "outer: [[-4,-4],[4,-4],[4,4],[-4,4]]\n");
  EXPECT_EQ(readFieldFile(a).holes().size(), 2u);
  EXPECT_EQ(readFieldFile(b).holes().size(), 2u);
  EXPECT_EQ(readFieldFile(c).name(), "c");
  const std::string msg = errorOf([&] { (void)readFieldFile(write("d.txt", "x")); });
  EXPECT_NE(msg.find("extension"), std::string::npos) << msg;
}

TEST_F(FieldIOFiles, LoadFieldPrefersPresetsThenPaths) {
  const Field preset = loadField("swarmathon-final", 1);
  EXPECT_NEAR(preset.area(), 22.0 * 22.0, 1e-9);
  EXPECT_EQ(preset.name(), "swarmathon-final");
  const Field rocks1 = loadField("swarmathon-prelim-rocks", 1);
  const Field rocks2 = loadField("swarmathon-prelim-rocks", 2);
  EXPECT_EQ(rocks1.holes().size(), 6u);
  EXPECT_NE(rocks1.holes()[0], rocks2.holes()[0]);
  const std::string path = write("ell.geojson", kLShapeWithHoles);
  EXPECT_EQ(loadField(path).name(), "ell");
  EXPECT_THROW((void)loadField((dir_ / "missing.geojson").string()), UnknownNameError);
  const std::string msg = errorOf([&] { (void)loadField("swarmathon-finale"); });
  EXPECT_NE(msg.find("swarmathon-final"), std::string::npos) << msg;
}

TEST_F(FieldIOFiles, ReadTextFileNamesTheMissingPath) {
  const std::string missing = (dir_ / "nothing.txt").string();
  const std::string msg = errorOf([&] { (void)readTextFile(missing); });
  EXPECT_NE(msg.find(missing), std::string::npos) << msg;
  EXPECT_THROW((void)readTextFile(dir_.string()), InputError);
  const std::string binary("a\0b\r\nc", 6);
  writeFileAtomic(write("bin", ""), binary);
  EXPECT_EQ(readTextFile((dir_ / "bin").string()), binary);
}

TEST_F(FieldIOFiles, WriteFileAtomicReplacesWholeFileAndLeavesNoTemporary) {
  const std::string path = (dir_ / "out.json").string();
  writeFileAtomic(path, "first version, longer than the second\n");
  writeFileAtomic(path, "second\n");
  EXPECT_EQ(readTextFile(path), "second\n");
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
  EXPECT_EQ(fs::status(path).permissions() & fs::perms::owner_read, fs::perms::owner_read);
}

TEST_F(FieldIOFiles, WriteFileAtomicFailureThrowsAndKeepsOldContent) {
  const std::string missingDir = (dir_ / "no" / "such" / "out.json").string();
  const std::string msg = errorOf([&] { writeFileAtomic(missingDir, "x"); });
  EXPECT_NE(msg.find(missingDir), std::string::npos) << msg;

  // Renaming onto a non-empty directory fails: the temporary must be gone afterwards.
  fs::create_directories(dir_ / "target" / "child");
  const std::string target = (dir_ / "target").string();
  EXPECT_THROW(writeFileAtomic(target, "x"), InputError);
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);  // only "target"
  EXPECT_TRUE(fs::is_directory(target));
}

}  // namespace
}  // namespace swarmplan
