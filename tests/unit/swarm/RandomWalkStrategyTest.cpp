#include <gtest/gtest.h>

#include <cmath>

#include "swarmplan/maps/Field.hpp"
#include "swarmplan/planners/strategies/RandomWalkStrategy.hpp"

using namespace swarmplan;

TEST(RandomWalkStrategy, StepLengthAndHeadingStatistics) {
  RandomWalkParams p;
  StrategySetup setup;
  setup.seed = 42;
  RandomWalkStrategy s(setup, p);
  SearchContext ctx;
  ctx.pose = Pose2{{0.0, 0.0}, 0.7};
  const int n = 20000;
  double sum = 0.0, sumSq = 0.0;
  for (int i = 0; i < n; ++i) {
    const SearchProposal w = s.nextWaypoint(ctx);
    ASSERT_FALSE(w.finished);
    const Vec2 d = w.waypoint - ctx.pose.position;
    ASSERT_NEAR(d.norm(), p.stepLength, 1e-12);
    const double dev = wrapAngle(std::atan2(d.y(), d.x()) - ctx.pose.yaw);
    sum += dev;
    sumSq += dev * dev;
  }
  const double mean = sum / n;
  const double sd = std::sqrt(sumSq / n - mean * mean);
  // N(0, 0.785) folded into (-pi, pi]: the tails beyond pi are 0.01% and do not matter here.
  EXPECT_NEAR(mean, 0.0, 4 * p.headingSigma / std::sqrt(n));
  EXPECT_NEAR(sd, p.headingSigma, 0.03 * p.headingSigma);
}

TEST(RandomWalkStrategy, StaysInsideTheFieldAwayFromTheWalls) {
  const Field field =
      Field::create("square", PolygonWithHoles{squareRing({0, 0}, 15.0), {}}, CollectionZone{});
  RandomWalkParams p;
  StrategySetup setup;
  setup.seed = 3;
  setup.field = &field;
  RandomWalkStrategy s(setup, p);
  SearchContext ctx;
  ctx.pose = Pose2{{6.5, 6.5}, kPi / 4};  // in a corner, facing the walls
  for (int i = 0; i < 5000; ++i) {
    const SearchProposal w = s.nextWaypoint(ctx);
    ASSERT_TRUE(field.contains(w.waypoint));
    ASSERT_GE(field.clearance(w.waypoint), p.wallMargin - 1e-9) << w.waypoint.transpose();
    const Vec2 d = w.waypoint - ctx.pose.position;
    ctx.pose = Pose2{w.waypoint, std::atan2(d.y(), d.x())};
  }
}

TEST(RandomWalkStrategy, StreamsAreReproducibleAndPerRover) {
  auto first = [](int id, std::uint64_t seed) {
    StrategySetup setup;
    setup.id = RoverId{id};
    setup.seed = seed;
    RandomWalkStrategy s(setup, RandomWalkParams{});
    return s.nextWaypoint(SearchContext{}).waypoint;
  };
  EXPECT_EQ(first(0, 9), first(0, 9));
  EXPECT_NE(first(0, 9), first(1, 9));
  EXPECT_NE(first(0, 9), first(0, 10));
}

TEST(RandomWalkStrategy, SiteFidelityReturnsToTheLastPickup) {
  StrategySetup setup;
  RandomWalkParams p;
  RandomWalkStrategy s(setup, p);
  SearchContext ctx;
  EXPECT_FALSE(s.resumeTarget(ctx).has_value());
  s.onPickup(ctx, Vec2(2.0, -1.0));
  ASSERT_TRUE(s.resumeTarget(ctx).has_value());
  EXPECT_EQ(*s.resumeTarget(ctx), Vec2(2.0, -1.0));
  p.siteFidelity = false;
  RandomWalkStrategy t(setup, p);
  t.onPickup(ctx, Vec2(2.0, -1.0));
  EXPECT_FALSE(t.resumeTarget(ctx).has_value());
}
