#pragma once
// The ray model of a sonar (SonarParams::rays > 0, Gazebo's ray sensor): distances along one
// ray to a segment and to a disc. Pure functions; units m; `dir` is a unit vector.

#include <cmath>
#include <limits>

#include "swarmplan/maps/Geometry.hpp"

namespace swarmplan::detail {

/// Distance along the ray from `origin` in direction `dir` to segment ab; infinity if missed.
[[nodiscard]] inline double raySegmentDistance(const Vec2& origin, const Vec2& dir, const Vec2& a,
                                               const Vec2& b) {
  const Vec2 e = b - a;
  const double denom = cross(dir, e);
  const Vec2 w = a - origin;
  if (std::abs(denom) < 1e-12) return std::numeric_limits<double>::infinity();  // parallel
  const double t = cross(w, e) / denom;                                         // along the ray
  const double s = cross(w, dir) / denom;                                       // along the segment
  if (t < 0.0 || s < 0.0 || s > 1.0) return std::numeric_limits<double>::infinity();
  return t;
}

/// Distance along the ray to the disc (centre, radius); 0 from inside; infinity if missed.
[[nodiscard]] inline double rayDiscDistance(const Vec2& origin, const Vec2& dir, const Vec2& centre,
                                            double radius) {
  const Vec2 q = centre - origin;
  const double c = q.squaredNorm() - radius * radius;
  if (c <= 0.0) return 0.0;
  const double b = q.dot(dir);
  if (b <= 0.0) return std::numeric_limits<double>::infinity();
  const double disc = b * b - c;
  if (disc < 0.0) return std::numeric_limits<double>::infinity();
  return b - std::sqrt(disc);
}

}  // namespace swarmplan::detail
