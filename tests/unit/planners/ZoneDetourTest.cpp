// zoneDetour: drives round the collection zone keep their margin and arrive.

#include <gtest/gtest.h>

#include <cmath>

#include "swarmplan/maps/Random.hpp"
#include "swarmplan/planners/strategies/ZoneDetour.hpp"

using namespace swarmplan;

TEST(ZoneDetour, DistanceToTheSquare) {
  const Vec2 c(1.0, -1.0);
  EXPECT_DOUBLE_EQ(distanceToSquare({3.0, -1.0}, {3.0, 5.0}, c, 1.0), 1.5);    // beside it
  EXPECT_DOUBLE_EQ(distanceToSquare({-3.0, -1.0}, {5.0, -1.0}, c, 1.0), 0.0);  // through it
  EXPECT_DOUBLE_EQ(distanceToSquare({1.2, -1.1}, {9.0, 9.0}, c, 1.0), 0.0);    // from inside
  EXPECT_NEAR(distanceToSquare({2.5, 1.0}, {2.5, 1.0}, c, 1.0), std::hypot(1.0, 1.5), 1e-12);
}

// From anywhere outside the detour circle to anywhere outside it, following zoneDetour reaches
// the target in at most six legs (four of 45 deg, a short one, the last straight one), and no leg
// comes closer than the margin to the zone. A straight leg would have crossed the zone in many
// cases.
TEST(ZoneDetour, LegsKeepTheMarginAndArrive) {
  const Vec2 centre(0.3, -0.2);
  const double side = 1.0, margin = 0.5;
  const double radius = std::sqrt(0.5) * side + margin + 0.2;
  Rng rng(12);
  int crossing = 0;
  for (int i = 0; i < 5000; ++i) {
    auto outside = [&] {
      const double r = rng.uniform(radius, 7.0), a = rng.uniform(-kPi, kPi);
      return Vec2(centre + r * Vec2(std::cos(a), std::sin(a)));
    };
    const Vec2 from = outside(), to = outside();
    if (distanceToSquare(from, to, centre, side) < margin) ++crossing;
    Vec2 pos = from;
    int legs = 0;
    while (pos != to) {
      const Vec2 next = zoneDetour(pos, to, centre, side, margin);
      ASSERT_GE(distanceToSquare(pos, next, centre, side), margin - 1e-9)
          << pos.transpose() << " -> " << next.transpose() << " towards " << to.transpose();
      pos = next;
      ASSERT_LE(++legs, 6);
    }
  }
  EXPECT_GT(crossing, 500);
}

// From inside the circle (just after a drop-off) the first leg goes out and round; no leg is
// shorter than a waypoint tolerance (0.15 m), which the rover would count as reached at once.
TEST(ZoneDetour, FromInsideTheCircleItStepsOutAndRound) {
  const Vec2 centre(0.0, 0.0);
  const double radius = std::sqrt(0.5) + 0.7;
  const Vec2 w = zoneDetour({0.9, 0.0}, {-4.0, 0.1}, centre, 1.0, 0.5);
  EXPECT_NEAR(w.norm(), radius, 1e-12);
  EXPECT_NEAR(std::atan2(w.y(), w.x()), kPi / 4, 1e-12);  // the shorter way round: north
  const Vec2 out = zoneDetour({0.9, 0.0}, {4.0, 0.02}, centre, 1.0, 0.5);  // on the bearing
  EXPECT_NEAR(out.x(), radius, 1e-12);
  // A clear leg is left alone, even from inside the circle.
  EXPECT_EQ(zoneDetour({0.9, 1.2}, {4.0, 1.2}, centre, 1.0, 0.5), Vec2(4.0, 1.2));
  Rng rng(5);
  for (int i = 0; i < 5000; ++i) {
    const double r = rng.uniform(0.6, 1.5), a = rng.uniform(-kPi, kPi);
    const double rt = rng.uniform(1.3, 7.0), at = rng.uniform(-kPi, kPi);
    const Vec2 from = r * Vec2(std::cos(a), std::sin(a)),
               to = rt * Vec2(std::cos(at), std::sin(at));
    const Vec2 next = zoneDetour(from, to, centre, 1.0, 0.5);
    if (next != to) {
      ASSERT_GT((next - from).norm(), 0.15) << from.transpose() << " " << to.transpose();
    }
  }
}
