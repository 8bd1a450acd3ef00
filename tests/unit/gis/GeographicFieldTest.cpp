#include "swarmplan/gis/GeographicField.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "ErrorOf.hpp"
#include "TempFolderTest.hpp"
#include "swarmplan/formats/LocalTangentPlane.hpp"
#include "swarmplan/gis/GdalFieldReader.hpp"
#include "swarmplan/maps/Errors.hpp"

namespace swarmplan {
namespace {

namespace fs = std::filesystem;

using testing::errorOf;

// An L-shaped field near Albuquerque (about 110 m x 90 m) with a square rock, longitude first.
const Ring kOuter = {{-106.6510, 35.0840}, {-106.6498, 35.0840}, {-106.6498, 35.0844},
                     {-106.6504, 35.0844}, {-106.6504, 35.0848}, {-106.6510, 35.0848}};
const Ring kHole = {
    {-106.6508, 35.0842}, {-106.6507, 35.0842}, {-106.6507, 35.0843}, {-106.6508, 35.0843}};

std::string positions(const Ring& ring) {
  std::string out;
  for (std::size_t i = 0; i <= ring.size(); ++i) {
    const Vec2& p = ring[i % ring.size()];
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s[%.7f, %.7f]", i == 0 ? "" : ", ", p.x(), p.y());
    out += buf;
  }
  return out;
}

std::string geoJson(const std::string& extra = "") {
  return R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"name": "road"}, "geometry": {"type": "LineString",
      "coordinates": [[-106.65, 35.08], [-106.64, 35.08]]}},
    {"type": "Feature", "properties": {"name": "farm")" +
         extra + R"(}, "geometry": {"type": "Polygon",
      "coordinates": [[)" +
         positions(kOuter) + "], [" + positions(kHole) + R"(]]}},
    {"type": "Feature", "properties": {"name": "orchard"}, "geometry": {"type": "Polygon",
      "coordinates": [[[-106.60, 35.00], [-106.59, 35.00], [-106.59, 35.01], [-106.60, 35.00]]]}}
  ]})";
}

std::string coordinatesText(const Ring& ring) {
  std::string out;
  for (std::size_t i = 0; i <= ring.size(); ++i) {
    const Vec2& p = ring[i % ring.size()];
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.7f,%.7f,0 ", p.x(), p.y());
    out += buf;
  }
  return out;
}

std::string kml() {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<kml xmlns="http://www.opengis.net/kml/2.2"><Document><name>fields</name>
<Placemark><name>orchard</name><Point><coordinates>-106.6,35.0,0</coordinates></Point></Placemark>
<Placemark><name>farm</name><Polygon>
  <outerBoundaryIs><LinearRing><coordinates>)" +
         coordinatesText(kOuter) + R"(</coordinates></LinearRing></outerBoundaryIs>
  <innerBoundaryIs><LinearRing><coordinates>)" +
         coordinatesText(kHole) + R"(</coordinates></LinearRing></innerBoundaryIs>
</Polygon></Placemark></Document></kml>
)";
}

// Spherical area of a longitude-latitude polygon (an independent estimate; the ellipsoid
// differs from it by well under 1 %).
double sphericalArea(const Ring& ring) {
  constexpr double R = 6371008.8;
  double sum = 0.0;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const double l1 = ring[j].x() * kPi / 180, l2 = ring[i].x() * kPi / 180;
    const double p1 = ring[j].y() * kPi / 180, p2 = ring[i].y() * kPi / 180;
    sum += (l2 - l1) * (2 + std::sin(p1) + std::sin(p2));
  }
  return std::abs(sum) * R * R / 2;
}

class GeographicFieldFiles : public testing::TempFolderTest {
 protected:
  FieldLoadOptions options;
};

TEST_F(GeographicFieldFiles, GeoJsonIsWgs84ByDefaultAndProjectsAboutItsCentroid) {
  const LoadedField f = loadPlanningField(write("farm.geojson", geoJson()), options);
  ASSERT_TRUE(f.geographic);
  ASSERT_TRUE(f.datum);
  EXPECT_TRUE(f.datumFromCentroid);
  EXPECT_FALSE(f.field.hasZone());
  EXPECT_EQ(f.field.name(), "farm");
  ASSERT_EQ(f.field.holes().size(), 1u);
  const double expected = sphericalArea(kOuter) - sphericalArea(kHole);
  EXPECT_NEAR(f.field.area(), expected, 0.005 * expected);
  // The datum lies inside the field's extent, and the origin near the field's middle.
  EXPECT_GT(f.datum->longitude, -106.6510);
  EXPECT_LT(f.datum->longitude, -106.6498);
  EXPECT_GT(f.datum->latitude, 35.0840);
  EXPECT_LT(f.datum->latitude, 35.0848);
  // Every local vertex goes back to the file's position through the datum.
  const LocalTangentPlane plane(*f.datum);
  for (const Vec2& p : f.field.outer()) {
    const GeoPoint g = plane.toGeographic(p);
    double best = 1e9;
    for (const Vec2& q : kOuter)
      best = std::min(best, std::hypot(g.longitude - q.x(), g.latitude - q.y()));
    EXPECT_LT(best, 1e-9);
  }
}

