#pragma once
// LocalTangentPlane: field-frame ENU metres <-> WGS84 about a datum (the field origin), and
// the datum as the CLI takes it. Every geographic reader and writer goes through it: the
// exporters, plan.geojson, a field read in degrees (gis/), MAVLink missions. GeographicLib's
// LocalCartesian does the work, inside LocalTangentPlane.cpp only.
// Thread-safe: immutable after construction.

#include <memory>
#include <string>

#include "swarmplan/maps/Datum.hpp"
#include "swarmplan/maps/Geometry.hpp"

namespace swarmplan {

/// Parses "LAT,LON" or "LAT,LON,ALT" (degrees, degrees, metres); throws InputError naming
/// the text and what is wrong (count, not a number, out of range).
[[nodiscard]] Datum parseDatum(const std::string& text);
/// Throws InputError when a value is non-finite or out of range.
void validateDatum(const Datum& datum);

/// A geographic position: degrees and metres.
struct GeoPoint {
  double latitude = 0.0;
  double longitude = 0.0;
  double altitude = 0.0;
};

/// Field-frame ENU metres <-> WGS84 about a datum (a local tangent plane at the origin).
/// Immutable after construction; copyable.
class LocalTangentPlane {
 public:
  explicit LocalTangentPlane(const Datum& datum);  ///< validates the datum
  [[nodiscard]] GeoPoint toGeographic(const Vec2& enu, double up = 0.0) const;
  /// The east and north metres of a geographic point (its height is ignored).
  [[nodiscard]] Vec2 toLocal(const GeoPoint& point) const;
  [[nodiscard]] const Datum& datum() const { return datum_; }

 private:
  struct Projection;  // the GeographicLib projection, defined in LocalTangentPlane.cpp
  Datum datum_;
  std::shared_ptr<const Projection> projection_;
};

}  // namespace swarmplan
