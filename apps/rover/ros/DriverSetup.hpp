#pragma once
// What both driver modes and the simulator on ROS read from their command lines: the scenario
// resolved with the command line (resolveScenario: driver.* and swarmie.* --param go to the
// driver's parameters, strategy.* to the strategy's, the rest to the scenario), and
// comma-separated rover names. Throws InputError naming the option and value.

#include <string>
#include <vector>

#include "DriverParams.hpp"
#include "swarmplan/planners/strategies/StrategyRegistry.hpp"
#include "swarmplan/scenario/Scenario.hpp"
#include "swarmplan/scenario/ScenarioResolver.hpp"

namespace swarmplan::ros1 {

struct DriverSettings {
  Scenario scenario;
  DriverParams driver;
  SwarmieParams swarmie;
};

/// The scenario `presetOrFile` with `overrides` applied; `strategies` checks the strategy and
/// its parameters (null: strategy.* parameters are refused).
[[nodiscard]] DriverSettings resolveDriverSettings(const std::string& presetOrFile,
                                                   ScenarioOverrides overrides,
                                                   const StrategyRegistry* strategies);

/// "a,b,c" -> {"a", "b", "c"}; each a valid ROS name, no repeats, at least one.
[[nodiscard]] std::vector<std::string> parseRoverNames(const std::string& list,
                                                       const std::string& option);

}  // namespace swarmplan::ros1
