#pragma once
// A rover's heading as a unit vector and its body frame (x forward, y left), shared by the
// World's components. heading() is (cos, sin) by sinCos (maps/SinCos.hpp); RoverFrame::toLocal
// is the field-to-body transform with the cosine and sine computed once for many points.

#include <cmath>

#include "swarmplan/maps/Geometry.hpp"
#include "swarmplan/maps/SinCos.hpp"

namespace swarmplan::detail {

/// (cos, sin) of yaw.
inline Vec2 heading(double yaw) {
  return headingVector(yaw);
}

/// A pose's frame with its cosine and sine computed once, for many points.
struct RoverFrame {
  Vec2 origin;
  double c, s;
  explicit RoverFrame(const Pose2& pose)
      : origin(pose.position), c(std::cos(pose.yaw)), s(std::sin(pose.yaw)) {}
  /// From a heading already known as a unit vector (saves a sincos).
  RoverFrame(const Vec2& position, const Vec2& unitHeading)
      : origin(position), c(unitHeading.x()), s(unitHeading.y()) {}
  [[nodiscard]] Vec2 toLocal(const Vec2& p) const {
    const Vec2 d = p - origin;
    return Vec2(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  }
};

}  // namespace swarmplan::detail
