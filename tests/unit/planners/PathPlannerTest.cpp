// PathPlanner: clearance from walls, rocks and obstacle points (checked here with an independent
// distance kernel, not the planner's FreeSpace), determinism per seed for every planner,
// unreachable goals as values, the work budget and the cancel guard, and option checks.

#include <gtest/gtest.h>

#include <optional>

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#endif

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "swarmplan/maps/Arena.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/planners/path/PathPlanner.hpp"

namespace swarmplan {
namespace {

// ---- an independent distance kernel: closest points of two segments by clamped parameters
// (Ericson, Real-Time Collision Detection, 5.1.9), and an even-odd point-in-ring test ----

double pointSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

double segmentSegment(const Vec2& p1, const Vec2& q1, const Vec2& p2, const Vec2& q2) {
  const Vec2 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  if (a <= 1e-18 && e <= 1e-18) return r.norm();
  if (a <= 1e-18) return pointSegment(p1, p2, q2);
  if (e <= 1e-18) return pointSegment(p2, p1, q1);
  const double c = d1.dot(r), b = d1.dot(d2), denom = a * e - b * b;
  double s = denom > 1e-18 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
  double t = (b * s + f) / e;
  if (t < 0.0) {
    t = 0.0;
    s = std::clamp(-c / a, 0.0, 1.0);
  } else if (t > 1.0) {
    t = 1.0;
    s = std::clamp((b - c) / a, 0.0, 1.0);
  }
  const double dist = ((p1 + s * d1) - (p2 + t * d2)).norm();
  // Crossing segments: the clamped closest points meet (distance ~0); make it exactly 0.
  return dist < 1e-12 ? 0.0 : dist;
}

bool insideRing(const Ring& ring, const Vec2& p) {
  bool inside = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
    if ((ring[i].y() > p.y()) != (ring[j].y() > p.y()) &&
        p.x() < ring[i].x() + (p.y() - ring[i].y()) * (ring[j].x() - ring[i].x()) /
                                  (ring[j].y() - ring[i].y()))
      inside = !inside;
  return inside;
}

/// Smallest distance from the segment a-b to any wall or rock edge of the field.
double edgeGap(const Field& field, const Vec2& a, const Vec2& b) {
  double best = 1e300;
  auto ring = [&](const Ring& r) {
    for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++)
      best = std::min(best, segmentSegment(a, b, r[j], r[i]));
  };
  ring(field.outer());
  for (const Ring& h : field.holes()) ring(h);
  return best;
}

bool inFreeArea(const Field& field, const Vec2& p) {
  if (!insideRing(field.outer(), p)) return false;
  return std::none_of(field.holes().begin(), field.holes().end(),
                      [&](const Ring& h) { return insideRing(h, p); });
}

/// The smallest gap of a whole path to the field's edges and to the points, and whether every
/// waypoint is in the free area.
struct PathGap {
  double gap = 1e300;
  bool inside = true;
};
PathGap pathGap(const Field& field, const std::vector<Vec2>& path,
                const std::vector<Vec2>& points = {}) {
  PathGap g;
  for (std::size_t i = 0; i < path.size(); ++i) {
    g.inside = g.inside && inFreeArea(field, path[i]);
    const Vec2& a = path[i];
    const Vec2& b = i + 1 < path.size() ? path[i + 1] : path[i];
    g.gap = std::min(g.gap, edgeGap(field, a, b));
    for (const Vec2& p : points) g.gap = std::min(g.gap, pointSegment(p, a, b));
  }
  return g;
}

Field rocksArena(std::uint64_t seed) {
  return buildArena(arenaPreset("swarmathon-prelim-rocks").arena, seed, "prelim-rocks");
}

/// A point in the free area at least `clearance` from every edge, by rejection.
Vec2 freePoint(const Field& field, double clearance, Rng& rng) {
  const Box2& b = field.bounds();
  for (;;) {
    const Vec2 p(rng.uniform(b.min.x(), b.max.x()), rng.uniform(b.min.y(), b.max.y()));
    if (inFreeArea(field, p) && edgeGap(field, p, p) >= clearance) return p;
  }
}

/// A request whose straight line runs through a rock, so that OMPL has to plan.
struct Request {
  Vec2 from, to;
};
Request acrossARock(const Field& field, double clearance) {
  const Ring& rock = field.holes().front();
  Vec2 c(0.0, 0.0);
  for (const Vec2& v : rock) c += v;
  c /= static_cast<double>(rock.size());
  // Through the rock's centre, along the direction that keeps both ends inside the arena.
  const Vec2 dir = c.norm() > 1e-9 ? Vec2(-c.y(), c.x()).normalized() : Vec2(1.0, 0.0);
  Request r{c - 1.2 * dir, c + 1.2 * dir};
  EXPECT_TRUE(inFreeArea(field, r.from) && edgeGap(field, r.from, r.from) >= clearance);
  EXPECT_TRUE(inFreeArea(field, r.to) && edgeGap(field, r.to, r.to) >= clearance);
  EXPECT_LT(edgeGap(field, r.from, r.to), clearance);
  return r;
}

}  // namespace

