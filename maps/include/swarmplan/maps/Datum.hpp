#pragma once
// Datum: the WGS84 position of the field frame's origin. A field read in geographic
// coordinates is projected onto the local tangent plane (ENU) at its datum, and every
// geographic export of a plan converts back through the same datum (docs/CONVENTIONS.md).
// Plain data; its text and range checks live with the local tangent plane
// (formats/LocalTangentPlane.hpp).

namespace swarmplan {

/// WGS84 position of the field origin: degrees and metres (ellipsoidal height).
struct Datum {
  double latitude = 0.0;   ///< degrees, [-90, 90]
  double longitude = 0.0;  ///< degrees, [-180, 180]
  double altitude = 0.0;   ///< metres, finite
};

}  // namespace swarmplan
