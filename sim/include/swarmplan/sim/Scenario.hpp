#pragma once
// Scenario: everything a run is a pure function of, besides the strategy's own parameters:
// the field, swarm size, round length, cube layout, world and behaviour parameters, noise
// profile and seed. Built from a preset name or a YAML scenario file that starts from a preset
// and may override every parameter (docs/SCENARIOS.md).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "swarmplan/maps/Arena.hpp"
#include "swarmplan/maps/Field.hpp"
#include "swarmplan/maps/Parameters.hpp"
#include "swarmplan/sim/CubeLayout.hpp"
#include "swarmplan/sim/World.hpp"
#include "swarmplan/sim/WorldParams.hpp"
#include "swarmplan/swarm/BaseCodeParams.hpp"
#include "swarmplan/swarm/BehaviourParams.hpp"

namespace swarmplan {

struct Scenario {
  std::string name = "swarmathon-prelim";
  ArenaParams arena;                    ///< used when `customField` is empty
  std::optional<Field> customField;     ///< a field read from GeoJSON/YAML instead of the arena
  std::vector<Pose2> startPoses;        ///< empty: the rules' start poses for `rovers`
  int rovers = 3;
  double minutes = 30.0;
  std::uint64_t seed = 1;
  std::string strategy = "random-walk";
  std::string distribution = "power-law";
  std::string noise = "swarmathon";
  WorldParams world;
  BehaviourParams behaviour;
  /// The rovers' controller (parameter `behaviour`): "swarmplan" (BehaviourController, the
  /// default) or "base-code" (BaseCodeController with `basecode`).
  std::string controller = "swarmplan";
  BaseCodeParams basecode;
  /// "name=value" assignments for the strategy's parameters ("strategy.step_length=0.6"),
  /// applied by whoever builds the strategies.
  std::vector<std::pair<std::string, std::string>> strategyParams;
  /// Rovers that stop mid-run (0-based rover index, time in s); see RoverFailure.
  std::vector<RoverFailure> failures;

  /// Binds every numeric parameter (world, behaviour, arena) into `table`.
  void describe(ParameterTable& table);
  /// The field of this scenario (the arena built from `seed`, or the custom field).
  [[nodiscard]] Field buildField() const;
  /// The start poses (explicit, or the rules' for `rovers`).
  [[nodiscard]] std::vector<Pose2> resolvedStartPoses() const;
  /// Throws InputError for impossible values (rovers < 1, minutes <= 0, a failure of a rover
  /// that does not exist, ...).
  void validate() const;
};

/// A preset by name (swarmathon-prelim, swarmathon-final, swarmathon-prelim-rocks) or a YAML
/// scenario file by path. Throws UnknownNameError / InputError naming the file and key.
[[nodiscard]] Scenario loadScenario(const std::string& presetOrPath);

/// Parses "ROVER@SECONDS" (the CLI's --fail); throws InputError naming `text`.
[[nodiscard]] RoverFailure parseRoverFailure(const std::string& text);

}  // namespace swarmplan
