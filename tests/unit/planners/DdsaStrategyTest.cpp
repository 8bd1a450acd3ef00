#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "swarmplan/maps/Field.hpp"
#include "swarmplan/planners/strategies/DdsaStrategy.hpp"
#include "swarmplan/planners/strategies/StrategyRegistry.hpp"

using namespace swarmplan;

namespace {

using Path = std::vector<Vec2>;

DdsaStrategy makeRover(int k, int n, const Field* field, const DdsaParams& p = {}) {
  StrategySetup setup;
  setup.id = RoverId{k};
  setup.swarmSize = n;
  setup.field = field;
  return DdsaStrategy(setup, p);
}

SearchContext contextFor(int k, int n, const Vec2& home, const Vec2& at) {
  SearchContext ctx;
  ctx.id = RoverId{k};
  ctx.swarmSize = n;
  ctx.home = home;
  ctx.pose = Pose2{at, 0.0};
  return ctx;
}

// The waypoints rover k proposes until one lies `reach` (Chebyshev) from home, or until the
// strategy reports finished (bounded).
Path walk(DdsaStrategy& s, int k, int n, const Vec2& home, double reach, bool* finished = nullptr) {
  Path path;
  SearchContext ctx = contextFor(k, n, home, home);
  for (int i = 0; i < 200000; ++i) {
    const SearchProposal w = s.nextWaypoint(ctx);
    if (w.finished) {
      if (finished != nullptr) *finished = true;
      return path;
    }
    path.push_back(w.waypoint);
    ctx.pose.position = w.waypoint;
    if ((w.waypoint - home).lpNorm<Eigen::Infinity>() > reach) break;
  }
  if (finished != nullptr) *finished = false;
  return path;
}

double segmentDistance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (segmentsIntersect(a, b, c, d)) return 0.0;
  return std::min({distanceToSegment(a, c, d), distanceToSegment(b, c, d),
                   distanceToSegment(c, a, b), distanceToSegment(d, a, b)});
}

// Distance from p to the nearest of `paths`: Euclidean and Chebyshev (L-infinity; exact for
// axis-aligned steps, the Euclidean upper bound for any other step).
struct Reach {
  double euclidean = 1e300;
  double chebyshev = 1e300;
};

Reach reach(const Vec2& p, const std::vector<Path>& paths) {
  Reach r;
  for (const Path& path : paths)
    for (std::size_t i = 1; i < path.size(); ++i) {
      const Vec2& a = path[i - 1];
      const Vec2& b = path[i];
      const double e = distanceToSegment(p, a, b);
      double c = e;
      if (std::abs(a.x() - b.x()) < 1e-12 || std::abs(a.y() - b.y()) < 1e-12) {
        auto axis = [&](int k) {
          const double lo = std::min(a[k], b[k]);
          const double hi = std::max(a[k], b[k]);
          return std::max({0.0, lo - p[k], p[k] - hi});
        };
        c = std::max(axis(0), axis(1));
      }
      r.euclidean = std::min(r.euclidean, e);
      r.chebyshev = std::min(r.chebyshev, c);
    }
  return r;
}

// The waypoints where a path turns.
std::vector<Vec2> turns(const std::vector<Path>& paths) {
  std::vector<Vec2> out;
  for (const Path& path : paths)
    for (std::size_t i = 1; i + 1 < path.size(); ++i)
      if ((path[i] - path[i - 1]).normalized().dot((path[i + 1] - path[i]).normalized()) < 0.99)
        out.push_back(path[i]);
  return out;
}

// The sweep rule over sampled points p: within gap/2 of some path in Chebyshev distance; in
// Euclidean distance too unless p is in the pocket round a turn (within gap/sqrt 2 of it),
// where the bound is (2 - sqrt 2) * gap.
struct SweepCheck {
  double gap;
  std::vector<Vec2> corners;
  double worstChebyshev = 0.0;
  double worstEuclidean = 0.0;
  double worstEuclideanAwayFromTurns = 0.0;
  int points = 0;

