// The anthill search (seed §III-C): the waypoint formula against numbers computed by hand, and
// the strategy around it (shared map, visited announcements, walls, obstacles).

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Field.hpp"
#include "swarmplan/planners/strategies/AnthillStrategy.hpp"

using namespace swarmplan;

namespace {

constexpr double kDeg = kPi / 180.0;

/// A shared map of plain point lists (the real one is an octree; the view is all that counts).
class FakeMap final : public SharedMapView {
 public:
  std::vector<Vec2> visited;
  std::vector<Vec2> obstaclePoints;
  mutable int obstacleAlongCalls = 0;

  void visitedWithin(const Vec2& c, double r, std::vector<Vec2>& out) const override {
    for (const Vec2& v : visited)
      if ((v - c).norm() <= r) out.push_back(v);
  }
  std::size_t visitedCount(const Vec2& c, double r) const override {
    std::vector<Vec2> out;
    visitedWithin(c, r, out);
    return out.size();
  }
  bool obstacleAlong(const Vec2& a, const Vec2& b, double clearance) const override {
    ++obstacleAlongCalls;
    for (const Vec2& o : obstaclePoints)
      if (distanceToSegment(o, a, b) < clearance) return true;
    return false;
  }
  void obstacles(std::vector<Vec2>& out) const override {
    out.insert(out.end(), obstaclePoints.begin(), obstaclePoints.end());
  }
  std::uint64_t obstacleVersion() const override { return obstaclePoints.size(); }
  double resolution() const override { return 0.05; }
};

SearchContext at(const Vec2& p, double yaw, const Vec2& home, const SharedMapView* map) {
  SearchContext ctx;
  ctx.pose = Pose2{p, yaw};
  ctx.home = home;
  ctx.map = map;
  return ctx;
}

}  // namespace

// Rover at (1.2, 0), heading 0, centre (home estimate) at (0.2, 0): p = (1, 0), |p| = 1.
// u1 = 10 deg, u2 = -5 deg. Visited points (1.7, 0), (1.2, 1.0) and (3.2, 0) (2 m away: ignored).
//   v1 = (cos 10 deg, sin -5 deg) = (0.9848078, -0.0871557)
//   -grad U (the peak factor drops out of the normalised direction), d = rover - point:
//     (1.7, 0): d = (-0.5, 0), r^2 = 0.25, 2 d / (r^2 + 1)^2 = (-1, 0) / 1.5625 = (-0.64, 0)
//     (1.2, 1): d = (0, -1),   r^2 = 1,    2 d / 4 = (0, -0.5)
//     sum (-0.64, -0.5), |.| = sqrt(0.6596) = 0.8121576 -> v2 = (-0.7880244, -0.6156440)
//   v3 = (1, 0) * sqrt(2) / 1 = (1.4142136, 0)
//   v1 + v2 + v3 = (1.6109969, -0.7027998), |.| = 1.7576235
//   waypoint = (1.2, 0) + 0.6096 * (0.9165743, -0.3998580) = (1.7587454, -0.2437535)
TEST(AnthillFormula, WaypointEqualsTheReportsFormulaForHandComputedPoints) {
  const AnthillParams p;
  const std::vector<Vec2> visited{{1.7, 0.0}, {1.2, 1.0}, {3.2, 0.0}};
  const AnthillStep s =
      anthillWaypoint({1.2, 0.0}, 0.0, {0.2, 0.0}, visited, {}, 10 * kDeg, -5 * kDeg, p);
  EXPECT_NEAR(s.heading.x(), 0.9848078, 1e-6);
  EXPECT_NEAR(s.heading.y(), -0.0871557, 1e-6);
  EXPECT_NEAR(s.descent.x(), -0.7880244, 1e-6);
  EXPECT_NEAR(s.descent.y(), -0.6156440, 1e-6);
  EXPECT_EQ(s.visitedNearby, 2);
  EXPECT_NEAR(s.outward.x(), 1.4142136, 1e-6);
  EXPECT_NEAR(s.outward.y(), 0.0, 1e-12);
  EXPECT_NEAR(s.waypoint.x(), 1.7587454, 1e-6);
  EXPECT_NEAR(s.waypoint.y(), -0.2437535, 1e-6);
}

