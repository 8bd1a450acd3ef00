#pragma once
// The geometry and noise processes behind the simulated sensors (docs/SIMULATOR.md):
// sonar cone ranges to segments and discs, the camera's ground footprint, the GPS drift
// (Ornstein-Uhlenbeck) and the IMU's random-walk heading bias. Pure functions and small value
// types; the World owns one state per rover and draws from that rover's sensor stream.

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>

#include "swarmplan/maps/Geometry.hpp"
#include "swarmplan/maps/Random.hpp"

namespace swarmplan::detail {

inline constexpr double kNoHit = std::numeric_limits<double>::infinity();

/// A sonar cone: apex, unit aim and the unit directions of its two boundary rays.
struct SonarCone {
  Vec2 apex{0.0, 0.0};
  Vec2 aim{1.0, 0.0};
  Vec2 left{1.0, 0.0};   ///< aim rotated by +halfCone
  Vec2 right{1.0, 0.0};  ///< aim rotated by -halfCone
};

[[nodiscard]] SonarCone makeCone(const Vec2& apex, double aimYaw, double halfCone);

/// Distance from the apex to the nearest point of segment ab inside the cone (half-angle
/// below 90 degrees); kNoHit when no part of the segment is inside.
[[nodiscard]] double coneSegmentDistance(const SonarCone& cone, const Vec2& a, const Vec2& b);

/// Distance from the apex to the nearest point of the disc (centre, radius) inside the cone;
/// kNoHit when the disc does not reach into the cone.
[[nodiscard]] inline double coneDiscDistance(const SonarCone& cone, const Vec2& centre,
                                             double radius) {
  const Vec2 q = centre - cone.apex;
  const double d2 = q.squaredNorm();
  if (d2 <= radius * radius) return 0.0;
  // The centre inside the cone: the nearest point of the disc is on the line to the centre.
  if (cross(cone.right, q) >= 0.0 && cross(q, cone.left) >= 0.0) return std::sqrt(d2) - radius;
  // Otherwise the nearest point inside the cone lies on one of its boundary rays.
  double best = kNoHit;
  for (const Vec2& ray : {cone.left, cone.right}) {
    const double t = q.dot(ray);
    if (t <= 0.0) continue;
    const double perp2 = d2 - t * t;
    if (perp2 > radius * radius) continue;
    best = std::min(best, t - std::sqrt(radius * radius - perp2));
  }
  return best;
}

/// GPS drift per axis: an Ornstein-Uhlenbeck process with stationary std. deviation `sigma`
/// and correlation time `tau` (s), sampled exactly over any interval.
struct GpsDrift {
  Vec2 value{0.0, 0.0};
  /// Starts in the stationary distribution so that statistics do not depend on run time.
  void start(Rng& rng, double sigma) {
    value = Vec2(rng.normal(0.0, sigma), rng.normal(0.0, sigma));
  }
  void advance(Rng& rng, double dt, double sigma, double tau) {
    const Step s = step(dt, sigma, tau);
    advance(rng, s);
  }
  /// The factors of an advance over dt, for a caller that advances by the same dt many times.
  struct Step {
    double phi = 0.0;
    double innovation = 0.0;
  };
  [[nodiscard]] static Step step(double dt, double sigma, double tau) {
    const double phi = tau > 0.0 ? std::exp(-dt / tau) : 0.0;
    return {phi, sigma * std::sqrt(std::max(0.0, 1.0 - phi * phi))};
  }
  void advance(Rng& rng, const Step& s) {
    value = Vec2(s.phi * value.x() + rng.normal(0.0, s.innovation),
                 s.phi * value.y() + rng.normal(0.0, s.innovation));
  }
};

/// IMU heading bias: a random walk with `rate` rad/s^(1/2), starting at zero.
struct ImuBias {
  double value = 0.0;
  void advance(Rng& rng, double dt, double rate) {
    if (rate > 0.0) value += rng.normal(0.0, rate * std::sqrt(dt));
  }
};

}  // namespace swarmplan::detail
