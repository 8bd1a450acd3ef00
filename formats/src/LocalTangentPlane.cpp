// LocalTangentPlane: the only place GeographicLib is used (ENU metres <-> WGS84).
#include <GeographicLib/LocalCartesian.hpp>

#include "swarmplan/formats/LocalTangentPlane.hpp"

namespace swarmplan {

struct LocalTangentPlane::Projection {
  GeographicLib::LocalCartesian cartesian;
};

LocalTangentPlane::LocalTangentPlane(const Datum& datum) : datum_(datum) {
  validateDatum(datum);
  projection_ = std::make_shared<const Projection>(
      Projection{GeographicLib::LocalCartesian(datum.latitude, datum.longitude, datum.altitude)});
}

GeoPoint LocalTangentPlane::toGeographic(const Vec2& enu, double up) const {
  GeoPoint g;
  projection_->cartesian.Reverse(enu.x(), enu.y(), up, g.latitude, g.longitude, g.altitude);
  return g;
}

Vec2 LocalTangentPlane::toLocal(const GeoPoint& point) const {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  // On the ground of the datum: the height written in a file is relative or absent.
  projection_->cartesian.Forward(point.latitude, point.longitude, datum_.altitude, x, y, z);
  return {x, y};
}

}  // namespace swarmplan
