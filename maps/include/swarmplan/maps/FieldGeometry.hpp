#pragma once
// FieldGeometry: a field polygon as a file holds it, before it becomes a Field: in local
// metres, or in WGS84 longitude (x) and latitude (y) in degrees, to be projected onto the
// local tangent plane at a datum (gis/GeographicField.hpp). The text readers here know
// GeoJSON and KML; Shapefile, GeoPackage and KMZ go through GDAL (gis/GdalFieldReader.hpp).
//
// Which feature: `feature` empty takes the first polygon; digits take that feature by its
// 0-based position in the file; anything else the first feature whose name (GeoJSON
// properties.name, KML <name>) equals it. A MultiPolygon of one polygon counts as a polygon.
// Every error is an InputError that names the source and what is wrong.

#include <optional>
#include <string>

#include "swarmplan/maps/Field.hpp"

namespace swarmplan {

/// What the coordinates of a FieldGeometry are.
enum class FieldCrs {
  LocalMetres,  ///< field-frame ENU metres
  Wgs84,        ///< x longitude, y latitude, degrees (RFC 7946 order)
};

struct FieldGeometry {
  std::string name;
  PolygonWithHoles region;             ///< first ring outer, the rest holes; rings open
  std::optional<CollectionZone> zone;  ///< centre in the region's coordinates, side in metres
  FieldCrs crs = FieldCrs::LocalMetres;
};

/// GeoJSON: a Polygon, a Feature or a FeatureCollection. The coordinates are WGS84 (RFC 7946)
/// unless the document says otherwise: the member "frame" ("local-metres" or "wgs84") at the
/// top level or in the chosen feature's properties, or a legacy "crs" member naming CRS84 or
/// EPSG:4326 (any other CRS is an error). `unmarked` is the frame of a document that says
/// nothing.
[[nodiscard]] FieldGeometry parseGeoJsonGeometry(const std::string& text, const std::string& source,
                                                 const std::string& feature, FieldCrs unmarked);

/// KML 2.2: the Polygon of a Placemark (outerBoundaryIs, innerBoundaryIs), always WGS84.
[[nodiscard]] FieldGeometry parseKmlGeometry(const std::string& text, const std::string& source,
                                             const std::string& feature);

/// Field::create for a geometry in local metres (throws InputError when it is WGS84).
[[nodiscard]] Field localField(const FieldGeometry& geometry, const std::string& source);

}  // namespace swarmplan
