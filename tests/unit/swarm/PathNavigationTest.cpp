// Path following in the behaviour: a rover plans around a known rock instead of driving into
// it, replans when the shared map reports a new obstacle across its course, falls back to the
// straight line when no path exists, and plans the same way for the same seed. Sonar avoidance
// is switched off in these tests (trigger range 0) so that what keeps the rover clear is the
// plan alone; the fake world pushes a rover that drives into a rock back out of it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "swarm/FakeRoverIO.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Field.hpp"
#include "swarmplan/maps/SharedMapView.hpp"
#include "swarmplan/swarm/BehaviourController.hpp"

using namespace swarmplan;

namespace {

/// A shared map with only an obstacle layer, whose points the test sets.
class FakeObstacleMap final : public SharedMapView {
 public:
  void visitedWithin(const Vec2&, double, std::vector<Vec2>&) const override {}
  std::size_t visitedCount(const Vec2&, double) const override { return 0; }
  bool obstacleAlong(const Vec2& a, const Vec2& b, double clearance) const override {
    for (const Vec2& p : points)
      if (distanceToSegment(p, a, b) < clearance) return true;
    return false;
  }
  void obstacles(std::vector<Vec2>& out) const override {
    out.insert(out.end(), points.begin(), points.end());
  }
  std::uint64_t obstacleVersion() const override { return version; }
  double resolution() const override { return 0.1; }

  void set(std::vector<Vec2> p) {
    points = std::move(p);
    ++version;
  }
  std::vector<Vec2> points;
  std::uint64_t version = 0;
};

const Vec2 kRock(0.0, 4.0);
constexpr double kRockRadius = 0.3;

Field fieldWithRock(bool rock) {
  std::vector<Ring> holes;
  if (rock) holes.push_back(regularPolygon(kRock, kRockRadius, 16));
  return Field::create("test", PolygonWithHoles{squareRing(Vec2(0.0, 0.0), 20.0), holes},
                       CollectionZone{});
}

BehaviourParams noSonar(bool paths) {
  BehaviourParams bp;
  bp.avoidance.triggerRange = 0.0;  // the plan alone keeps the rover clear
  bp.avoidance.avoidZone = false;   // and nothing else interrupts the drive
  bp.path.enabled = paths;
  return bp;
}

struct Drive {
  std::vector<Vec2> track;  ///< true positions, every tick
  bool reached = false;     ///< the strategy was asked for the next waypoint
  int plans = 0;            ///< paths the behaviour planned
  long work = 0;            ///< and the planning work they took
};

/// Drives from (-3, 4) to `goal` for at most `seconds`, with the rock in the fake world.
Drive driveAcross(const Field& known, const BehaviourParams& bp, const Vec2& goal,
                  FakeObstacleMap* map = nullptr, std::uint64_t seed = 1,
                  const std::function<void(double)>& during = {}, double seconds = 60.0) {
  test::FakeWorldOptions o;
  const Pose2 start{{-3.0, 4.0}, 0.0};
  test::FakeRoverIO io(o, start);
  io.obstacles.push_back(test::Disc{kRock, kRockRadius});
  auto s = std::make_unique<test::ScriptedStrategy>(std::vector<Vec2>{goal, goal});
  test::ScriptedStrategy* strategy = s.get();
  BehaviourEnvironment env;
  env.knownField = &known;
  env.map = map;
  env.plannerSeed = seed;
  BehaviourController c(std::move(s), bp, start, env);
  Drive d;
  test::run(c, io, seconds, [&](double t) {
    if (during) during(t);
    d.track.push_back(io.truth.position);
    d.reached = strategy->asked.size() >= 2;
    return !d.reached;
  });
  d.plans = c.pathPlans();
  d.work = c.pathWork();
  return d;
}

double closestTo(const std::vector<Vec2>& track, const Vec2& p) {
  double best = 1e300;
  for (const Vec2& q : track) best = std::min(best, (q - p).norm());
  return best;
}

}  // namespace

TEST(PathNavigation, PlansAroundAKnownRockInsteadOfDrivingIntoIt) {
  const Field known = fieldWithRock(true);
  const Vec2 goal(3.0, 4.0);
  const Drive planned = driveAcross(known, noSonar(true), goal);
  ASSERT_TRUE(planned.reached);
  EXPECT_LT((planned.track.back() - goal).norm(), 0.2);
  // Clear of the rock by the clearance (the margin is spent on steering tolerance here).
  const BehaviourParams bp;
  EXPECT_GT(closestTo(planned.track, kRock), kRockRadius + bp.path.clearance);
  // Without paths the same rover drives into the rock and stays stuck against it.
  const Drive straight = driveAcross(known, noSonar(false), goal);
  EXPECT_FALSE(straight.reached);
  EXPECT_LT(closestTo(straight.track, kRock), kRockRadius + 0.01);
}

TEST(PathNavigation, AnUnknownRockIsNotPlannedAround) {
  // The rock is there but the rover is not told: it drives straight at it.
  const Drive d = driveAcross(fieldWithRock(false), noSonar(true), Vec2(3.0, 4.0));
  EXPECT_LT(closestTo(d.track, kRock), kRockRadius + 0.01);
}

