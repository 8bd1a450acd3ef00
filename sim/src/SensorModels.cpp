#include "SensorModels.hpp"

#include <algorithm>

#include "swarmplan/maps/SinCos.hpp"

namespace swarmplan::detail {

namespace {
Vec2 unit(double yaw) {
  return headingVector(yaw);
}
}  // namespace

SonarCone makeCone(const Vec2& apex, double aimYaw, double halfCone) {
  return {apex, unit(aimYaw), unit(aimYaw + halfCone), unit(aimYaw - halfCone)};
}

double coneSegmentDistance(const SonarCone& cone, const Vec2& a, const Vec2& b) {
  // The cone is the intersection of two half-planes through the apex: left of the right ray,
  // right of the left ray. Clip the segment's parameter range against both, then take the
  // distance to what is left.
  const Vec2 qa = a - cone.apex;
  const Vec2 ab = b - a;
  double t0 = 0.0, t1 = 1.0;
  auto clip = [&](double f0, double slope) {  // keep t with f0 + t * slope >= 0
    if (slope == 0.0) {
      if (f0 < 0.0) t1 = -1.0;
      return;
    }
    const double t = -f0 / slope;
    if (slope > 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
  };
  clip(cross(cone.right, qa), cross(cone.right, ab));
  clip(cross(qa, cone.left), cross(ab, cone.left));
  if (t0 > t1) return kNoHit;
  return distanceToSegment(cone.apex, a + t0 * ab, a + t1 * ab);
}

}  // namespace swarmplan::detail