TEST_F(GeographicFieldFiles, AGivenDatumMovesTheOrigin) {
  const std::string path = write("farm.geojson", geoJson());
  const LoadedField centroid = loadPlanningField(path, options);
  // The south-west corner, at the same height (the ground is projected at the datum's height:
  // 1500 m up, the same angles span 2.4e-4 more metres).
  options.datum = Datum{35.0840, -106.6510, 0.0};
  const LoadedField corner = loadPlanningField(path, options);
  EXPECT_FALSE(corner.datumFromCentroid);
  EXPECT_NEAR(corner.field.area(), centroid.field.area(), 1e-6 * centroid.field.area());
  // The corner is now the origin and the field lies north-east of it.
  EXPECT_NEAR(corner.field.bounds().min.x(), 0.0, 1e-6);
  EXPECT_NEAR(corner.field.bounds().min.y(), 0.0, 1e-6);
  EXPECT_GT(corner.field.bounds().max.x(), 100.0);
}

TEST_F(GeographicFieldFiles, KmlAndGeoJsonOfTheSamePolygonGiveTheSameField) {
  const LoadedField a = loadPlanningField(write("farm.geojson", geoJson()), options);
  const LoadedField b = loadPlanningField(write("farm.kml", kml()), options);
  ASSERT_EQ(a.field.outer().size(), b.field.outer().size());
  for (std::size_t i = 0; i < a.field.outer().size(); ++i)
    EXPECT_LT((a.field.outer()[i] - b.field.outer()[i]).norm(), 1e-6);
  EXPECT_NEAR(a.field.area(), b.field.area(), 1e-6);
  EXPECT_NEAR(a.datum->latitude, b.datum->latitude, 1e-12);
  EXPECT_EQ(b.field.name(), "farm");
}

TEST_F(GeographicFieldFiles, FeaturesAreChosenByNameOrIndex) {
  const std::string path = write("farm.geojson", geoJson());
  options.feature = "orchard";
  const double orchard = loadPlanningField(path, options).field.area();
  options.feature = "2";
  EXPECT_DOUBLE_EQ(loadPlanningField(path, options).field.area(), orchard);
  options.feature = "1";
  EXPECT_EQ(loadPlanningField(path, options).field.name(), "farm");
  options.feature = "0";
  EXPECT_NE(errorOf([&] { (void)loadPlanningField(path, options); }).find("not a Polygon"),
            std::string::npos);
  options.feature = "meadow";
  const std::string msg = errorOf([&] { (void)loadPlanningField(path, options); });
  EXPECT_NE(msg.find("'meadow'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'orchard'"), std::string::npos) << msg;  // says what there is
  options.feature = "";
  options.layer = "x";
  EXPECT_NE(errorOf([&] { (void)loadPlanningField(path, options); }).find("--layer"),
            std::string::npos);
}

TEST_F(GeographicFieldFiles, LocalMetresWhenTheFileSaysSo) {
  const std::string path = write("yard.geojson", R"({"type": "Polygon", "frame": "local-metres",
      "coordinates": [[[10, 10], [30, 10], [30, 20], [10, 20], [10, 10]]]})");
  const LoadedField f = loadPlanningField(path, options);
  EXPECT_FALSE(f.geographic);
  EXPECT_FALSE(f.datum);
  EXPECT_DOUBLE_EQ(f.field.area(), 200.0);
  // No zone and the origin outside the field: planning still has a home inside it.
  EXPECT_FALSE(f.field.hasZone());
  EXPECT_TRUE(f.field.contains(f.field.home()));
}

