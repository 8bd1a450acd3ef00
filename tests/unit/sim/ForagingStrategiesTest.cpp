// The anthill, cpfa and oracle strategies end to end in the simulator (3 rovers, the
// preliminary round's arena and noise), the ground truth the oracle reads, and regressions of
// the drop-off that these runs brought to light.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "CubesAccountedFor.hpp"
#include "WorldTestSupport.hpp"
#include "swarmplan/planners/strategies/StrategyRegistry.hpp"
#include "swarmplan/scenario/WorldParams.hpp"
#include "swarmplan/scenario/WorldProfiles.hpp"
#include "swarmplan/sim/Simulation.hpp"
#include "swarmplan/sim/WorldCubeOracle.hpp"

namespace swarmplan {
namespace {

using testing::idealParams;
using testing::scripted;
using testing::squareField;

Scenario prelimRound(const std::string& strategy, std::uint64_t seed, double minutes) {
  Scenario s;  // swarmathon-prelim defaults: 15 m, 3 rovers, power-law cubes, swarmathon noise
  s.strategy = strategy;
  s.seed = seed;
  s.minutes = minutes;
  return s;
}

RunOptions lean() {
  RunOptions o;
  o.recordTracks = false;
  return o;
}

TEST(WorldCubeOracle, ListsTheCubesOnTheFieldOutsideTheZoneAndNotHeld) {
  WorldParams p = idealParams();
  const Vec2 start(-3.0, 0.0);
  const Vec2 held = start + Vec2(p.body.gripperReach, 0.0);
  const Vec2 inZone(0.2, 0.1), free1(2.0, 2.0), free2(-2.0, 3.0);
  World world(squareField(10.0), p, {{start, 0.0}}, {held, inZone, free1, free2}, 1);
  world.setControllers(scripted(1, [](SimTime now, RoverIO& io) {
    if (std::abs(now.seconds - 1.0) < 1e-9) io.grip(GripperCommand::Close);
  }));
  const WorldCubeOracle oracle(world);
  std::vector<Vec2> seen;
  oracle.cubesOutsideZone(seen);
  EXPECT_EQ(seen, (std::vector<Vec2>{held, free1, free2}));
  world.runUntil(SimTime{5.0});
  ASSERT_EQ(world.carried(), 1);
  seen.clear();
  oracle.cubesOutsideZone(seen);
  EXPECT_EQ(seen, (std::vector<Vec2>{free1, free2}));
}

class ForagingStrategy : public ::testing::TestWithParam<std::string> {};

// A short round collects cubes and keeps every cube accounted for: on the field (inside the
// walls), carried (at most one per rover) or collected (inside the zone), summing to the total.
TEST_P(ForagingStrategy, CollectsCubesAndConservesThem) {
  const StrategyRegistry registry = builtinStrategies();
  const RunResult r = runSimulation(prelimRound(GetParam(), 21, 8.0), registry, lean());
  testing::expectCubesAccountedFor(r);
  EXPECT_GE(r.collected, 5) << GetParam() << " collected " << r.collected << " in 8 min";
  // Carried home, not only pushed in: every rover picks cubes up and releases them in the zone
  // (at most the ones it picked up).
  int dropoffs = 0;
  for (const RoverStats& s : r.roverStats) {
    EXPECT_GT(s.distance, 10.0) << GetParam() << ": rover " << s.id << " hardly moved";
    EXPECT_GT(s.dropoffs, 0) << GetParam() << ": rover " << s.id;
    EXPECT_LE(s.dropoffs, s.pickups);
    dropoffs += s.dropoffs;
  }
  EXPECT_GE(dropoffs, 5);
}

TEST_P(ForagingStrategy, SameSeedGivesTheSameTrace) {
  const StrategyRegistry registry = builtinStrategies();
  RunOptions o = lean();
  const RunResult a = runSimulation(prelimRound(GetParam(), 4, 1.5), registry, o);
  const RunResult b = runSimulation(prelimRound(GetParam(), 4, 1.5), registry, o);
  EXPECT_EQ(a.trace, b.trace);
  EXPECT_NE(a.trace, runSimulation(prelimRound(GetParam(), 5, 1.5), registry, o).trace);
}

INSTANTIATE_TEST_SUITE_P(Strategies, ForagingStrategy,
                         ::testing::Values("anthill", "cpfa", "oracle"),
                         [](const auto& info) { return info.param; });

// The upper bound is one: in whole 30-minute rounds on the same seeds the oracle collects at
// least as many cubes as the reference random walk (numbers in docs/STRATEGIES.md).
TEST(OracleStrategy, CollectsAtLeastAsManyAsRandomWalkOnTheSameSeeds) {
  const StrategyRegistry registry = builtinStrategies();
  for (std::uint64_t seed : {31u, 32u, 33u}) {
    const int oracle = runSimulation(prelimRound("oracle", seed, 30.0), registry, lean()).collected;
    const int walk =
        runSimulation(prelimRound("random-walk", seed, 30.0), registry, lean()).collected;
    EXPECT_GE(oracle, walk) << "seed " << seed;
  }
}

}  // namespace
}  // namespace swarmplan

namespace swarmplan {
namespace {

/// The longest stretch (s) any rover spent in the drop-off state, from a trace.csv text.
double longestDropoff(const std::string& trace) {
  std::istringstream in(trace);
  std::string line;
  std::getline(in, line);  // header: t,rover,x,y,yaw,state,carrying,collected
  std::map<int, double> since;
  double longest = 0.0, t = 0.0;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) f.push_back(cell);
    t = std::stod(f[0]);
    const int rover = std::stoi(f[1]);
    if (f[5] == "dropoff") {
      if (!since.count(rover)) since[rover] = t;
      longest = std::max(longest, t - since[rover]);
    } else {
      since.erase(rover);
    }
  }
  return longest;
}

// Regressions of the behaviour's drive-in, on rounds where rovers once stayed in the drop-off
// for the rest of the round: one turning in place for good (re-aiming at the zone tags that its
// own turn swept over: smss, noise-free, seeds 4 and 6), two blocking each other inside the zone
// (ddsa, noise-free, seed 1). A drop-off takes about 10 s; none may take a minute now.
TEST(DropoffRegression, NoRoverStaysInTheDropOffForAMinute) {
  const StrategyRegistry registry = builtinStrategies();
  for (const auto& [strategy, seed] :
       std::vector<std::pair<std::string, std::uint64_t>>{{"smss", 4}, {"smss", 6}, {"ddsa", 1}}) {
    Scenario s = prelimRound(strategy, seed, 20.0);
    applyWorldProfile(s, "ideal");
    RunOptions o = lean();
    const RunResult r = runSimulation(s, registry, o);
    EXPECT_LT(longestDropoff(r.trace), 60.0) << strategy << " seed " << seed;
  }
}

}  // namespace
}  // namespace swarmplan