TEST(PathPlanner, PathsKeepTheClearanceForRandomRequestsInTheRocksArena) {
  const Field field = rocksArena(7);
  ASSERT_EQ(field.holes().size(), 6u);
  PathPlannerOptions options;
  const PathPlanner planner(field, options, 11);
  Rng rng(5);
  int exact = 0, planned = 0;
  for (int k = 0; k < 40; ++k) {
    const Vec2 from = freePoint(field, options.clearance, rng);
    const Vec2 to = freePoint(field, options.clearance, rng);
    const PathResult r = planner.plan(Pose2{from, 0.0}, to);
    ASSERT_EQ(r.outcome, PathOutcome::Exact) << "request " << k;
    ++exact;
    if (r.waypoints.size() > 2) ++planned;
    ASSERT_GE(r.waypoints.size(), 2u);
    EXPECT_EQ(r.waypoints.front(), from);
    EXPECT_LT((r.waypoints.back() - to).norm(), options.goalTolerance);
    const PathGap g = pathGap(field, r.waypoints);
    EXPECT_TRUE(g.inside) << "request " << k;
    EXPECT_GE(g.gap, options.clearance - 1e-9) << "request " << k;
    EXPECT_NEAR(r.length, polylineLength(r.waypoints), 1e-9);
    EXPECT_GE(r.length, (to - from).norm() - 1e-9);
  }
  EXPECT_EQ(exact, 40);
  // Six rocks in 225 m^2: some straight lines are blocked, and those were planned around.
  EXPECT_GT(planned, 0);
}

TEST(PathPlanner, AroundARockThePathBendsAndKeepsALargerClearanceToo) {
  const Field field = rocksArena(3);
  for (double clearance : {0.1, 0.214, 0.4}) {
    PathPlannerOptions options;
    options.clearance = clearance;
    const Request req = acrossARock(field, clearance);
    const PathResult r = PathPlanner(field, options, 1).plan(Pose2{req.from, 0.0}, req.to);
    ASSERT_EQ(r.outcome, PathOutcome::Exact) << clearance;
    EXPECT_GT(r.waypoints.size(), 2u);
    EXPECT_GE(pathGap(field, r.waypoints).gap, clearance - 1e-9) << clearance;
    EXPECT_GT(r.length, (req.to - req.from).norm());
  }
}

TEST(PathPlanner, EveryPlannerIsDeterministicPerSeedAndKeepsTheClearance) {
  const Field field = rocksArena(3);
  PathPlannerOptions options;
  options.workBudget = 2000;
  const Request req = acrossARock(field, options.clearance);
  int found = 0;
  for (const std::string& name : PathPlanner::plannerNames()) {
    options.planner = name;
#if defined(__SANITIZE_ADDRESS__)
    // Debian's OMPL 1.5.2 leaks states inside SST, LazyPRM and LazyPRMstar (LazyPRM: ompl#833,
    // fixed upstream after 1.5.2; docs/PATHS.md). Only those planners' runs are exempt.
    std::optional<__lsan::ScopedDisabler> knownOmplLeak;
    if (name == "SST" || name == "LazyPRM" || name == "LazyPRMstar") knownOmplLeak.emplace();
#endif
    const PathResult a = PathPlanner(field, options, 42).plan(Pose2{req.from, 0.0}, req.to);
    const PathResult b = PathPlanner(field, options, 42).plan(Pose2{req.from, 0.0}, req.to);
    EXPECT_EQ(a.outcome, b.outcome) << name;
    EXPECT_EQ(a.waypoints, b.waypoints) << name;
    EXPECT_EQ(a.work, b.work) << name;
    EXPECT_LE(a.work, options.workBudget + 1000) << name;  // stops soon after the budget
    if (a.outcome == PathOutcome::Exact || a.outcome == PathOutcome::Approximate) {
      ++found;
      const PathGap g = pathGap(field, a.waypoints);
      EXPECT_TRUE(g.inside) << name;
      EXPECT_GE(g.gap, options.clearance - 1e-9) << name;
    }
  }
  EXPECT_GT(found, static_cast<int>(PathPlanner::plannerNames().size()) / 2);
}

