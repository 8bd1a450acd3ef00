#pragma once
// Reading and writing fields. Formats (docs/FORMATS.md):
// - GeoJSON: a Polygon geometry, a Feature with one, or a FeatureCollection whose first Polygon
//   feature is the field; first ring outer, the rest holes; rings must be closed (first ==
//   last). A file is WGS84 (RFC 7946) unless it says "frame": "local-metres"
//   (FieldGeometry.hpp); the readers here return local fields only, geographic ones are
//   projected about a datum by gis/GeographicField.hpp. An optional Feature property
//   "zone": {"centre": [x, y], "side": s} sets the collection zone (none without it).
// - YAML: a mapping with `preset`, or `geojson: FILE`, or `outer`, `holes`, `zone` (local
//   metres; without a zone key the rules' 1 m zone at the origin).
// Every error is an InputError that names the source and the offending key or ring.

#include <cstdint>
#include <string>

#include "swarmplan/maps/Field.hpp"

namespace swarmplan {

/// Parses GeoJSON text in local metres (text that says nothing of its frame is taken as local
/// metres here; a file is not); `source` is named in errors.
[[nodiscard]] Field parseGeoJsonField(const std::string& text, const std::string& source);
/// Parses a YAML field mapping (the document's root is the mapping). Relative `geojson:` paths
/// are taken from `baseDir`; presets are built with `seed`.
[[nodiscard]] Field parseYamlField(const std::string& text, const std::string& source,
                                   const std::string& baseDir, std::uint64_t seed);
/// Reads a field file by extension: .geojson/.json (GeoJSON), .yaml/.yml (YAML).
[[nodiscard]] Field readFieldFile(const std::string& path, std::uint64_t seed = 1);
/// A preset name (see arenaPresets()) or a field file path.
[[nodiscard]] Field loadField(const std::string& presetOrPath, std::uint64_t seed = 1);
/// The field as a GeoJSON Feature (local metres, marked "frame": "local-metres"; outer ring
/// counter-clockwise, closed rings).
[[nodiscard]] std::string fieldToGeoJson(const Field& field);

/// Reads a whole file; throws InputError naming the path when it cannot be read or holds more
/// than limits::kMaxInputFileBytes (checked before reading, and while reading a pipe).
[[nodiscard]] std::string readTextFile(const std::string& path);
/// Writes `content` to a temporary beside `path`, then renames: all or nothing.
void writeFileAtomic(const std::string& path, const std::string& content);

}  // namespace swarmplan
