// The oracle is an upper bound: on the same seeds, it collects at least as many cubes as every
// other registered strategy. Whole 30-minute preliminary rounds (3 rovers, swarmathon noise),
// seeds 1-5, each cube distribution; the totals over those seeds are compared, strategy by
// strategy (paired: every strategy meets the same five cube layouts and noise streams).
//
// Why totals and not each seed alone: a single round also counts chance the oracle does not
// control, a gripper that fails more often on one rover or a drive-in that pushes collected
// cubes back out of the 1 m zone, and in the 30-seed sweep of docs/RESULTS.md another strategy
// outscores the oracle on some seeds (the page counts them) while the oracle's totals lead in
// every row. Run by ctest with label integration.

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "swarmplan/planners/strategies/StrategyRegistry.hpp"
#include "swarmplan/scenario/Scenario.hpp"
#include "swarmplan/sim/Simulation.hpp"

namespace swarmplan {
namespace {

class OracleBound : public ::testing::TestWithParam<std::string> {};

TEST_P(OracleBound, CollectsAtLeastAsMuchAsEveryStrategyOnTheSameSeeds) {
  const StrategyRegistry registry = builtinStrategies();
  RunOptions o;
  o.recordTrace = false;
  o.recordTracks = false;
  std::map<std::string, int> total;
  for (const std::string& strategy : registry.names())
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      Scenario s = loadScenario("swarmathon-prelim");
      s.strategy = strategy;
      s.distribution = GetParam();
      s.seed = seed;
      total[strategy] += runSimulation(s, registry, o).collected;
    }
  ASSERT_TRUE(total.count("oracle"));
  ASSERT_GT(total.size(), 1u);
  EXPECT_GT(total["oracle"], 0);
  for (const auto& [strategy, cubes] : total)
    EXPECT_GE(total["oracle"], cubes) << strategy << " on " << GetParam() << ", seeds 1-5";
}

INSTANTIATE_TEST_SUITE_P(Distributions, OracleBound,
                         ::testing::Values("uniform", "clustered", "power-law"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace swarmplan
