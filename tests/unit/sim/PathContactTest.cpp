// Paths around known rocks in whole runs of swarmathon-prelim-rocks with the rocks known
// (world.obstacles_known): rovers carrying cubes home make no contact with a rock. The second
// test shows that it is the plan that does it: with sonar avoidance off and a perfect pose
// estimate, the straight lines home run into rocks and the planned paths do not.

#include <gtest/gtest.h>

#include "swarmplan/planners/strategies/StrategyRegistry.hpp"
#include "swarmplan/scenario/WorldProfiles.hpp"
#include "swarmplan/sim/Simulation.hpp"

namespace swarmplan {
namespace {

Scenario rocksKnown(std::uint64_t seed) {
  Scenario s = loadScenario("swarmathon-prelim-rocks");
  s.seed = seed;
  s.minutes = 10.0;
  s.world.obstaclesKnown = true;
  return s;
}

RunOptions quiet() {
  RunOptions o;
  o.recordTrace = false;
  o.recordTracks = false;
  return o;
}

int dropoffs(const RunResult& r) {
  int n = 0;
  for (const RoverStats& s : r.roverStats) n += s.dropoffs;
  return n;
}

}  // namespace

TEST(PathContacts, RoversCarryingCubesHomeMakeNoContactWithAKnownRock) {
  const StrategyRegistry registry = builtinStrategies();
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const RunResult r = runSimulation(rocksKnown(seed), registry, quiet());
    EXPECT_EQ(r.contacts.rockWhileCarrying, 0) << "seed " << seed;
    EXPECT_LE(r.contacts.rockWhileCarrying, r.contacts.rock);
    EXPECT_GT(dropoffs(r), 5) << "seed " << seed;  // cubes were carried home
  }
}

TEST(PathContacts, WithoutSonarsThePlannedPathsAloneKeepCarryingRoversOffTheRocks) {
  const StrategyRegistry registry = builtinStrategies();
  long planned = 0, straight = 0;
  int plannedDropoffs = 0;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Scenario s = rocksKnown(seed);
    applyWorldProfile(s, "ideal");
    s.behaviour.avoidance.triggerRange = 0.0;
    const RunResult withPaths = runSimulation(s, registry, quiet());
    planned += withPaths.contacts.rockWhileCarrying;
    plannedDropoffs += dropoffs(withPaths);
    s.behaviour.path.enabled = false;
    straight += runSimulation(s, registry, quiet()).contacts.rockWhileCarrying;
  }
  EXPECT_EQ(planned, 0);
  EXPECT_GT(plannedDropoffs, 15);
  EXPECT_GT(straight, 0);  // the rocks do lie in the way home
}

}  // namespace swarmplan

namespace swarmplan {

TEST(PathContacts, RunsThatPlanPathsAreReproducible) {
  const StrategyRegistry registry = builtinStrategies();
  Scenario s = loadScenario("swarmathon-prelim-rocks");
  s.seed = 1;
  s.minutes = 10.0;
  s.world.obstaclesKnown = true;
  const RunResult a = runSimulation(s, registry);
  const RunResult b = runSimulation(s, registry);
  EXPECT_EQ(a.trace, b.trace);
  s.behaviour.path.enabled = false;
  EXPECT_NE(runSimulation(s, registry).trace, a.trace);  // the paths changed the drive
}

}  // namespace swarmplan
