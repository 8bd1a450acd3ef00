#pragma once
// Planar geometry on Eigen for the field frame (ENU, metres, radians; see docs/CONVENTIONS.md).
// Rings are stored without a repeated closing vertex. Free functions, no state; thread-safe.

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace swarmplan {

using Vec2 = Eigen::Vector2d;

/// Position (m) and yaw (rad, counter-clockwise from +x) in the field frame.
struct Pose2 {
  Vec2 position{0.0, 0.0};
  double yaw = 0.0;
};

/// A closed polygonal chain; the last vertex connects back to the first.
using Ring = std::vector<Vec2>;

/// An outer ring (counter-clockwise once repaired) and holes (clockwise once repaired).
struct PolygonWithHoles {
  Ring outer;
  std::vector<Ring> holes;

  /// The same vertices in the same order (no geometric equivalence).
  friend bool operator==(const PolygonWithHoles&, const PolygonWithHoles&) = default;
};

/// Axis-aligned box.
struct Box2 {
  Vec2 min{0.0, 0.0};
  Vec2 max{0.0, 0.0};
  [[nodiscard]] bool contains(const Vec2& p) const {
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
  }
  [[nodiscard]] Vec2 size() const { return max - min; }
};

inline constexpr double kPi = 3.14159265358979323846;

/// Wraps an angle to (-pi, pi].
[[nodiscard]] double wrapAngle(double radians);
/// wrapAngle() with its common case inline, for hot loops: for radians + pi in [0, 2 pi) the
/// fmod is exact (returns its argument), so this is bitwise the same value without the call.
/// Everything else, NaN and infinities included, goes to wrapAngle().
[[nodiscard]] inline double wrapAngleFast(double radians) {
  // |radians| <= 3 puts radians + pi in [0.14, 6.15], inside that case and away from its
  // -pi corner, with one test.
  if (radians <= 3.0 && radians >= -3.0) return (radians + kPi) - kPi;
  const double shifted = radians + kPi;
  if (shifted >= 0.0 && shifted < 2.0 * kPi) {
    const double a = shifted - kPi;
    return a == -kPi ? kPi : a;
  }
  return wrapAngle(radians);
}
[[nodiscard]] inline double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// Shoelace area: positive for counter-clockwise rings.
[[nodiscard]] double signedArea(const Ring& ring);
/// Area of the outer ring minus the holes (absolute values).
[[nodiscard]] double area(const PolygonWithHoles& polygon);
[[nodiscard]] Box2 bounds(const Ring& ring);
[[nodiscard]] double perimeter(const Ring& ring);

/// Even-odd point-in-ring test; points on the boundary may go either way.
[[nodiscard]] bool contains(const Ring& ring, const Vec2& p);
/// Inside the outer ring and outside every hole.
[[nodiscard]] bool contains(const PolygonWithHoles& polygon, const Vec2& p);

[[nodiscard]] double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b);
/// Closest point of segment ab to p.
[[nodiscard]] Vec2 closestPointOnSegment(const Vec2& p, const Vec2& a, const Vec2& b);
/// Distance from p to the nearest edge of the ring.
[[nodiscard]] double distanceToBoundary(const Ring& ring, const Vec2& p);
/// Distance from p to the nearest edge of the outer ring or of any hole.
[[nodiscard]] double distanceToBoundary(const PolygonWithHoles& polygon, const Vec2& p);

/// True when closed segments ab and cd share at least one point.
[[nodiscard]] bool segmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);
/// Parameter t along ab of the first crossing with cd, if the segments cross.
[[nodiscard]] std::optional<double> segmentIntersectionParam(const Vec2& a, const Vec2& b,
                                                             const Vec2& c, const Vec2& d);
/// Distance along a ray (origin, unit direction) to a segment, if it hits within maxRange.
[[nodiscard]] std::optional<double> raySegmentDistance(const Vec2& origin, const Vec2& dir,
                                                       const Vec2& a, const Vec2& b,
                                                       double maxRange);

/// True when no two non-adjacent edges of the ring touch and no adjacent edges overlap.
[[nodiscard]] bool isSimple(const Ring& ring);
/// True when some edge of a crosses or touches some edge of b.
[[nodiscard]] bool ringsIntersect(const Ring& a, const Ring& b);

/// Regular polygon approximating a disc, counter-clockwise.
[[nodiscard]] Ring regularPolygon(const Vec2& centre, double radius, int sides, double phase = 0.0);
/// Axis-aligned square, counter-clockwise.
[[nodiscard]] Ring squareRing(const Vec2& centre, double side);

}  // namespace swarmplan
