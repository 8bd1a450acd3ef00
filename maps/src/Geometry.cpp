#include "swarmplan/maps/Geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarmplan {

double wrapAngle(double radians) {
  double a = std::fmod(radians + kPi, 2.0 * kPi);
  if (a < 0.0) a += 2.0 * kPi;
  a -= kPi;
  return a == -kPi ? kPi : a;
}

double signedArea(const Ring& ring) {
  const std::size_t n = ring.size();
  if (n < 3) return 0.0;
  double twice = 0.0;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) twice += cross(ring[j], ring[i]);
  return 0.5 * twice;
}

double area(const PolygonWithHoles& polygon) {
  double a = std::abs(signedArea(polygon.outer));
  for (const Ring& h : polygon.holes) a -= std::abs(signedArea(h));
  return a;
}

Box2 bounds(const Ring& ring) {
  Box2 box;
  if (ring.empty()) return box;
  box.min = box.max = ring.front();
  for (const Vec2& p : ring) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  return box;
}

double perimeter(const Ring& ring) {
  double total = 0.0;
  const std::size_t n = ring.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) total += (ring[i] - ring[j]).norm();
  return total;
}

bool contains(const Ring& ring, const Vec2& p) {
  bool inside = false;
  const std::size_t n = ring.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = ring[i];
    const Vec2& b = ring[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

bool contains(const PolygonWithHoles& polygon, const Vec2& p) {
  if (!contains(polygon.outer, p)) return false;
  return std::none_of(polygon.holes.begin(), polygon.holes.end(),
                      [&](const Ring& h) { return contains(h, p); });
}

Vec2 closestPointOnSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return a;
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  return (p - closestPointOnSegment(p, a, b)).norm();
}

double distanceToBoundary(const Ring& ring, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = ring.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
    best = std::min(best, distanceToSegment(p, ring[j], ring[i]));
  return best;
}

double distanceToBoundary(const PolygonWithHoles& polygon, const Vec2& p) {
  double best = distanceToBoundary(polygon.outer, p);
  for (const Ring& h : polygon.holes) best = std::min(best, distanceToBoundary(h, p));
  return best;
}

namespace {
int orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double v = cross(b - a, c - a);
  const double scale = std::max({std::abs(b.x() - a.x()), std::abs(b.y() - a.y()),
                                 std::abs(c.x() - a.x()), std::abs(c.y() - a.y()), 1e-300});
  if (std::abs(v) <= 1e-12 * scale * scale) return 0;
  return v > 0 ? 1 : -1;
}
bool onSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}
}  // namespace

bool segmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int o1 = orientation(a, b, c);
  const int o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a);
  const int o4 = orientation(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && onSegment(a, b, c)) return true;
  if (o2 == 0 && onSegment(a, b, d)) return true;
  if (o3 == 0 && onSegment(c, d, a)) return true;
  if (o4 == 0 && onSegment(c, d, b)) return true;
  return false;
}

std::optional<double> segmentIntersectionParam(const Vec2& a, const Vec2& b, const Vec2& c,
                                               const Vec2& d) {
  const Vec2 r = b - a;
  const Vec2 s = d - c;
  const double denom = cross(r, s);
  if (std::abs(denom) < 1e-15) return std::nullopt;
  const double t = cross(c - a, s) / denom;
  const double u = cross(c - a, r) / denom;
  if (t < 0.0 || t > 1.0 || u < 0.0 || u > 1.0) return std::nullopt;
  return t;
}

std::optional<double> raySegmentDistance(const Vec2& origin, const Vec2& dir, const Vec2& a,
                                         const Vec2& b, double maxRange) {
  const Vec2 s = b - a;
  const double denom = cross(dir, s);
  if (std::abs(denom) < 1e-15) return std::nullopt;
  const double t = cross(a - origin, s) / denom;
  const double u = cross(a - origin, dir) / denom;
  if (t < 0.0 || t > maxRange || u < 0.0 || u > 1.0) return std::nullopt;
  return t;
}

bool isSimple(const Ring& ring) {
  const std::size_t n = ring.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = ring[i];
    const Vec2& b = ring[(i + 1) % n];
    if ((b - a).squaredNorm() == 0.0) return false;
    for (std::size_t j = i + 1; j < n; ++j) {
      const Vec2& c = ring[j];
      const Vec2& d = ring[(j + 1) % n];
      const bool adjacent = (j == i + 1) || (i == 0 && j == n - 1);
      if (adjacent) {
        // Adjacent edges share one vertex; they must not fold back onto each other.
        const Vec2 shared = (j == i + 1) ? b : a;
        const Vec2 p = (j == i + 1) ? a : b;
        const Vec2 q = (j == i + 1) ? d : c;
        if (orientation(p, shared, q) == 0 && (p - shared).dot(q - shared) > 0.0) return false;
        continue;
      }
      if (segmentsIntersect(a, b, c, d)) return false;
    }
  }
  return true;
}

bool ringsIntersect(const Ring& a, const Ring& b) {
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  for (std::size_t i = 0, pi = n - 1; i < n; pi = i++)
    for (std::size_t j = 0, pj = m - 1; j < m; pj = j++)
      if (segmentsIntersect(a[pi], a[i], b[pj], b[j])) return true;
  return false;
}

Ring regularPolygon(const Vec2& centre, double radius, int sides, double phase) {
  Ring ring;
  ring.reserve(static_cast<std::size_t>(sides));
  for (int k = 0; k < sides; ++k) {
    const double a = phase + 2.0 * kPi * k / sides;
    ring.emplace_back(centre.x() + radius * std::cos(a), centre.y() + radius * std::sin(a));
  }
  return ring;
}

Ring squareRing(const Vec2& centre, double side) {
  const double h = 0.5 * side;
  return {Vec2(centre.x() - h, centre.y() - h), Vec2(centre.x() + h, centre.y() - h),
          Vec2(centre.x() + h, centre.y() + h), Vec2(centre.x() - h, centre.y() + h)};
}

}  // namespace swarmplan