  void add(const Vec2& p, const Reach& r) {
    worstChebyshev = std::max(worstChebyshev, r.chebyshev);
    worstEuclidean = std::max(worstEuclidean, r.euclidean);
    double nearestTurn = 1e300;
    for (const Vec2& c : corners) nearestTurn = std::min(nearestTurn, (p - c).norm());
    if (nearestTurn > gap / std::sqrt(2.0))
      worstEuclideanAwayFromTurns = std::max(worstEuclideanAwayFromTurns, r.euclidean);
    ++points;
  }
  void expectSwept(double tolerance) const {
    EXPECT_LE(worstChebyshev, 0.5 * gap + tolerance);
    EXPECT_LE(worstEuclideanAwayFromTurns, 0.5 * gap + tolerance);
    EXPECT_LE(worstEuclidean, (2.0 - std::sqrt(2.0)) * gap + tolerance);
  }
};

constexpr double kFirstRing = 0.5 * 1.0 + 0.25;  // default zone side 1 m, zone_clearance 0.25 m

}  // namespace

class DdsaSwarm : public ::testing::TestWithParam<int> {};

// Different rovers' spirals never come closer than gap/2 anywhere, not even at the corners
// or the first leg (by construction they stay a full gap apart; gap/2 is what the rule needs).
TEST_P(DdsaSwarm, SpiralsOfDifferentRoversDoNotOverlap) {
  const int n = GetParam();
  const DdsaParams p;
  const Vec2 home(1.0, -2.0);
  std::vector<Path> paths;
  for (int k = 0; k < n; ++k) {
    DdsaStrategy s = makeRover(k, n, nullptr, p);
    paths.push_back(walk(s, k, n, home, 9.0));
  }
  double closest = 1e300;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      for (std::size_t i = 1; i < paths[a].size(); ++i)
        for (std::size_t j = 1; j < paths[b].size(); ++j)
          closest = std::min(
              closest, segmentDistance(paths[a][i - 1], paths[a][i], paths[b][j - 1], paths[b][j]));
  if (n > 1) {
    EXPECT_GE(closest, 0.5 * p.gap);
    EXPECT_NEAR(closest, p.gap, 1e-9);  // neighbours are exactly one gap apart
  }
  // A rover's own spiral: the legs of one side are N * gap apart, and its path never crosses
  // itself (only consecutive steps touch, at their shared waypoint).
  for (int k = 0; k < n; ++k) {
    DdsaStrategy s = makeRover(k, n, nullptr, p);
    for (std::int64_t j = 0; j < 40; ++j) {
      const auto l0 = s.leg(j);
      const auto l4 = s.leg(j + 4);
      EXPECT_NEAR(distanceToSegment(l0.from, l4.from, l4.to), n * p.gap, 1e-9);
    }
    const Path& path = paths[k];
    for (std::size_t i = 1; i < path.size(); ++i)
      for (std::size_t j = i + 2; j < path.size(); ++j)
        ASSERT_GT(segmentDistance(path[i - 1], path[i], path[j - 1], path[j]), 1e-6)
            << "rover " << k << " steps " << i << " and " << j;
  }
}

// Together the N spirals pass within gap/2 (Chebyshev distance; Euclidean away from the
// turns, (2 - sqrt 2) gap in the pockets round them) of every point of the annulus between one
// full ring of a rover (N * gap) outside the first ring and 8 m from home.
TEST_P(DdsaSwarm, TogetherTheySweepEveryPointOfAnAnnulus) {
  const int n = GetParam();
  const DdsaParams p;
  const Vec2 home(1.0, -2.0);
  std::vector<Path> paths;
  for (int k = 0; k < n; ++k) {
    DdsaStrategy s = makeRover(k, n, nullptr, p);
    paths.push_back(walk(s, k, n, home, 9.0));
  }
  const double inner = kFirstRing + n * p.gap;
  const double outer = 8.0;
  SweepCheck check{p.gap, turns(paths)};
  for (double x = -outer; x <= outer; x += 0.037)
    for (double y = -outer; y <= outer; y += 0.041) {
      const Vec2 q(x, y);
      if (q.lpNorm<Eigen::Infinity>() < inner) continue;
      check.add(home + q, reach(home + q, paths));
    }
  EXPECT_GT(check.points, 100000);
  check.expectSwept(1e-9);
  // The sweep is tight: some points really are about gap/2 from every path (no ring is doubled).
  EXPECT_GT(check.worstChebyshev, 0.45 * p.gap);
}