TEST(PathPlanner, ASecondAttemptOrSeedDrawsOtherSamples) {
  const Field field = rocksArena(3);
  const PathPlannerOptions options;
  const Request req = acrossARock(field, options.clearance);
  PathPlannerOptions raw = options;
  raw.simplify = false;  // unsimplified, the samples show through
  const PathPlanner p1(field, raw, 1), p2(field, raw, 2);
  const PathResult a = p1.plan(Pose2{req.from, 0.0}, req.to);
  const PathResult b = p2.plan(Pose2{req.from, 0.0}, req.to);
  const PathResult c = p1.plan(Pose2{req.from, 0.0}, req.to, 1);
  ASSERT_TRUE(a.found() && b.found() && c.found());
  EXPECT_NE(a.waypoints, b.waypoints);
  EXPECT_NE(a.waypoints, c.waypoints);
  EXPECT_EQ(a.waypoints, p1.plan(Pose2{req.from, 0.0}, req.to).waypoints);
}

TEST(PathPlanner, StartOrGoalInsideARockIsAValue) {
  const Field field = rocksArena(3);
  const PathPlanner planner(field, PathPlannerOptions{}, 1);
  const Ring& rock = field.holes().front();
  Vec2 centre(0.0, 0.0);
  for (const Vec2& v : rock) centre += v;
  centre /= static_cast<double>(rock.size());
  const Vec2 free(0.0, -2.0);
  EXPECT_EQ(planner.plan(Pose2{free, 0.0}, centre).outcome, PathOutcome::InvalidGoal);
  EXPECT_EQ(planner.plan(Pose2{centre, 0.0}, free).outcome, PathOutcome::InvalidStart);
  // Outside the walls, and inside them but closer than the clearance.
  EXPECT_EQ(planner.plan(Pose2{free, 0.0}, Vec2(9.0, 0.0)).outcome, PathOutcome::InvalidGoal);
  EXPECT_EQ(planner.plan(Pose2{free, 0.0}, Vec2(7.4, 0.0)).outcome, PathOutcome::InvalidGoal);
  EXPECT_TRUE(planner.plan(Pose2{free, 0.0}, centre).waypoints.empty());
}

TEST(PathPlanner, AnEnclosedGoalIsNotReachedAndTheBudgetEndsTheSearch) {
  // Four rocks around (3, 3) leave gaps of 0.3 m: wide open to a point, closed to a rover
  // that needs 2 x 0.214 m.
  const double gap = 0.3;
  const Vec2 c(3.0, 3.0);
  auto box = [](Vec2 lo, Vec2 hi) {
    return Ring{{lo.x(), lo.y()}, {lo.x(), hi.y()}, {hi.x(), hi.y()}, {hi.x(), lo.y()}};
  };
  const double h = 1.0, t = 0.3;  // half-size of the enclosure, wall thickness
  std::vector<Ring> holes = {
      box(c + Vec2(-h, h - t), c + Vec2(-gap / 2, h)),                 // top, left of the gap
      box(c + Vec2(gap / 2, h - t), c + Vec2(h, h)),                   // top, right of the gap
      box(c + Vec2(-h, -h), c + Vec2(h, -h + t)),                      // bottom
      box(c + Vec2(-h, -h + t + gap), c + Vec2(-h + t, h - t - gap)),  // left
      box(c + Vec2(h - t, -h + t + gap), c + Vec2(h, h - t - gap)),    // right
  };
  const Field field = Field::create(
      "enclosure", PolygonWithHoles{squareRing(Vec2(0.0, 0.0), 15.0), holes}, CollectionZone{});
  PathPlannerOptions options;
  options.workBudget = 3000;
  for (const char* name : {"RRTConnect", "PRMstar", "RRTstar"}) {
    options.planner = name;
    const PathResult r = PathPlanner(field, options, 9).plan(Pose2{{-3.0, -3.0}, 0.0}, c);
    EXPECT_NE(r.outcome, PathOutcome::Exact) << name;
    EXPECT_TRUE(r.outcome == PathOutcome::Approximate || r.outcome == PathOutcome::Timeout)
        << name << " " << toString(r.outcome);
    EXPECT_GE(r.work, options.workBudget) << name;
    if (r.outcome == PathOutcome::Approximate) {
      EXPECT_GT(r.goalDistance, 0.1) << name;
      EXPECT_GE(pathGap(field, r.waypoints).gap, options.clearance - 1e-9) << name;
    }
  }
  // A thinner rover fits through the gaps.
  options.planner = "RRTConnect";
  options.clearance = 0.1;
  options.workBudget = 50000;
  const PathResult thin = PathPlanner(field, options, 9).plan(Pose2{{-3.0, -3.0}, 0.0}, c);
  EXPECT_EQ(thin.outcome, PathOutcome::Exact);
  EXPECT_GE(pathGap(field, thin.waypoints).gap, 0.1 - 1e-9);
}

