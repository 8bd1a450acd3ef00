#pragma once
// The one conversion of a field-frame point to a GeoJSON position (RFC 7946), shared by every
// GeoJSON writer that writes WGS84: plan.geojson, the geojson export, `swarmplan path`.

#include <array>

#include "swarmplan/formats/LocalTangentPlane.hpp"

namespace swarmplan {

/// Decimals of a GeoJSON position in degrees (RFC 7946's advice: about 1 cm).
inline constexpr int kGeoJsonDecimals = 7;

/// The GeoJSON position (RFC 7946) of a field-frame point: {longitude, latitude} in degrees
/// through `plane`, rounded to kGeoJsonDecimals, -0 as 0. Every GeoJSON writer that writes
/// WGS84 (plan.geojson, the geojson export, `swarmplan path`) goes through it.
[[nodiscard]] std::array<double, 2> geoJsonPosition(const LocalTangentPlane& plane,
                                                    const Vec2& enu);

}  // namespace swarmplan
