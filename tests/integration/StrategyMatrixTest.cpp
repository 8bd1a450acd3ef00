// Every registered strategy with 1, 3, 6 and 20 rovers on all three cube distributions runs a
// short round to the end with every cube accounted for: on the field (inside the walls, outside
// the zone), carried (at most one per rover) or collected (inside the zone), summing to the
// total; the score is the number collected. Run by ctest with label integration.

#include <gtest/gtest.h>

#include <string>
#include <tuple>
#include <vector>

#include "sim/CubesAccountedFor.hpp"
#include "swarmplan/planners/strategies/StrategyRegistry.hpp"
#include "swarmplan/scenario/Scenario.hpp"
#include "swarmplan/sim/Simulation.hpp"

namespace swarmplan {
namespace {

using MatrixCase = std::tuple<std::string, int, std::string>;  // strategy, rovers, distribution

class StrategyMatrix : public ::testing::TestWithParam<MatrixCase> {};

TEST_P(StrategyMatrix, RunsToTheEndWithCubesConserved) {
  const auto& [strategy, rovers, distribution] = GetParam();
  // 1 and 3 rovers in the preliminary arena, 6 and 20 in the final one.
  Scenario s = loadScenario(rovers <= 3 ? "swarmathon-prelim" : "swarmathon-final");
  s.strategy = strategy;
  s.rovers = rovers;
  s.distribution = distribution;
  s.minutes = 3.0;
  s.seed = 7;
  RunOptions o;
  o.recordTrace = false;
  o.recordTracks = false;
  const StrategyRegistry registry = builtinStrategies();
  const RunResult r = runSimulation(s, registry, o);
  EXPECT_NEAR(r.simSeconds, 180.0, 1e-6);
  ASSERT_EQ(r.rovers, rovers);
  testing::expectCubesAccountedFor(r);
  // Every rover was driven (stopped rovers and dead controllers would stand still).
  for (const RoverStats& st : r.roverStats) EXPECT_GT(st.distance, 1.0) << "rover " << st.id;
}

std::vector<MatrixCase> allCases() {
  std::vector<MatrixCase> out;
  for (const std::string& strategy : builtinStrategies().names())
    for (const int n : {1, 3, 6, 20})
      for (const char* d : {"uniform", "clustered", "power-law"}) out.emplace_back(strategy, n, d);
  return out;
}

INSTANTIATE_TEST_SUITE_P(All, StrategyMatrix, ::testing::ValuesIn(allCases()),
                         [](const ::testing::TestParamInfo<MatrixCase>& info) {
                           std::string name = std::get<0>(info.param) + "_" +
                                              std::to_string(std::get<1>(info.param)) + "_" +
                                              std::get<2>(info.param);
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

}  // namespace
}  // namespace swarmplan
