#pragma once
// resolveScenario: the one place that applies a run's levels of parameters, each overriding
// the one before:
//   1. the preset (the arena, swarm size and round length of a competition round)
//   2. the world profile (WorldProfiles.hpp): the command line's, else the file's, else
//      `swarmathon`
//   3. the scenario file: its rovers, minutes, arena.* and params: (in file order)
//   4. the command line's named options (--strategy, --distribution or --layout, --behaviour,
//      --rovers, --minutes, --seed, --fail)
//   5. --param NAME=VALUE, routed by prefix: strategy.* to the strategy's parameters, a
//      caller's own prefixes (the rover driver's driver.* and swarmie.*) to its tables, the rest
//      to the scenario's ParameterTable
// and checks the result (Scenario::validate, strategy parameters against the strategy). The
// simulator's CLI, the sweep, swarmplan-rover and swarmplan-sim-ros all resolve through it.
// Errors are InputError / UnknownNameError naming the file and key or the option.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "swarmplan/maps/Parameters.hpp"
#include "swarmplan/scenario/RoverFailure.hpp"
#include "swarmplan/scenario/Scenario.hpp"

namespace swarmplan {

class StrategyRegistry;

/// A caller's own parameters, set by --param names that start with `prefix` ("driver.").
struct ParameterRoute {
  std::string prefix;
  ParameterTable* table = nullptr;
};

/// What a command line sets on top of a scenario (levels 2, 4 and 5).
struct ScenarioOverrides {
  std::optional<std::string> profile;  ///< --profile (or --noise)
  std::optional<std::string> strategy;
  std::optional<std::string> distribution;  ///< replaces the file's layout, if any
  std::optional<std::string> layout;        ///< --layout FILE: replaces the distribution
  std::optional<std::string> behaviour;     ///< --behaviour: Scenario::controller
  std::optional<int> rovers;
  std::optional<double> minutes;
  std::optional<std::uint64_t> seed;
  std::vector<RoverFailure> failures;  ///< added to the scenario's
  std::vector<std::string> params;     ///< --param NAME=VALUE, in order
  std::vector<ParameterRoute> routes;  ///< prefixes the caller sets itself
  /// A sweep runs several strategies with one --param list: strategy parameters the run's
  /// strategy does not have are then left out (the sweep checks that each belongs to one of
  /// its strategies) instead of refused.
  bool skipOtherStrategiesParams = false;
};

/// The scenario of a run. `strategies` checks the strategy's name and parameters; without it
/// (a caller with no strategy, such as the simulator on ROS) strategy.* parameters are refused.
[[nodiscard]] Scenario resolveScenario(const ScenarioSource& source,
                                       const ScenarioOverrides& overrides,
                                       const StrategyRegistry* strategies = nullptr);

}  // namespace swarmplan