TEST(PathNavigation, ReplansWhenTheMapReportsAnObstacleAcrossTheCourse) {
  const Field known = fieldWithRock(false);
  FakeObstacleMap map;
  // A fence across the course, from y = 2 to y = 6 at x = 1, reported at t = 4 s (the rover is
  // past x = -2 by then, driving straight because the line was clear).
  std::vector<Vec2> fence;
  for (double y = 2.0; y <= 6.0 + 1e-9; y += 0.1) fence.emplace_back(1.0, y);
  bool reported = false;
  std::size_t reportedAt = 0;
  Drive d;
  const Vec2 goal(3.0, 4.0);
  d = driveAcross(known, noSonar(true), goal, &map, 1, [&](double t) {
    if (!reported && t >= 4.0) {
      map.set(fence);
      reported = true;
    }
    if (!reported) ++reportedAt;
  });
  ASSERT_TRUE(reported);
  ASSERT_TRUE(d.reached);
  ASSERT_LT(reportedAt, d.track.size());
  EXPECT_LT(d.track[reportedAt].x(), 1.0 - 0.5);  // the fence was still ahead
  // From the report on, the rover kept the clearance from every fence point.
  const std::vector<Vec2> after(d.track.begin() + static_cast<long>(reportedAt), d.track.end());
  const BehaviourParams bp;
  for (const Vec2& p : fence) EXPECT_GT(closestTo(after, p), bp.path.clearance) << p.transpose();
}

TEST(PathNavigation, NoPathFallsBackToTheStraightLine) {
  // The goal lies inside the known rock: no path exists, the rover drives straight at it (and
  // would leave the rest to its sonars).
  const Field known = fieldWithRock(true);
  const Drive d = driveAcross(known, noSonar(true), kRock, nullptr, 1, {}, 20.0);
  EXPECT_LT(closestTo(d.track, kRock), kRockRadius + 0.01);
}

TEST(PathNavigation, TheSamePlannerSeedGivesTheSameDrive) {
  const Field known = fieldWithRock(true);
  const Vec2 goal(3.0, 4.0);
  BehaviourParams bp = noSonar(true);
  bp.path.planner = "RRT";
  const Drive a = driveAcross(known, bp, goal, nullptr, 7);
  const Drive b = driveAcross(known, bp, goal, nullptr, 7);
  ASSERT_TRUE(a.reached);
  EXPECT_EQ(a.track, b.track);
}

TEST(PathNavigation, AnEchoBesideOrBehindTheRoverDoesNotMakeItPlan) {
  const Field known = fieldWithRock(false);
  FakeObstacleMap map;
  // North from the start (-3, 4), away from the fake world's rock: echoes 0.4 m behind and
  // 0.5 m beside the start lie within clearance + margin of the start, not of the way ahead.
  const Vec2 goal(-3.0, 9.0);
  map.set({Vec2(-3.0, 3.6), Vec2(-2.5, 4.0)});
  const Drive d = driveAcross(known, noSonar(true), goal, &map);
  ASSERT_TRUE(d.reached) << d.plans << " plans, at " << d.track.back().transpose();
  EXPECT_EQ(d.plans, 0);
  // One on the way ahead does.
  map.set({Vec2(-3.0, 6.5)});
  const Drive blocked = driveAcross(known, noSonar(true), goal, &map);
  EXPECT_TRUE(blocked.reached);
  EXPECT_GE(blocked.plans, 1);
}

TEST(PathNavigation, PlanningWorkStaysWithinTheRoversBudgetPerSecond) {
  // The goal is walled in by obstacle points: every plan fails, having spent its whole budget,
  // and the rover keeps wanting another. Its work over the drive stays within the bucket (two
  // budgets) plus work_rate per second, however often the straight line is blocked.
  const Field known = fieldWithRock(false);
  FakeObstacleMap map;
  std::vector<Vec2> ring;
  for (int k = 0; k < 64; ++k) {
    const double a = 2.0 * kPi * k / 64.0;
    ring.emplace_back(3.0 + 1.0 * std::cos(a), 4.0 + 1.0 * std::sin(a));
  }
  map.set(ring);
  BehaviourParams bp = noSonar(true);
  bp.path.retryPeriod = 0.0;  // retry at once: only the bucket holds the rover back
  const double seconds = 60.0;
  const Drive d = driveAcross(known, bp, Vec2(3.0, 4.0), &map, 1, {}, seconds);
  ASSERT_GE(d.plans, 2) << "the rover never had to plan: the test shows nothing";
  const double bound = 2.0 * bp.path.workBudget + bp.path.workRate * seconds;
  EXPECT_LE(static_cast<double>(d.work), bound + bp.path.workBudget);
  EXPECT_GT(d.work, 0);
  // A faster refill allows more work.
  bp.path.workRate = 40000.0;
  const Drive more = driveAcross(known, bp, Vec2(3.0, 4.0), &map, 1, {}, seconds);
  EXPECT_GT(more.work, d.work);
}

TEST(PathNavigation, AnUnknownPlannerNameIsAnInputError) {
  const Field known = fieldWithRock(true);
  BehaviourParams bp;
  bp.path.planner = "Dijkstra";
  BehaviourEnvironment env;
  env.knownField = &known;
  EXPECT_THROW(BehaviourController(std::make_unique<test::ScriptedStrategy>(std::vector<Vec2>{}),
                                   bp, Pose2{}, env),
               InputError);
}
