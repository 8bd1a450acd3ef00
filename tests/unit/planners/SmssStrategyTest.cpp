#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Field.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/planners/strategies/SmssStrategy.hpp"

using namespace swarmplan;

namespace {

// A home estimate off the field origin, so that a strategy measuring from (0, 0) fails.
const Vec2 kHome(1.0, -0.5);

SearchContext at(const Vec2& p, double yaw = 0.0) {
  SearchContext ctx;
  ctx.home = kHome;
  ctx.pose = Pose2{p, yaw};
  return ctx;
}

Vec2 atRadius(double r, double angle) {
  return kHome + r * Vec2(std::cos(angle), std::sin(angle));
}

// Signed radial component of a step: > 0 away from home, < 0 towards it.
double radial(const Vec2& from, const Vec2& to) {
  return (to - from).dot((from - kHome).normalized());
}

}  // namespace

TEST(SmssStrategy, ZoneOneWaypointsLieInTheAwayHalfPlaneWithinMaxStep) {
  SmssParams p;
  StrategySetup setup;
  setup.seed = 5;
  SmssStrategy s(setup, p);
  Rng where(77);
  const int n = 20000;
  double sumDist = 0.0, sumRadial = 0.0;
  int nearTangent = 0;
  for (int i = 0; i < n; ++i) {
    const Vec2 from = atRadius(where.uniform(0.05, p.innerRadius - 1e-6), where.uniform(-kPi, kPi));
    const SearchProposal w = s.nextWaypoint(at(from));
    ASSERT_FALSE(w.finished);
    const Vec2 d = w.waypoint - from;
    ASSERT_LE(d.norm(), p.maxStep);
    ASSERT_GE(radial(from, w.waypoint), -1e-12)
        << from.transpose() << " -> " << w.waypoint.transpose();
    sumDist += d.norm();
    if (d.norm() > 1e-9) {
      const double c = radial(from, w.waypoint) / d.norm();  // cos of the angle off "away"
      sumRadial += c;
      if (c < 0.2) ++nearTangent;
    }
  }
  // Uniform distance in [0, 1.5): mean 0.75. Uniform direction over the half-plane: the mean of
  // cos(phi) is 2/pi and P(cos(phi) < 0.2) = 1 - 2 acos(0.2)/pi ~ 0.128, so draws do reach the
  // sides of the half-plane instead of bunching around straight out.
  EXPECT_NEAR(sumDist / n, 0.5 * p.maxStep, 0.02);
  EXPECT_NEAR(sumRadial / n, 2.0 / kPi, 0.01);
  EXPECT_NEAR(static_cast<double>(nearTangent) / n, 1.0 - 2.0 * std::acos(0.2) / kPi, 0.01);
}

TEST(SmssStrategy, ZoneThreeWaypointsLieInTheTowardHalfPlaneWithinMaxStep) {
  SmssParams p;
  StrategySetup setup;
  setup.seed = 6;
  SmssStrategy s(setup, p);
  Rng where(78);
  const int n = 20000;
  double sumRadial = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec2 from = atRadius(where.uniform(p.outerRadius + 1e-6, 20.0), where.uniform(-kPi, kPi));
    const SearchProposal w = s.nextWaypoint(at(from));
    ASSERT_LE((w.waypoint - from).norm(), p.maxStep);
    const double rad = radial(from, w.waypoint);
    ASSERT_LE(rad, 1e-12) << from.transpose() << " -> " << w.waypoint.transpose();
    sumRadial += rad;
  }
  // E[d cos(phi)] = 0.75 * 2/pi towards home.
  EXPECT_NEAR(sumRadial / n, -0.5 * p.maxStep * 2.0 / kPi, 0.02);
}

