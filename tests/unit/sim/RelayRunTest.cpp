// The `relay` strategy in the simulator: every cube a search rover leaves at the band is later
// taken off the queue by a drop-off rover's pickup, or still queued, and a queued cube really
// lies where the queue says; none is forgotten.

#include <gtest/gtest.h>

#include <algorithm>

#include "StrategyRunSupport.hpp"
#include "swarmplan/planners/strategies/RelayStrategy.hpp"
#include "swarmplan/scenario/WorldProfiles.hpp"

namespace swarmplan {
namespace {

using testing::StrategyRun;

bool samePoint(const Vec2& a, const Vec2& b) {
  return (a - b).norm() <= 1e-9;
}

int countIn(const std::vector<Vec2>& list, const Vec2& p) {
  return static_cast<int>(
      std::count_if(list.begin(), list.end(), [&](const Vec2& q) { return samePoint(p, q); }));
}

// `exact`: sensors without noise, so every queued entry must lie where its cube is.
void checkConserved(const std::string& noise, std::uint64_t seed, bool exact) {
  Scenario s;
  s.strategy = "relay";
  s.minutes = 12.0;
  s.seed = seed;
  s.distribution = "uniform";
  s.world.cubes.count = 96;
  applyWorldProfile(s, noise);
  const StrategyRegistry registry = builtinStrategies();
  StrategyRun run(s, registry);
  run.world().runUntil(SimTime{s.minutes * 60.0});

  std::vector<Vec2> left;
  for (int r = 0; r < 3; ++r) {
    const auto& st = run.strategy<RelayStrategy>(r);
    left.insert(left.end(), st.cubesLeft().begin(), st.cubesLeft().end());
  }
  run.world().tick();  // the last tick's announcements are heard
  ASSERT_GE(left.size(), 5u) << "too few cubes relayed for the test to mean anything";

  // The drop-off rover of the 3-rover layout is the one at the north start (rover 2).
  const auto& dropoff = run.strategy<RelayStrategy>(2);
  ASSERT_EQ(dropoff.searchRovers(), 2);
  const std::vector<Vec2> queue = dropoff.queue();
  int picked = 0;
  for (const Vec2& p : left) {
    const int q = countIn(queue, p), k = countIn(dropoff.picked(), p),
              m = countIn(dropoff.notFound(), p);
    EXPECT_EQ(q + k + m, 1) << "cube left at (" << p.x() << ", " << p.y() << ")";
    picked += k;
  }
  EXPECT_GT(picked, 0);
  // Queued cubes are where the queue says, on the ground.
  const auto& cubes = run.world().cubes();
  auto cubeNear = [&](const Vec2& p, double r) {
    return std::any_of(cubes.begin(), cubes.end(), [&](const CubeTruth& c) {
      return c.state == CubeState::Field && (c.position - p).norm() <= r;
    });
  };
  auto nearest = [&](const Vec2& p) {
    std::string out;
    double best = 1e9;
    for (const CubeTruth& c : cubes)
      if ((c.position - p).norm() < best) {
        best = (c.position - p).norm();
        out = std::to_string(best) + " state " + std::to_string(static_cast<int>(c.state));
      }
    return out;
  };
  if (!exact) {
    // With the rovers' noise the bookkeeping above still holds exactly; a drop-off rover may
    // miss a cube left 0.5 m from where the search rover believed it was: at most a few.
    EXPECT_LE(dropoff.notFound().size(), left.size() / 5) << dropoff.notFound().size();
    EXPECT_EQ(run.world().collected() + run.world().carried() + run.world().inField(),
              s.world.cubes.count);
    return;
  }
  // Since issue 18 the search rovers' sweeps run along their parts' edges (end, gap and
  // headland passes) and may nudge a cube left at the band by up to about a rover's width.
  for (const Vec2& p : queue)
    EXPECT_TRUE(cubeNear(p, 0.5)) << p.x() << ", " << p.y() << " nearest " << nearest(p) << " left "
                                  << countIn(left, p);
  // A left cube dropped as "not found" is not lying there unnoticed.
  for (const Vec2& p : dropoff.notFound()) EXPECT_FALSE(cubeNear(p, 0.3)) << p.x() << ", " << p.y();
  // Cubes are conserved overall.
  EXPECT_EQ(run.world().collected() + run.world().carried() + run.world().inField(),
            s.world.cubes.count);
}

TEST(RelayRun, EveryCubeLeftAtTheBandIsPickedOrStillQueuedIdeal) {
  checkConserved("ideal", 3, true);
}

TEST(RelayRun, EveryCubeLeftAtTheBandIsPickedOrStillQueuedNoisy) {
  checkConserved("swarmathon", 4, false);
}

}  // namespace
}  // namespace swarmplan

namespace swarmplan {
namespace {

// Regression: in this round the drop-off rover met two cubes, 0.3 m and 0.7 m away on either
// side of its heading, and each frame showing the other one retargeted its approach: it
// turned back and forth in place for the whole round. An approach now keeps its target unless
// a nearer cube shows up (swarm/BehaviourController).
TEST(RelayRun, ADropoffRoverBetweenTwoCubesPicksOneUp) {
  Scenario s;
  s.strategy = "relay";
  s.minutes = 3.0;
  s.seed = 2;
  s.distribution = "uniform";
  applyWorldProfile(s, s.profile);
  const StrategyRegistry registry = builtinStrategies();
  StrategyRun run(s, registry);
  run.world().runUntil(SimTime{s.minutes * 60.0});
  ASSERT_EQ(run.strategy<RelayStrategy>(2).role(), RelayStrategy::Role::Dropoff);
  EXPECT_GE(run.world().rovers()[2].pickups, 1);
  EXPECT_GT(run.world().rovers()[2].distance, 10.0);
}

}  // namespace
}  // namespace swarmplan
