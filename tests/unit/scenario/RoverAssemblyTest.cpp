// buildControllers: every rover gets its own id, the run's strategy with the run's parameter
// values, the shared map and its own planner seed from the run seed; only the oracle's factory
// sees ground truth.

#include <gtest/gtest.h>

#include <set>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/maps/SharedMap.hpp"
#include "swarmplan/scenario/RoverAssembly.hpp"
#include "swarmplan/swarm/BaseCodeController.hpp"
#include "swarmplan/swarm/BehaviourController.hpp"

namespace swarmplan {
namespace {

TEST(RoverAssembly, EveryRoverPlansWithItsOwnSeedFromTheRunAndSeesTheSharedMap) {
  Scenario s;
  s.rovers = 4;
  s.seed = 77;
  const Field known = knownFieldOf(s.buildField(), false);
  const SharedMap map(0.1);
  const std::vector<Pose2> starts = s.resolvedStartPoses();
  const auto controllers =
      buildControllers(s, builtinStrategies(), starts, SwarmEnvironment{&known, &map, nullptr});
  ASSERT_EQ(controllers.size(), 4u);
  std::set<std::uint64_t> seeds;
  for (std::size_t i = 0; i < controllers.size(); ++i) {
    const auto* behaviour = dynamic_cast<const BehaviourController*>(controllers[i].get());
    ASSERT_NE(behaviour, nullptr);
    const BehaviourEnvironment& env = behaviour->environment();
    EXPECT_EQ(env.map, &map);
    EXPECT_EQ(env.knownField, &known);
    EXPECT_EQ(env.plannerSeed, Rng(77, RngCategory::Planner, i).next());
    seeds.insert(env.plannerSeed);
    EXPECT_EQ(behaviour->strategy().name(), "random-walk");
  }
  EXPECT_EQ(seeds.size(), 4u);
}

TEST(RoverAssembly, TheBaseCodeBehaviourBuildsTheBaseCodesControllersWithTheRunsStrategy) {
  Scenario s;
  s.rovers = 3;
  s.controller = "base-code";
  s.strategy = "smss";
  const Field known = knownFieldOf(s.buildField(), false);
  const SharedMap map(0.1);
  const auto controllers = buildControllers(s, builtinStrategies(), s.resolvedStartPoses(),
                                            SwarmEnvironment{&known, &map, nullptr});
  ASSERT_EQ(controllers.size(), 3u);
  for (const auto& c : controllers) {
    const auto* base = dynamic_cast<const BaseCodeController*>(c.get());
    ASSERT_NE(base, nullptr);
    EXPECT_EQ(base->strategy().name(), "smss");
  }
  s.controller = "neither";
  EXPECT_THROW((void)buildControllers(s, builtinStrategies(), s.resolvedStartPoses(),
                                      SwarmEnvironment{&known, &map, nullptr}),
               UnknownNameError);
}

TEST(RoverAssembly, TheKnownFieldHasRocksOnlyWhenTheyAreKnown) {
  Scenario s;
  s.name = "swarmathon-prelim-rocks";
  s.arena.rocks = 3;
  const Field field = s.buildField();
  ASSERT_FALSE(field.holes().empty());
  EXPECT_TRUE(knownFieldOf(field, false).holes().empty());
  EXPECT_EQ(knownFieldOf(field, true).holes().size(), field.holes().size());
}

TEST(RoverAssembly, TheOracleNeedsGroundTruthAndNoOtherStrategyGetsIt) {
  Scenario s;
  s.strategy = "oracle";
  const Field known = knownFieldOf(s.buildField(), false);
  EXPECT_THROW((void)buildControllers(s, builtinStrategies(), s.resolvedStartPoses(),
                                      SwarmEnvironment{&known, nullptr, nullptr}),
               InputError);
}

}  // namespace
}  // namespace swarmplan
