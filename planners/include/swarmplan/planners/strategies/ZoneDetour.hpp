#pragma once
// zoneDetour: the next waypoint of a drive that keeps clear of the collection zone. A searching
// rover turns away from the zone whenever its camera sees zone tags (avoidance.avoid_zone), so a
// strategy that sends it straight across the zone loses time to that turn, again and again.
// Field frame, metres, radians. Pure functions; thread-safe.

#include "swarmplan/maps/Geometry.hpp"

namespace swarmplan {

/// Distance from segment ab to the axis-aligned square of side `side` around `centre` (0 when
/// they touch).
[[nodiscard]] double distanceToSquare(const Vec2& a, const Vec2& b, const Vec2& centre,
                                      double side);

/// `to` when the straight leg from `from` stays at least `margin` from the zone square (side
/// `side`, centred on `centre`); otherwise the next point round the zone on the circle of
/// radius max(R, |from - centre|), R = half diagonal + margin + 0.2 m: up to 45 deg further
/// round towards `to`'s bearing, the shorter way (legs of 45 deg at R keep `margin` from the
/// corners). When that step would be shorter than 0.25 m (the rover is nearly on the target's
/// bearing): out to R when `from` lies more than 0.15 m inside it, else `to` itself (a target
/// next to the zone cannot be reached round it). So no leg but the last is shorter than a
/// waypoint tolerance, which the rover would count as reached at once.
[[nodiscard]] Vec2 zoneDetour(const Vec2& from, const Vec2& to, const Vec2& centre, double side,
                              double margin);

}  // namespace swarmplan
