#include "StaticObstacles.hpp"

#include "Tolerances.hpp"

namespace swarmplan::detail {

namespace {
constexpr int kStaticPasses = 4;
}  // namespace

StaticObstacles::StaticObstacles(const Field& field, const UniformGrid& grid)
    : field_(&field), edges_(field, grid) {}

bool StaticObstacles::clearOf(const Vec2& p, double radius) {
  bool clear = true;
  edges_.forEachNear(p, radius, [&](const Edge& e) {
    if (clear && distanceToSegment(p, e.a, e.b) < radius) clear = false;
  });
  return clear;
}

bool StaticObstacles::freeSegment(const Vec2& from, const Vec2& to, double radius) {
  bool free = true;
  const Vec2 lo = from.cwiseMin(to) - Vec2(radius, radius);
  const Vec2 hi = from.cwiseMax(to) + Vec2(radius, radius);
  edges_.forEach(lo, hi, [&](const Edge& e) {
    if (!free) return;
    if (segmentsIntersect(from, to, e.a, e.b) || distanceToSegment(to, e.a, e.b) < radius)
      free = false;
  });
  return free;
}

bool StaticObstacles::resolve(Vec2& p, double r, bool& wall, bool& rock) {
  for (int pass = 0; pass < kStaticPasses; ++pass) {
    bool moved = false;
    bool inside = true;  // computed lazily: only when an edge is too close
    bool insideKnown = false;
    edges_.forEachNear(p, r, [&](const Edge& e) {
      const Vec2 c = closestPointOnSegment(p, e.a, e.b);
      const Vec2 v = p - c;
      const double d = v.norm();
      if (d >= r - kContactEps) return;
      (e.kind == EdgeKind::Wall ? wall : rock) = true;
      if (!insideKnown) {
        inside = field_->contains(p);
        insideKnown = true;
      }
      if (inside && d > 1e-12) {
        p = c + (r / d) * v;  // out along the normal
      } else {
        // The centre went through (or sits on) the boundary: put it back on the free side,
        // which is left of every edge.
        const Vec2 along = (e.b - e.a).normalized();
        p = c + r * Vec2(-along.y(), along.x());
        insideKnown = false;
      }
      moved = true;
    });
    if (!moved) return true;
  }
  return field_->contains(p) && clearOf(p, r - kContactEps);
}

}  // namespace swarmplan::detail