// Far out and alone the push fades: rover at (-3, 4) (|p| = 5), heading 90 deg, no jitter, one
// visited point at (-3, 5) straight ahead (d = (0, -1), r^2 = 1):
//   v1 = (cos 90, sin 90) = (0, 1); v2 = (0, -1) (straight back); v3 = (-0.6, 0.8) * 1 / 5
//   sum = (-0.12, 0.16), |.| = 0.2 -> waypoint = (-3, 4) + 0.6096 * (-0.6, 0.8)
//       = (-3.36576, 4.48768)
// With the outward weight 0 the sum vanishes and the waypoint falls back to v1: (-3, 4.6096).
TEST(AnthillFormula, OppositeVectorsLeaveTheOutwardPushAndAZeroSumFallsBackToTheHeading) {
  AnthillParams p;
  const std::vector<Vec2> visited{{-3.0, 5.0}};
  const AnthillStep s = anthillWaypoint({-3.0, 4.0}, 90 * kDeg, {0.0, 0.0}, visited, {}, 0, 0, p);
  EXPECT_NEAR(s.waypoint.x(), -3.36576, 1e-9);
  EXPECT_NEAR(s.waypoint.y(), 4.48768, 1e-9);
  p.outwardWeight = 0.0;
  const AnthillStep t = anthillWaypoint({-3.0, 4.0}, 90 * kDeg, {0.0, 0.0}, visited, {}, 0, 0, p);
  EXPECT_NEAR(t.waypoint.x(), -3.0, 1e-9);
  EXPECT_NEAR(t.waypoint.y(), 4.6096, 1e-9);
}

