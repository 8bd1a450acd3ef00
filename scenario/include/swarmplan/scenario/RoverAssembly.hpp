#pragma once
// The one way a swarm's controllers are built, in the simulator, in sweeps and on real rovers
// (swarmplan-rover): rover i gets RoverId i, the scenario's strategy with its parameters (one
// value, shared by every rover's factory call), the behaviour parameters, its start pose, the
// field as the rovers know it, the swarm's shared map and its own path planner seed
// Rng(run seed, Planner, i). Ground truth reaches only a strategy that needs it (`oracle`).
// The controller is the scenario's `behaviour`: BehaviourController ("swarmplan") or the
// competition's base code (BaseCodeController, "base-code": no shared map, no planner).

#include <memory>
#include <vector>

#include "swarmplan/maps/Field.hpp"
#include "swarmplan/maps/SharedMapView.hpp"
#include "swarmplan/planners/strategies/SearchStrategy.hpp"
#include "swarmplan/planners/strategies/StrategyRegistry.hpp"
#include "swarmplan/scenario/Scenario.hpp"
#include "swarmplan/swarm/Controller.hpp"

namespace swarmplan {

/// What the strategies may know of `field`: the walls and the zone, and the rocks only when
/// `obstaclesKnown` (world.obstacles_known; in the competition the rocks are not known).
[[nodiscard]] Field knownFieldOf(const Field& field, bool obstaclesKnown);

/// What every controller of a swarm shares besides the scenario; each must outlive them.
struct SwarmEnvironment {
  const Field* knownField = nullptr;        ///< from knownFieldOf
  const SharedMapView* map = nullptr;       ///< the swarm's shared map (null: none)
  const CubeOracle* groundTruth = nullptr;  ///< the simulator's, for the oracle bound only
};

/// One controller per start pose, in rover-id order. Throws UnknownNameError / InputError for
/// an unknown strategy, parameter or behaviour.
[[nodiscard]] std::vector<std::unique_ptr<Controller>> buildControllers(
    const Scenario& scenario, const StrategyRegistry& strategies, const std::vector<Pose2>& starts,
    const SwarmEnvironment& environment);

}  // namespace swarmplan