// Legs are split so the rover re-checks at least every max_leg metres, and the corners are
// waypoints: every step runs along one axis.
TEST_P(DdsaSwarm, StepsAreAxisAlignedAndNoLongerThanMaxLeg) {
  const int n = GetParam();
  DdsaParams p;
  p.maxLeg = 0.7;
  for (int k = 0; k < n; ++k) {
    DdsaStrategy s = makeRover(k, n, nullptr, p);
    const Path path = walk(s, k, n, Vec2(0, 0), 6.0);
    ASSERT_GT(path.size(), 20u);
    EXPECT_NEAR(path.front().lpNorm<Eigen::Infinity>(), kFirstRing + k * p.gap, 1e-9);
    for (std::size_t i = 1; i < path.size(); ++i) {
      const Vec2 d = path[i] - path[i - 1];
      EXPECT_LE(d.norm(), p.maxLeg + 1e-9);
      EXPECT_GT(d.norm(), 1e-9);
      EXPECT_LT(std::min(std::abs(d.x()), std::abs(d.y())), 1e-9) << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SwarmSizes, DdsaSwarm, ::testing::Values(1, 3, 6));

TEST(DdsaStrategy, ResumeReturnsToTheSpiralPointWhereTheRoverLeftIt) {
  DdsaStrategy s = makeRover(1, 3, nullptr);
  DdsaStrategy twin = makeRover(1, 3, nullptr);
  SearchContext ctx = contextFor(1, 3, Vec2(0, 0), Vec2(0, 0));
  EXPECT_FALSE(s.resumeTarget(ctx).has_value());  // no spiral point yet
  Vec2 last;
  for (int i = 0; i < 9; ++i) {
    last = s.nextWaypoint(ctx).waypoint;
    EXPECT_TRUE(last.isApprox(twin.nextWaypoint(ctx).waypoint));
    ctx.pose.position = 0.5 * (ctx.pose.position + last);  // interrupted on the way
  }
  s.onCubeSeen(ctx, ctx.pose.position);
  s.onPickup(ctx, ctx.pose.position);
  ctx.pose.position = Vec2(0, 0);
  s.onDropoff(ctx);
  const auto resume = s.resumeTarget(ctx);
  ASSERT_TRUE(resume.has_value());
  EXPECT_NEAR((*resume - last).norm(), 0.0, 1e-12);
  // Once back there, the spiral continues as if the rover had never left it.
  ctx.pose.position = *resume;
  for (int i = 0; i < 12; ++i)
    EXPECT_NEAR((s.nextWaypoint(ctx).waypoint - twin.nextWaypoint(ctx).waypoint).norm(), 0.0,
                1e-12);
}

namespace {

// Runs every rover of a swarm to the end inside `field`; checks legs stay wall_margin inside
// and the swarm finishes, and returns the paths.
std::vector<Path> sweepField(const Field& field, int n, const DdsaParams& p) {
  std::vector<Path> paths;
  for (int k = 0; k < n; ++k) {
    DdsaStrategy s = makeRover(k, n, &field, p);
    bool finished = false;
    Path path = walk(s, k, n, field.zone().centre, 1e9, &finished);
    EXPECT_TRUE(finished) << "rover " << k;
    for (std::size_t i = 0; i < path.size(); ++i) {
      EXPECT_TRUE(field.contains(path[i]));
      EXPECT_GE(field.clearance(path[i]), p.wallMargin - 1e-6) << path[i].transpose();
      if (i == 0) continue;
      for (double t = 0.0; t <= 1.0; t += 0.01) {
        const Vec2 q = path[i - 1] + t * (path[i] - path[i - 1]);
        EXPECT_TRUE(field.contains(q));
        EXPECT_GE(field.clearance(q), p.wallMargin - 1e-6) << q.transpose();
      }
    }
    // Finished is final: asking again gives finished again.
    SearchContext ctx = contextFor(k, n, field.zone().centre, path.back());
    EXPECT_TRUE(s.nextWaypoint(ctx).finished);
    EXPECT_TRUE(s.nextWaypoint(ctx).finished);
    paths.push_back(std::move(path));
  }
  return paths;
}

}  // namespace

TEST(DdsaStrategy, LegsStayInsideTheFieldAndTheSwarmFinishesAfterSweepingIt) {
  // A rectangle with the zone off its centre, so the spiral reaches some walls long before
  // others and has to skip legs there.
  PolygonWithHoles region{Ring{{-4.0, -3.0}, {8.0, -3.0}, {8.0, 5.0}, {-4.0, 5.0}}, {}};
  const Field field = Field::create("offset", region, CollectionZone{});
  const DdsaParams p;
  for (int n : {1, 3, 6}) {
    const std::vector<Path> paths = sweepField(field, n, p);
    // Finished only once the whole field was swept: every point a gap inside the margin and
    // a rover's ring outside the first ring is reached as in the open (see the annulus test).
    SweepCheck check{p.gap, turns(paths)};
    for (double x = -4.0; x <= 8.0; x += 0.053)
      for (double y = -3.0; y <= 5.0; y += 0.047) {
        const Vec2 q(x, y);
        if (field.clearance(q) < p.wallMargin + 0.5 * p.gap) continue;
        if (q.lpNorm<Eigen::Infinity>() < kFirstRing + n * p.gap) continue;
        check.add(q, reach(q, paths));
      }
    EXPECT_GT(check.points, 10000);
    check.expectSwept(1e-6);
    // Along the walls too the rovers follow the walls, in axis-aligned steps of at most max_leg.
    for (const Path& path : paths)
      for (std::size_t i = 1; i < path.size(); ++i) {
        const Vec2 d = path[i] - path[i - 1];
        EXPECT_LE(d.norm(), p.maxLeg + 1e-9);
        EXPECT_LT(std::min(std::abs(d.x()), std::abs(d.y())), 1e-6) << path[i].transpose();
      }
  }
}

TEST(DdsaStrategy, FinishesAtOnceWhenTheWholeSpiralLiesOutsideTheField) {
  // A field so small that even the first ring is within wall_margin of the walls.
  const Field field =
      Field::create("tiny", PolygonWithHoles{squareRing({0, 0}, 2.4), {}}, CollectionZone{});
  DdsaParams p;
  p.wallMargin = 0.5;  // first ring at 0.75 m, walls at 1.2 m: clearance 0.45 m < 0.5 m
  DdsaStrategy s = makeRover(0, 1, &field, p);
  EXPECT_TRUE(s.nextWaypoint(contextFor(0, 1, Vec2(0, 0), Vec2(0, 0))).finished);
  p.wallMargin = 0.4;
  DdsaStrategy t = makeRover(0, 1, &field, p);
  EXPECT_FALSE(t.nextWaypoint(contextFor(0, 1, Vec2(0, 0), Vec2(0, 0))).finished);
}

TEST(DdsaStrategy, ParametersAreBoundUnderSnakeCaseNamesAndTakeEffect) {
  TypedStrategyEntry<DdsaStrategy, DdsaParams> entry("ddsa", "spiral");
  const auto values = entry.defaults();
  ParameterTable table;
  values->describe(table, "strategy.ddsa.");
  for (const char* name : {"gap", "zone_clearance", "max_leg", "wall_margin"})
    EXPECT_TRUE(table.has(std::string("strategy.ddsa.") + name)) << name;
  EXPECT_ANY_THROW(table.set("strategy.ddsa.gap", "0"));
  table.set("strategy.ddsa.gap", "0.16");  // the ARGoS spacing
  StrategySetup setup;
  setup.id = RoverId{2};
  setup.swarmSize = 3;
  const auto s = entry.make(setup, *values);
  EXPECT_EQ(s->name(), "ddsa");
  SearchContext ctx = contextFor(2, 3, Vec2(0, 0), Vec2(0, 0));
  // Rover 2's spiral starts two gaps outside rover 0's first ring.
  EXPECT_NEAR(s->nextWaypoint(ctx).waypoint.lpNorm<Eigen::Infinity>(), kFirstRing + 2 * 0.16,
              1e-12);
}