TEST(SmssStrategy, ZoneTwoKeepsTheModeOfTheZoneTheRoverCameFrom) {
  SmssParams p;
  StrategySetup setup;
  setup.seed = 7;
  Rng where(79);
  auto zoneTwo = [&] {
    return atRadius(where.uniform(p.innerRadius, p.outerRadius), where.uniform(-kPi, kPi));
  };
  {  // starts in zone 2: outward
    SmssStrategy s(setup, p);
    for (int i = 0; i < 2000; ++i) {
      const Vec2 from = zoneTwo();
      ASSERT_GE(radial(from, s.nextWaypoint(at(from)).waypoint), -1e-12);
    }
  }
  SmssStrategy s(setup, p);
  for (int round = 0; round < 3; ++round) {
    s.nextWaypoint(at(atRadius(0.5 * p.innerRadius, 1.0)));  // zone 1: outward from here on
    for (int i = 0; i < 2000; ++i) {
      const Vec2 from = zoneTwo();
      ASSERT_GE(radial(from, s.nextWaypoint(at(from)).waypoint), -1e-12) << "round " << round;
    }
    s.nextWaypoint(at(atRadius(p.outerRadius + 1.0, -2.0)));  // zone 3: inward from here on
    for (int i = 0; i < 2000; ++i) {
      const Vec2 from = zoneTwo();
      ASSERT_LE(radial(from, s.nextWaypoint(at(from)).waypoint), 1e-12) << "round " << round;
    }
  }
}

TEST(SmssStrategy, ClosedLoopWalkSwitchesOnlyAtTheZoneEdges) {
  // Feed each waypoint back as the pose: every step's direction must follow the last zone the
  // walk was in (outward after zone 1, inward after zone 3), and the walk must visit both.
  SmssParams p;
  StrategySetup setup;
  setup.seed = 8;
  SmssStrategy s(setup, p);
  Vec2 pos = kHome + Vec2(0.3, 0.0);
  bool outward = true;
  int crossings = 0;
  for (int i = 0; i < 20000; ++i) {
    const double r = (pos - kHome).norm();
    if (r < p.innerRadius && !outward) {
      outward = true;
      ++crossings;
    }
    if (r > p.outerRadius && outward) {
      outward = false;
      ++crossings;
    }
    const Vec2 next = s.nextWaypoint(at(pos)).waypoint;
    if (outward)
      ASSERT_GE(radial(pos, next), -1e-12) << "step " << i << " r " << r;
    else
      ASSERT_LE(radial(pos, next), 1e-12) << "step " << i << " r " << r;
    pos = next;
  }
  EXPECT_GE(crossings, 20);
}

TEST(SmssStrategy, SiteFidelityReturnsToTheLastPickupWithThatSitesMode) {
  SmssParams p;
  StrategySetup setup;
  setup.seed = 9;
  SmssStrategy s(setup, p);
  const Vec2 nearHome = atRadius(0.5, 0.0);
  EXPECT_FALSE(s.resumeTarget(at(nearHome)).has_value());

  // Picked up far out (zone 3), dropped off at home: back to the site, then inward.
  const Vec2 far = atRadius(p.outerRadius + 0.5, 0.3);
  s.nextWaypoint(at(far));
  s.onPickup(at(far), far);
  s.nextWaypoint(at(nearHome));  // searching near home in between sets the outward mode
  s.onDropoff(at(nearHome));
  ASSERT_EQ(s.resumeTarget(at(nearHome)), std::optional<Vec2>(far));
  EXPECT_EQ(s.mode(), SmssStrategy::Mode::Inward);

  // Picked up in zone 2 while coming in from zone 3: the site's mode is inward.
  const Vec2 middle = atRadius(0.5 * (p.innerRadius + p.outerRadius), 2.0);
  s.nextWaypoint(at(far));
  s.onPickup(at(middle), middle);
  s.nextWaypoint(at(nearHome));
  ASSERT_EQ(s.resumeTarget(at(nearHome)), std::optional<Vec2>(middle));
  for (int i = 0; i < 500; ++i)
    ASSERT_LE(radial(middle, s.nextWaypoint(at(middle)).waypoint), 1e-12);

  // Picked up in zone 1: outward from the site even after an inward stretch.
  const Vec2 inner = atRadius(0.5 * p.innerRadius, -1.0);
  s.onPickup(at(inner), inner);
  s.nextWaypoint(at(far));
  ASSERT_EQ(s.resumeTarget(at(nearHome)), std::optional<Vec2>(inner));
  EXPECT_EQ(s.mode(), SmssStrategy::Mode::Outward);

  p.siteFidelity = false;
  SmssStrategy t(setup, p);
  t.onPickup(at(far), far);
  EXPECT_FALSE(t.resumeTarget(at(nearHome)).has_value());
}