TEST(PathPlanner, ObstaclePointsAreKeptClearOf) {
  const Field field =
      Field::create("open", PolygonWithHoles{squareRing(Vec2(0, 0), 10.0), {}}, CollectionZone{});
  // A fence of points across x = 0 from y = -3 to y = 3.
  std::vector<Vec2> fence;
  for (double y = -3.0; y <= 3.0 + 1e-9; y += 0.1) fence.emplace_back(0.0, y);
  PathPlanner planner(field, PathPlannerOptions{}, 4);
  const Vec2 from(-2.0, 0.0), to(2.0, 0.0);
  EXPECT_EQ(planner.plan(Pose2{from, 0.0}, to).waypoints.size(), 2u);  // no fence yet
  planner.setObstacles(fence);
  const PathResult r = planner.plan(Pose2{from, 0.0}, to);
  ASSERT_EQ(r.outcome, PathOutcome::Exact);
  EXPECT_GT(r.waypoints.size(), 2u);
  EXPECT_GE(pathGap(field, r.waypoints, fence).gap, planner.options().clearance - 1e-9);
  // Around the end of the fence: at least as long as the way over its tip.
  const double overTheTip = 2.0 * std::hypot(2.0, 3.0 + planner.options().clearance);
  EXPECT_GT(r.length, overTheTip - 1e-6);
}

TEST(PathPlanner, TheCancelGuardEndsPlanningAsATimeout) {
  const Field field = rocksArena(3);
  const PathPlannerOptions options;
  const Request req = acrossARock(field, options.clearance);
  const PathPlanner planner(field, options, 1);
  const PathResult r = planner.plan(Pose2{req.from, 0.0}, req.to, 0, [] { return true; });
  EXPECT_EQ(r.outcome, PathOutcome::Timeout);
  EXPECT_TRUE(r.cancelled);
  EXPECT_TRUE(r.waypoints.empty());
  // A tiny budget ends it too, without a path, and deterministically.
  PathPlannerOptions tiny = options;
  tiny.workBudget = 1;
  const PathResult t = PathPlanner(field, tiny, 1).plan(Pose2{req.from, 0.0}, req.to);
  EXPECT_FALSE(t.found());
  EXPECT_FALSE(t.cancelled);
  EXPECT_LE(t.work, 10);
}

TEST(PathPlanner, BadOptionsAreInputErrors) {
  const Field field = rocksArena(3);
  PathPlannerOptions o;
  o.planner = "AStar";
  EXPECT_THROW(PathPlanner(field, o, 1), UnknownNameError);
  o = {};
  o.clearance = -0.1;
  EXPECT_THROW(PathPlanner(field, o, 1), InputError);
  o = {};
  o.workBudget = 0;
  EXPECT_THROW(PathPlanner(field, o, 1), InputError);
  const PathPlanner planner(field, PathPlannerOptions{}, 1);
  EXPECT_THROW((void)planner.plan(Pose2{{0.0, -2.0}, 0.0}, Vec2(NAN, 0.0)), InputError);
  EXPECT_EQ(PathPlanner::plannerNames().front(), "RRTConnect");
  for (const char* name : {"PRMstar", "RRTstar"})
    EXPECT_NE(
        std::find(PathPlanner::plannerNames().begin(), PathPlanner::plannerNames().end(), name),
        PathPlanner::plannerNames().end());
}

}  // namespace swarmplan
