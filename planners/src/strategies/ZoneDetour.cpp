#include "swarmplan/planners/strategies/ZoneDetour.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace swarmplan {

double distanceToSquare(const Vec2& a, const Vec2& b, const Vec2& centre, double side) {
  const double h = 0.5 * side;
  const std::array<Vec2, 4> corner{centre + Vec2(-h, -h), centre + Vec2(h, -h), centre + Vec2(h, h),
                                   centre + Vec2(-h, h)};
  auto inside = [&](const Vec2& p) {
    return std::abs(p.x() - centre.x()) <= h && std::abs(p.y() - centre.y()) <= h;
  };
  if (inside(a) || inside(b)) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    const Vec2& c0 = corner[static_cast<std::size_t>(i)];
    const Vec2& c1 = corner[static_cast<std::size_t>((i + 1) % 4)];
    if (segmentsIntersect(a, b, c0, c1)) return 0.0;
    d = std::min({d, distanceToSegment(a, c0, c1), distanceToSegment(b, c0, c1),
                  distanceToSegment(c0, a, b)});
  }
  return d;
}

Vec2 zoneDetour(const Vec2& from, const Vec2& to, const Vec2& centre, double side, double margin) {
  if (distanceToSquare(from, to, centre, side) >= margin) return to;
  const double radius = std::sqrt(0.5) * side + margin + 0.2;
  const Vec2 out = from - centre;
  const double r = out.norm();
  if (r < 1e-9) return to;
  const double bearing = std::atan2(out.y(), out.x());
  const Vec2 target = to - centre;
  const double delta = wrapAngle(std::atan2(target.y(), target.x()) - bearing);
  const double turn = std::min(std::abs(delta), kPi / 4);
  const double around = std::max(r, radius);
  if (2.0 * around * std::sin(0.5 * turn) < 0.25) {
    // On the target's bearing already: out to the circle first if inside it (by more than a
    // waypoint tolerance), else straight on (the target lies next to the zone).
    return r < radius - 0.15 ? Vec2(centre + radius * out / r) : to;
  }
  const double a = bearing + (delta < 0.0 ? -turn : turn);
  return centre + around * Vec2(std::cos(a), std::sin(a));
}

}  // namespace swarmplan
