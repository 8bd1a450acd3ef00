#include "swarmplan/scenario/RoverAssembly.hpp"

#include "swarmplan/maps/Random.hpp"
#include "swarmplan/planners/partition/PartitionMemo.hpp"
#include "swarmplan/scenario/FieldFrame.hpp"
#include "swarmplan/swarm/BaseCodeController.hpp"
#include "swarmplan/swarm/BehaviourController.hpp"

namespace swarmplan {

Field knownFieldOf(const Field& field, bool obstaclesKnown) {
  if (obstaclesKnown) return field;
  return Field::create(field.name(), PolygonWithHoles{field.outer(), {}}, field.zone(),
                       field.name());
}

std::vector<std::unique_ptr<Controller>> buildControllers(const Scenario& scenario,
                                                          const StrategyRegistry& strategies,
                                                          const std::vector<Pose2>& starts,
                                                          const SwarmEnvironment& environment) {
  requireBehaviour(scenario.controller, "behaviour");
  const bool baseCode = scenario.controller == "base-code";
  const StrategyEntry& entry = strategies.get(scenario.strategy);
  const std::unique_ptr<StrategyParameters> parameters = entry.parameters(scenario.strategyParams);
  std::vector<std::unique_ptr<Controller>> controllers;
  controllers.reserve(starts.size());
  // One per run: the rovers' strategies step one at a time, and share what they compute alike.
  const auto partitionMemo = std::make_shared<PartitionMemo>();
  for (std::size_t i = 0; i < starts.size(); ++i) {
    StrategySetup setup;
    setup.id = RoverId{static_cast<int>(i)};
    setup.swarmSize = static_cast<int>(starts.size());
    setup.seed = scenario.seed;
    setup.field = environment.knownField;
    setup.start = starts[i];
    setup.map = baseCode ? nullptr : environment.map;  // the base code has no shared map
    setup.partitionMemo = partitionMemo;
    if (baseCode) {
      controllers.push_back(std::make_unique<BaseCodeController>(
          entry.make(setup, *parameters, environment.groundTruth), scenario.basecode, starts[i]));
      continue;
    }
    BehaviourEnvironment behaviour;
    behaviour.knownField = environment.knownField;
    behaviour.map = environment.map;
    behaviour.plannerSeed = Rng(scenario.seed, RngCategory::Planner, i).next();
    behaviour.fieldRotation = toldFieldRotation(scenario.world.field, scenario.seed);
    controllers.push_back(std::make_unique<BehaviourController>(
        entry.make(setup, *parameters, environment.groundTruth), scenario.behaviour, starts[i],
        behaviour));
  }
  return controllers;
}

}  // namespace swarmplan