// Obstacle points join the potential but not the count n: rover at (2, 0) (centre at the
// origin), heading 0, no jitter, an obstacle at (2, 1) (d = (0, -1): -grad = (0, -0.5), so
// v2 = (0, -1)) and no visited point (v3 = 0): sum (1, -1) -> waypoint
// (2 + 0.6096 / sqrt 2, -0.6096 / sqrt 2). With obstacles_repel off it is (2.6096, 0).
TEST(AnthillFormula, ObstaclePointsRepelButDoNotCountAsVisited) {
  AnthillParams p;
  const std::vector<Vec2> obstacles{{2.0, 1.0}};
  const AnthillStep s = anthillWaypoint({2.0, 0.0}, 0.0, {0.0, 0.0}, {}, obstacles, 0, 0, p);
  EXPECT_EQ(s.visitedNearby, 0);
  EXPECT_NEAR(s.waypoint.x(), 2.0 + 0.6096 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(s.waypoint.y(), -0.6096 / std::sqrt(2.0), 1e-9);
  p.obstaclesRepel = false;
  const AnthillStep t = anthillWaypoint({2.0, 0.0}, 0.0, {0.0, 0.0}, {}, obstacles, 0, 0, p);
  EXPECT_NEAR(t.waypoint.x(), 2.6096, 1e-9);
  EXPECT_NEAR(t.waypoint.y(), 0.0, 1e-9);
}

// The strategy draws u1, u2 ~ U(-15 deg, 15 deg) from its own stream. At home with an empty map
// (v2 = v3 = 0) and heading 0 the waypoint direction is v1 = (cos u1, sin u2), whose angle
// atan(sin u2 / cos u1) lies within 15 deg (reached at u1 = u2 = +-15 deg); the draws reach
// both ends, and the mean of sin u2 / cos u1 is 0.
TEST(AnthillStrategy, JitterIsUniformWithinFifteenDegreesOfTheHeading) {
  FakeMap map;
  StrategySetup setup;
  setup.seed = 4;
  AnthillStrategy s(setup, AnthillParams{});
  const double yaw = 0.0;
  double lo = 1.0, hi = -1.0, sumTan = 0.0;
  const int n = 5000;
  for (int i = 0; i < n; ++i) {
    const SearchContext ctx = at({0.0, 0.0}, yaw, {0.0, 0.0}, &map);
    const Vec2 d = s.nextWaypoint(ctx).waypoint - ctx.pose.position;
    ASSERT_NEAR(d.norm(), 0.6096, 1e-12);
    const double off = wrapAngle(std::atan2(d.y(), d.x()) - yaw);
    ASSERT_LE(std::abs(off), 15 * kDeg + 1e-9);
    lo = std::min(lo, off);
    hi = std::max(hi, off);
    sumTan += d.y() / d.x();
  }
  EXPECT_LT(lo, -12 * kDeg);
  EXPECT_GT(hi, 12 * kDeg);
  // sd of sin(u2)/cos(u1) is about 0.15: 4 sigma of the mean.
  EXPECT_NEAR(sumTan / n, 0.0, 4 * 0.15 / std::sqrt(n));
}

TEST(AnthillStrategy, UsesTheSharedMapsVisitedPointsAndAnnouncesWhereItSearched) {
  FakeMap map;
  map.visited = {{1.7, 0.0}, {1.2, 1.0}, {3.2, 0.0}};
  StrategySetup setup;
  setup.seed = 9;
  AnthillParams p;
  p.jitter = 0.0;  // u1 = u2 = 0: the hand-computed case above without the jitter
  AnthillStrategy s(setup, p);
  const SearchContext ctx = at({1.2, 0.0}, 0.0, {0.2, 0.0}, &map);
  const Vec2 w = s.nextWaypoint(ctx).waypoint;
  const AnthillStep expected =
      anthillWaypoint({1.2, 0.0}, 0.0, {0.2, 0.0}, map.visited, {}, 0.0, 0.0, p);
  EXPECT_NEAR((w - expected.waypoint).norm(), 0.0, 1e-12);
  // Not the waypoint without the points: the map was read.
  const AnthillStep bare = anthillWaypoint({1.2, 0.0}, 0.0, {0.2, 0.0}, {}, {}, 0.0, 0.0, p);
  EXPECT_GT((w - bare.waypoint).norm(), 0.1);

  std::vector<TeamEvent> out;
  s.takeAnnouncements(out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].kind, TeamEvent::Kind::Visited);
  EXPECT_EQ(out[0].point, Vec2(1.2, 0.0));
  out.clear();
  s.takeAnnouncements(out);
  EXPECT_TRUE(out.empty()) << "announcements are drained";
  EXPECT_TRUE(s.hearsTeam());
}

// Without a shared map the rover falls back on its own points: the second waypoint is the
// formula with the first position as a visited point and the obstacle it met in the potential.
TEST(AnthillStrategy, WithoutAMapTheRoverUsesItsOwnVisitedAndObstaclePoints) {
  StrategySetup setup;
  AnthillParams p;
  p.jitter = 0.0;
  AnthillStrategy s(setup, p);
  const Vec2 home(0.0, 0.0), first(2.0, 0.0), second(2.5, 0.2), rock(2.5, 1.0);
  (void)s.nextWaypoint(at(first, 0.0, home, nullptr));
  s.onObstacle(at(first, 0.0, home, nullptr), rock);
  const Vec2 w = s.nextWaypoint(at(second, 0.0, home, nullptr)).waypoint;
  const std::vector<Vec2> visited{first}, obstacles{rock};
  const AnthillStep expected = anthillWaypoint(second, 0.0, home, visited, obstacles, 0, 0, p);
  EXPECT_NEAR((w - expected.waypoint).norm(), 0.0, 1e-12);
  const AnthillStep bare = anthillWaypoint(second, 0.0, home, {}, {}, 0, 0, p);
  EXPECT_GT((w - bare.waypoint).norm(), 0.05);
}

