// runSimulation: the whole pipeline (scenario -> field, cubes, world, BehaviourControllers)
// is a pure function of its inputs, keeps its invariants, and fills RunResult consistently.

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/planners/strategies/StrategyRegistry.hpp"
#include "swarmplan/sim/Simulation.hpp"

namespace swarmplan {
namespace {

Scenario shortRound(std::uint64_t seed, double minutes = 3.0) {
  Scenario s;  // swarmathon-prelim defaults: 15 m, 3 rovers, power-law cubes
  s.seed = seed;
  s.minutes = minutes;
  return s;
}

TEST(Simulation, SameInputsGiveAByteIdenticalTraceAndSeedsDiffer) {
  const StrategyRegistry registry = builtinStrategies();
  const RunResult a = runSimulation(shortRound(1), registry);
  const RunResult b = runSimulation(shortRound(1), registry);
  const RunResult c = runSimulation(shortRound(2), registry);
  EXPECT_EQ(a.trace, b.trace);
  EXPECT_EQ(a.collectedOverTime, b.collectedOverTime);
  EXPECT_NE(a.trace, c.trace);
}

TEST(Simulation, TraceHasTheHeaderAndOneRowPerRoverPerInterval) {
  const StrategyRegistry registry = builtinStrategies();
  Scenario s = shortRound(3, 2.0);
  s.world.traceInterval = 0.5;
  const RunResult r = runSimulation(s, registry);
  std::istringstream in(r.trace);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "t,rover,x,y,yaw,state,carrying,collected");
  int rows = 0;
  double lastT = -1.0;
  while (std::getline(in, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 7) << line;
    const double t = std::stod(line.substr(0, line.find(',')));
    EXPECT_GE(t, lastT);
    lastT = t;
  }
  const int samples = static_cast<int>(2.0 * 60.0 / 0.5) + 1;  // t = 0 .. 120 s
  EXPECT_EQ(rows, r.rovers * samples);
  EXPECT_DOUBLE_EQ(lastT, 120.0);
}

TEST(Simulation, ResultIsConsistentWithItself) {
  const StrategyRegistry registry = builtinStrategies();
  RunOptions options;
  options.scoreInterval = 10.0;
  options.trackInterval = 2.0;
  const RunResult r = runSimulation(shortRound(4, 5.0), registry, options);
  EXPECT_EQ(r.rovers, 3);
  EXPECT_DOUBLE_EQ(r.simSeconds, 300.0);
  ASSERT_TRUE(r.field.has_value());
  EXPECT_EQ(static_cast<int>(r.initialCubes.size()), r.cubesTotal);
  EXPECT_EQ(static_cast<int>(r.finalCubes.size()), r.cubesTotal);
  int collected = 0;
  for (const CubeTruth& c : r.finalCubes) {
    if (c.state == CubeState::Collected) ++collected;
    if (c.state != CubeState::Carried) {
      EXPECT_TRUE(r.field->contains(c.position));
    }
  }
  EXPECT_EQ(collected, r.collected);
  // The score curve: t = 0 (nothing collected yet), every 10 s, the end; never above total.
  ASSERT_EQ(r.collectedOverTime.size(), 31u);
  EXPECT_EQ(r.collectedOverTime.front(), (std::pair<double, int>{0.0, 0}));
  EXPECT_DOUBLE_EQ(r.collectedOverTime.back().first, 300.0);
  EXPECT_EQ(r.collectedOverTime.back().second, r.collected);
  for (const auto& [t, n] : r.collectedOverTime) EXPECT_LE(n, r.cubesTotal);
  ASSERT_EQ(r.tracks.size(), 3u);
  for (const auto& track : r.tracks) EXPECT_EQ(track.size(), 151u);  // 0 .. 300 s every 2 s
  for (const RoverStats& s : r.roverStats) {
    EXPECT_GT(s.distance, 1.0) << "rover " << s.id << " never moved";
    EXPECT_FALSE(s.finalState.empty());
    EXPECT_LE(s.dropoffs, s.pickups) << "a rover can only drop what it picked up";
  }
}

TEST(Simulation, StrategyParametersApplyToTheRunAndDoNotLeak) {
  const StrategyRegistry registry = builtinStrategies();
  Scenario s = shortRound(5, 1.0);
  const RunResult plain = runSimulation(s, registry);
  s.strategyParams = {{"strategy.step_length", "1.5"}};
  const RunResult longer = runSimulation(s, registry);
  EXPECT_NE(plain.trace, longer.trace);
  s.strategyParams.clear();
  EXPECT_EQ(runSimulation(s, registry).trace, plain.trace) << "parameters leaked into the registry";
  s.strategyParams = {{"strategy.no_such_parameter", "1"}};
  EXPECT_THROW((void)runSimulation(s, registry), InputError);
  s.strategyParams.clear();
  s.strategy = "no-such-strategy";
  EXPECT_THROW((void)runSimulation(s, registry), UnknownNameError);
}

// A strategy that records how many holes (rocks) of the field it was told about.
struct HoleCountingParams {
  void describe(ParameterTable&, const std::string&) {}
};
int gHolesSeen = -1;  // written by the strategy below; tests run one at a time
class HoleCountingStrategy final : public SearchStrategy {
 public:
  HoleCountingStrategy(const StrategySetup& setup, const HoleCountingParams&) {
    gHolesSeen = static_cast<int>(setup.field->holes().size());
  }
  std::string_view name() const override { return "hole-counting"; }
  SearchProposal nextWaypoint(const SearchContext& ctx) override {
    return {ctx.pose.position, false};
  }
};

// In the competition the rocks are not known in advance: strategies are told only the walls
// and the zone unless the scenario says world.obstacles_known.
TEST(Simulation, StrategiesAreToldOfRocksOnlyWhenTheScenarioSaysSo) {
  StrategyRegistry registry;
  registry.add(std::make_unique<TypedStrategyEntry<HoleCountingStrategy, HoleCountingParams>>(
      "hole-counting", "test"));
  Scenario s = shortRound(4, 0.1);
  s.arena.rocks = 6;
  s.strategy = "hole-counting";
  ASSERT_EQ(s.buildField().holes().size(), 6u);
  gHolesSeen = -1;
  (void)runSimulation(s, registry);
  EXPECT_EQ(gHolesSeen, 0);
  s.world.obstaclesKnown = true;
  gHolesSeen = -1;
  (void)runSimulation(s, registry);
  EXPECT_EQ(gHolesSeen, 6);
}

// Regression for drop-offs released just outside the zone (a home estimate put on the wrong
// side of an edge seen along its line): over several noisy rounds, almost every cube a rover
// picks up and carries home is released inside the zone. Before the fix about half were not.
TEST(Simulation, CarriedCubesAreReleasedInsideTheZone) {
  const StrategyRegistry registry = builtinStrategies();
  int pickups = 0, dropoffs = 0;
  for (std::uint64_t seed = 11; seed <= 14; ++seed) {
    const RunResult r = runSimulation(shortRound(seed, 10.0), registry);
    for (const RoverStats& s : r.roverStats) {
      pickups += s.pickups;
      dropoffs += s.dropoffs;
    }
  }
  ASSERT_GT(pickups, 40);
  // A rover may still hold a cube at the end: allow one per rover per round.
  EXPECT_GE(dropoffs, 0.85 * (pickups - 4 * 3)) << dropoffs << " of " << pickups;
}

}  // namespace
}  // namespace swarmplan
