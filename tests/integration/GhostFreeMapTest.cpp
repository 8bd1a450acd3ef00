// The shared map records obstacles, not rovers (issue: ghost obstacles). In the final arena,
// which has no rocks, every obstacle cell a round leaves in the map must lie at the walls (within
// 0.5 m of them, or beyond), whatever the strategy: ones that listen to the swarm and ones that
// do not. And a bigger swarm does not collect less: the ghosts used to make 40 rovers plan paths
// around each other and collect fewer cubes than 20. Whole 10-minute rounds, swarmathon noise,
// power-law cubes. Run by ctest with label integration.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "swarmplan/planners/strategies/StrategyRegistry.hpp"
#include "swarmplan/scenario/Scenario.hpp"
#include "swarmplan/sim/Simulation.hpp"

namespace swarmplan {
namespace {

Scenario finalRound(const std::string& strategy, int rovers, std::uint64_t seed) {
  Scenario s = loadScenario("swarmathon-final");
  s.strategy = strategy;
  s.distribution = "power-law";
  s.rovers = rovers;
  s.minutes = 10.0;
  s.seed = seed;
  return s;
}

RunResult run(const Scenario& s) {
  RunOptions o;
  o.recordTrace = false;
  o.recordTracks = false;
  return runSimulation(s, builtinStrategies(), o);
}

class GhostFree : public ::testing::TestWithParam<std::string> {};

TEST_P(GhostFree, NoObstacleCellLiesInsideARockFreeArena) {
  const Scenario s = finalRound(GetParam(), 40, 7);
  ASSERT_TRUE(s.buildField().holes().empty()) << "the final arena should have no rocks";
  const RunResult r = run(s);
  ASSERT_TRUE(r.map);
  ASSERT_TRUE(r.field.has_value());
  // The test means something only if the sonars met rovers often.
  EXPECT_GT(r.mapWriter.echoes, 100u);
  EXPECT_GT(r.mapWriter.peerEchoes, r.mapWriter.echoes / 4);
  std::vector<Vec2> cells;
  r.map->obstacles(cells);
  for (const Vec2& c : cells)
    if (r.field->contains(c)) {
      EXPECT_LE(r.field->clearance(c), 0.5)
          << GetParam() << ": obstacle cell at (" << c.x() << ", " << c.y() << ") inside the arena";
    }
}

INSTANTIATE_TEST_SUITE_P(Strategies, GhostFree,
                         ::testing::Values("random-walk", "smss", "ddsa", "anthill"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

TEST(GhostFreeSwarm, CollectedCubesDoNotFallAsTheSwarmGrows) {
  int previous = -1;
  for (const int rovers : {6, 20, 40}) {
    int total = 0;
    for (std::uint64_t seed = 1; seed <= 3; ++seed)
      total += run(finalRound("random-walk", rovers, seed)).collected;
    EXPECT_GE(total, previous) << rovers << " rovers collected " << total << " over seeds 1-3";
    previous = total;
  }
}

}  // namespace
}  // namespace swarmplan