TEST(SmssStrategy, WaypointsStayInsideTheFieldAwayFromWallsAndRocks) {
  const Field field = Field::create(
      "arena", PolygonWithHoles{squareRing({0, 0}, 15.0), {squareRing({4.0, 2.0}, 1.0)}},
      CollectionZone{});
  SmssParams p;
  StrategySetup setup;
  setup.seed = 10;
  setup.field = &field;
  SmssStrategy s(setup, p);
  Vec2 pos(6.8, 6.8);  // a corner, zone 3
  SearchContext ctx;
  for (int i = 0; i < 20000; ++i) {
    ctx.pose.position = pos;
    const Vec2 next = s.nextWaypoint(ctx).waypoint;
    ASSERT_TRUE(field.contains(next)) << next.transpose();
    ASSERT_GE(field.clearance(next), p.wallMargin - 1e-9) << next.transpose();
    pos = next;
  }
  // A field smaller than zone 1: always outward, always pushing against the walls.
  const Field small =
      Field::create("small", PolygonWithHoles{squareRing({0, 0}, 3.0), {}}, CollectionZone{});
  setup.field = &small;
  SmssStrategy t(setup, p);
  pos = Vec2(0.2, 0.1);
  for (int i = 0; i < 5000; ++i) {
    ctx.pose.position = pos;
    const Vec2 next = t.nextWaypoint(ctx).waypoint;
    ASSERT_TRUE(small.contains(next)) << next.transpose();
    ASSERT_GE(small.clearance(next), p.wallMargin - 1e-9) << next.transpose();
    pos = next;
  }
}

TEST(SmssStrategy, StreamsAreReproducibleAndPerRover) {
  auto trace = [](int id, std::uint64_t seed) {
    StrategySetup setup;
    setup.id = RoverId{id};
    setup.seed = seed;
    SmssStrategy s(setup, SmssParams{});
    std::vector<Vec2> out;
    Vec2 pos = kHome;
    for (int i = 0; i < 200; ++i) {
      pos = s.nextWaypoint(at(pos)).waypoint;
      out.push_back(pos);
    }
    return out;
  };
  EXPECT_EQ(trace(0, 9), trace(0, 9));
  EXPECT_NE(trace(0, 9), trace(1, 9));
  EXPECT_NE(trace(0, 9), trace(0, 10));
}

TEST(SmssStrategy, RejectsRadiiInTheWrongOrder) {
  SmssParams p;
  p.innerRadius = 6.0;
  p.outerRadius = 2.0;
  EXPECT_THROW({ SmssStrategy s(StrategySetup{}, p); }, InputError);
  p.innerRadius = 2.0;
  p.outerRadius = 6.0;
  p.maxStep = 0.0;
  EXPECT_THROW({ SmssStrategy s(StrategySetup{}, p); }, InputError);
}

TEST(SmssStrategy, DescribesItsParameters) {
  SmssParams p;
  ParameterTable table;
  p.describe(table, "strategy.smss.");
  for (const char* name :
       {"inner_radius", "outer_radius", "max_step", "wall_margin", "site_fidelity"})
    EXPECT_TRUE(table.has(std::string("strategy.smss.") + name)) << name;
  table.set("strategy.smss.outer_radius", "4.5");
  EXPECT_DOUBLE_EQ(p.outerRadius, 4.5);
}