TEST_F(GeographicFieldFiles, BadGeographicInputIsOneClearError) {
  struct Case {
    const char* name;
    const char* text;
    const char* expect;
  } cases[] = {
      {"range.geojson",
       R"({"type": "Polygon", "coordinates": [[[0, 0], [200, 0], [200, 10], [0, 0]]]})",
       "out of range"},
      {"metres.geojson",
       R"({"type": "Polygon", "coordinates": [[[-300, -300], [300, -300], [300, 300], [-300, -300]]]})",
       "local-metres"},
      {"antimeridian.geojson",
       R"({"type": "Polygon", "coordinates": [[[179.9, 10], [-179.9, 10], [-179.9, 10.1], [179.9, 10.1], [179.9, 10]]]})",
       "antimeridian"},
      {"pole.geojson",
       R"({"type": "Polygon", "coordinates": [[[0, 89], [90, 89], [0, 90], [0, 89]]]})", "pole"},
      {"crs.geojson",
       R"({"type": "Polygon", "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::3857"}},
          "coordinates": [[[0, 0], [1, 0], [1, 1], [0, 0]]]})",
       "unknown CRS"},
      {"frame.geojson",
       R"({"type": "Polygon", "frame": "feet", "coordinates": [[[0, 0], [1, 0], [1, 1], [0, 0]]]})",
       "feet"},
  };
  for (const Case& c : cases) {
    const std::string msg =
        errorOf([&] { (void)loadPlanningField(write(c.name, c.text), options); });
    EXPECT_NE(msg.find(c.name), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.expect), std::string::npos) << c.name << ": " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
  options.datum = Datum{35.0, -106.0, 0.0};
  EXPECT_NO_THROW((void)loadPlanningField(write("ok.geojson", geoJson()), options));
}

// GDAL: the same polygon as Shapefile (WGS84) and GeoPackage (projected, UTM 13N), written by
// ogr2ogr at test time; skipped where gdal-bin is missing.
class GdalFieldFiles : public GeographicFieldFiles {
 protected:
  void SetUp() override {
    GeographicFieldFiles::SetUp();
    if (std::system("ogr2ogr --version >/dev/null 2>&1") != 0) GTEST_SKIP() << "no ogr2ogr";
    source_ = write("farm.geojson", geoJson());
  }
  std::string convert(const std::string& name, const std::string& args) {
    const std::string out = (dir_ / name).string();
    const std::string cmd = "ogr2ogr " + args + " '" + out + "' '" + source_ + "' 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    return out;
  }
  std::string source_;
};

TEST_F(GdalFieldFiles, ShapefileAndGeoPackageGiveTheGeoJsonField) {
  const LoadedField a = loadPlanningField(source_, options);
  const std::string shp = convert("farm.shp", "-f 'ESRI Shapefile' -where \"name = 'farm'\"");
  const std::string gpkg = convert("farm.gpkg", "-f GPKG -t_srs EPSG:32613 -nln parcels");
  // The centroid datum comes from the file's own coordinates; the same one is given here so
  // that the projected copy (whose vertices round-trip through UTM) is compared in one frame.
  options.datum = a.datum;
  const LoadedField b = loadPlanningField(shp, options);
  options.layer = "parcels";
  options.feature = "farm";
  const LoadedField c = loadPlanningField(gpkg, options);
  for (const LoadedField* f : {&b, &c}) {
    ASSERT_EQ(f->field.outer().size(), a.field.outer().size());
    ASSERT_EQ(f->field.holes().size(), 1u);
    // Shapefiles keep outer rings clockwise: the vertices come back in another order.
    for (const Vec2& p : f->field.outer()) {
      double best = 1e9;
      for (const Vec2& q : a.field.outer()) best = std::min(best, (p - q).norm());
      EXPECT_LT(best, 1e-3);
    }
    EXPECT_NEAR(f->field.area(), a.field.area(), 1e-4 * a.field.area());
    EXPECT_EQ(f->field.name(), "farm");
  }
  options.layer = "7";
  EXPECT_NE(errorOf([&] { (void)loadPlanningField(gpkg, options); }).find("does not exist"),
            std::string::npos);
}

TEST_F(GdalFieldFiles, MissingOrUnitlessCrsIsAnError) {
  const std::string shp = convert("farm.shp", "-f 'ESRI Shapefile' -where \"name = 'farm'\"");
  fs::remove(dir_ / "farm.prj");
  std::string msg = errorOf([&] { (void)loadPlanningField(shp, options); });
  EXPECT_NE(msg.find("unknown CRS"), std::string::npos) << msg;
  // A projected CRS that names no linear unit.
  write(
      "farm.prj",
      R"(PROJCS["bare",GEOGCS["WGS 84",DATUM["WGS_1984",SPHEROID["WGS 84",6378137,298.257223563]],PRIMEM["Greenwich",0],UNIT["degree",0.0174532925199433]],PROJECTION["Transverse_Mercator"],PARAMETER["latitude_of_origin",0],PARAMETER["central_meridian",-105],PARAMETER["scale_factor",0.9996],PARAMETER["false_easting",500000],PARAMETER["false_northing",0]])");
  msg = errorOf([&] { (void)loadPlanningField(shp, options); });
  EXPECT_NE(msg.find("without linear units"), std::string::npos) << msg;
}

}  // namespace
}  // namespace swarmplan
