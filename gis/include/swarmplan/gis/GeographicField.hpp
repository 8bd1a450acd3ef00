#pragma once
// Fields from GIS files, for planning: a preset, YAML, GeoJSON (WGS84 unless marked local),
// KML, and through GDAL Shapefile, GeoPackage and KMZ. A geographic field is checked (ranges,
// no antimeridian or pole crossing) and projected onto the local tangent plane (ENU metres) at
// a datum: the one given, or by default the centroid of its outer ring at height 0. The datum
// travels with the plan (plan.json field.datum), so its exports convert back through it.
// Every error is an InputError naming the file and the problem (the CLI: one line, exit 2).

#include <cstdint>
#include <optional>
#include <string>

#include "swarmplan/maps/Datum.hpp"
#include "swarmplan/maps/Field.hpp"
#include "swarmplan/maps/FieldGeometry.hpp"

namespace swarmplan {

struct FieldLoadOptions {
  std::string layer;           ///< GDAL formats: a layer name or 0-based index; empty: the first
  std::string feature;         ///< a feature name or 0-based index; empty: the first polygon
  std::optional<Datum> datum;  ///< the origin for a geographic field; empty: its centroid
  std::uint64_t seed = 1;      ///< for presets with rocks
};

struct LoadedField {
  Field field;                     ///< local ENU metres
  std::optional<Datum> datum;      ///< the origin's WGS84 position: set for a geographic field,
                                   ///< or for a local one when a datum was given
  bool geographic = false;         ///< the file was in geographic (or projected) coordinates
  bool datumFromCentroid = false;  ///< the datum is the field's centroid (none was given)
};

/// Reads `presetOrPath` by extension (.geojson/.json, .kml, .kmz, .shp, .gpkg, .yaml/.yml;
/// any other through GDAL) and makes it a local Field.
[[nodiscard]] LoadedField loadPlanningField(const std::string& presetOrPath,
                                            const FieldLoadOptions& options);

/// Throws InputError when a WGS84 geometry has a coordinate out of range (longitude
/// [-180, 180], latitude [-90, 90]), touches a pole, or crosses the antimeridian (an edge
/// longer than 180 degrees in longitude, or rings that do).
void checkGeographic(const FieldGeometry& geometry, const std::string& source);

/// The centroid of the outer ring, in degrees (a planar centroid of longitude, latitude:
/// enough to pick an origin near the field), at height 0.
[[nodiscard]] Datum centroidDatum(const FieldGeometry& geometry);

/// The local field of a WGS84 geometry about `datum` (the zone's centre, when there is one,
/// is projected too; its side stays in metres).
[[nodiscard]] Field projectField(const FieldGeometry& geometry, const Datum& datum,
                                 const std::string& source);

}  // namespace swarmplan