TEST(AnthillStrategy, WaypointsStayInsideTheWallsAndClearOfObstaclePoints) {
  const Field field =
      Field::create("square", PolygonWithHoles{squareRing({0, 0}, 15.0), {}}, CollectionZone{});
  FakeMap map;
  for (double x = 2.0; x <= 4.0; x += 0.1) map.obstaclePoints.push_back({x, 3.0});  // a rock face
  StrategySetup setup;
  setup.seed = 3;
  setup.field = &field;
  AnthillParams p;
  AnthillStrategy s(setup, p);
  Vec2 pos(6.5, 6.5);
  double yaw = kPi / 4;  // in a corner, facing the walls
  int nearRock = 0;
  for (int i = 0; i < 3000; ++i) {
    map.visited.push_back(pos);
    const Vec2 next = s.nextWaypoint(at(pos, yaw, {0.0, 0.0}, &map)).waypoint;
    ASSERT_TRUE(field.contains(next));
    ASSERT_GE(field.clearance(next), p.wallMargin - 1e-9) << next.transpose();
    for (const Vec2& o : map.obstaclePoints)
      ASSERT_GE(distanceToSegment(o, pos, next), p.obstacleClearance - 1e-9)
          << pos.transpose() << " -> " << next.transpose();
    if (distanceToSegment({3.0, 3.0}, pos, next) < 1.5) ++nearRock;
    if ((next - pos).norm() > 1e-9) yaw = std::atan2(next.y() - pos.y(), next.x() - pos.x());
    pos = next;
    if (map.visited.size() > 400) map.visited.erase(map.visited.begin());
  }
  EXPECT_GT(map.obstacleAlongCalls, 1000) << "the shared map's obstacle test was not used";
  EXPECT_GT(nearRock, 0) << "the walk never came near the rock: the test checked nothing";
}

TEST(AnthillStrategy, SameSeedSameWaypointsAndStreamsArePerRover) {
  auto walk = [](int id, std::uint64_t seed) {
    StrategySetup setup;
    setup.id = RoverId{id};
    setup.seed = seed;
    AnthillStrategy s(setup, AnthillParams{});
    std::vector<Vec2> out;
    Vec2 pos(1.0, 1.0);
    for (int i = 0; i < 20; ++i) {
      pos = s.nextWaypoint(at(pos, 0.3 * i, {0.0, 0.0}, nullptr)).waypoint;
      out.push_back(pos);
    }
    return out;
  };
  EXPECT_EQ(walk(0, 5), walk(0, 5));
  EXPECT_NE(walk(0, 5), walk(1, 5));
  EXPECT_NE(walk(0, 5), walk(0, 6));
}

TEST(AnthillStrategy, ParametersAreBoundAndInvalidOnesRejected) {
  AnthillParams p;
  ParameterTable t;
  p.describe(t, "strategy.");
  for (const char* name :
       {"strategy.step", "strategy.jitter", "strategy.radius", "strategy.heading_weight",
        "strategy.descent_weight", "strategy.outward_weight", "strategy.obstacles_repel",
        "strategy.obstacle_clearance", "strategy.wall_margin"})
    EXPECT_TRUE(t.has(name)) << name;
  EXPECT_EQ(t.get("strategy.step"), "0.6096");
  EXPECT_EQ(t.get("strategy.radius"), "1.5");
  EXPECT_NEAR(std::stod(t.get("strategy.jitter")), 15 * kDeg, 1e-15);
  t.set("strategy.step", "1.2");
  EXPECT_DOUBLE_EQ(p.step, 1.2);
  EXPECT_THROW(t.set("strategy.step", "0"), InputError);
  AnthillParams zero;
  zero.headingWeight = zero.descentWeight = zero.outwardWeight = 0.0;
  EXPECT_THROW(AnthillStrategy(StrategySetup{}, zero), InputError);
}
