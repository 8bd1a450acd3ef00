#include "swarmplan/gis/GeographicField.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "swarmplan/formats/LocalTangentPlane.hpp"
#include "swarmplan/gis/GdalFieldReader.hpp"
#include "swarmplan/maps/Arena.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldIO.hpp"

namespace swarmplan {

namespace {

namespace fs = std::filesystem;

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string degrees(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

void checkRing(const Ring& ring, const std::string& what, const std::string& source) {
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Vec2& p = ring[k];
    if (!(p.x() >= -180.0 && p.x() <= 180.0) || !(p.y() >= -90.0 && p.y() <= 90.0))
      throw InputError(source + ": " + what + " position " + std::to_string(k + 1) + " (" +
                       degrees(p.x()) + ", " + degrees(p.y()) +
                       ") is out of range for WGS84 longitude, latitude (a file in local metres "
                       "says \"frame\": \"local-metres\")");
    if (std::abs(p.y()) >= 90.0)
      throw InputError(source + ": " + what + " touches a pole (latitude " + degrees(p.y()) +
                       "); a field must not reach or enclose a pole");
  }
  // A ring round a pole turns once round the axis: its longitude steps, each taken the short
  // way, add up to +-360 degrees (a ring that does not enclose a pole adds up to 0).
  double turn = 0.0;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
    turn += std::remainder(ring[i].x() - ring[j].x(), 360.0);
  if (std::abs(turn) > 180.0)
    throw InputError(source + ": " + what + " encloses the " +
                     (ring.front().y() > 0 ? "north" : "south") +
                     " pole; a field must not reach or enclose a pole");
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
    if (std::abs(ring[i].x() - ring[j].x()) > 180.0)
      throw InputError(source + ": " + what + " crosses the antimeridian (an edge from longitude " +
                       degrees(ring[j].x()) + " to " + degrees(ring[i].x()) +
                       "); split the field at 180 degrees or shift it");
}

Vec2 outerCentroid(const Ring& ring) {
  double a = 0.0;
  Vec2 c(0.0, 0.0);
  // Relative to the first vertex: keeps the sums well conditioned for small fields.
  const Vec2 o = ring.front();
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec2 p = ring[j] - o, q = ring[i] - o;
    const double w = cross(p, q);
    a += w;
    c += w * (p + q);
  }
  if (std::abs(a) <= 0.0) return o;
  return o + c / (3.0 * a);
}

/// A geometry in any frame -> a local field (and the datum it was projected about).
LoadedField fromGeometry(const FieldGeometry& geometry, const FieldLoadOptions& options,
                         const std::string& source) {
  if (geometry.crs == FieldCrs::LocalMetres)
    return {localField(geometry, source), options.datum, false, false};
  checkGeographic(geometry, source);
  const Datum datum = options.datum.value_or(centroidDatum(geometry));
  return {projectField(geometry, datum, source), datum, true, !options.datum};
}

}  // namespace

void checkGeographic(const FieldGeometry& geometry, const std::string& source) {
  if (geometry.region.outer.empty()) throw InputError(source + ": the field has no outer ring");
  checkRing(geometry.region.outer, "outer ring", source);
  for (std::size_t i = 0; i < geometry.region.holes.size(); ++i)
    checkRing(geometry.region.holes[i], "hole " + std::to_string(i + 1), source);
  if (geometry.zone) {
    const Vec2& c = geometry.zone->centre;
    if (!(c.x() >= -180.0 && c.x() <= 180.0) || !(c.y() > -90.0 && c.y() < 90.0))
      throw InputError(source + ": zone.centre (" + degrees(c.x()) + ", " + degrees(c.y()) +
                       ") is out of range for WGS84 longitude, latitude");
  }
}

Datum centroidDatum(const FieldGeometry& geometry) {
  const Vec2 c = outerCentroid(geometry.region.outer);
  Datum d;
  d.longitude = c.x();
  d.latitude = c.y();
  return d;
}

Field projectField(const FieldGeometry& geometry, const Datum& datum, const std::string& source) {
  const LocalTangentPlane plane(datum);
  auto project = [&](const Ring& ring) {
    Ring out;
    out.reserve(ring.size());
    for (const Vec2& p : ring) out.push_back(plane.toLocal({p.y(), p.x(), 0.0}));
    return out;
  };
  PolygonWithHoles region;
  region.outer = project(geometry.region.outer);
  for (const Ring& h : geometry.region.holes) region.holes.push_back(project(h));
  std::optional<CollectionZone> zone = geometry.zone;
  if (zone) zone->centre = plane.toLocal({zone->centre.y(), zone->centre.x(), 0.0});
  return Field::createWithOptionalZone(geometry.name, std::move(region), zone, source);
}

LoadedField loadPlanningField(const std::string& presetOrPath, const FieldLoadOptions& options) {
  const std::string& path = presetOrPath;
  const bool isPreset = std::any_of(arenaPresets().begin(), arenaPresets().end(),
                                    [&](const ArenaPreset& p) { return p.name == path; });
  const std::string ext = isPreset ? "" : lowerExtension(path);
  const bool gdal = !isPreset && ext != ".geojson" && ext != ".json" && ext != ".kml" &&
                    ext != ".yaml" && ext != ".yml";
  if (!options.layer.empty() && !gdal)
    throw InputError("--layer '" + options.layer + "': " + (isPreset ? "a preset" : path) +
                     " has no layers (--layer is for Shapefile, GeoPackage and KMZ files)");
  if (isPreset || ext == ".yaml" || ext == ".yml") {
    if (!options.feature.empty())
      throw InputError("--feature '" + options.feature + "': " + path +
                       " is not a GeoJSON, KML or GDAL file");
    return {loadField(path, options.seed), options.datum, false, false};
  }
  if (!fs::exists(path)) (void)loadField(path, options.seed);  // its error names the presets
  if (ext == ".geojson" || ext == ".json")
    return fromGeometry(
        parseGeoJsonGeometry(readTextFile(path), path, options.feature, FieldCrs::Wgs84), options,
        path);
  if (ext == ".kml")
    return fromGeometry(parseKmlGeometry(readTextFile(path), path, options.feature), options, path);
  return fromGeometry(readGdalFieldGeometry(path, options.layer, options.feature), options, path);
}

}  // namespace swarmplan
