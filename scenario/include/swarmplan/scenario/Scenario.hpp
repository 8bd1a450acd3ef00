#pragma once
// Scenario: everything a run is a pure function of, besides the strategy's own parameters:
// the field, swarm size, round length, cube layout, world and behaviour parameters, world
// profile and seed. Read from a preset name or a YAML scenario file (ScenarioSource) and
// resolved with the command line by resolveScenario (ScenarioResolver.hpp), which alone applies
// the levels preset -> profile -> file -> command-line options -> --param (docs/SCENARIOS.md).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "swarmplan/maps/Arena.hpp"
#include "swarmplan/maps/Field.hpp"
#include "swarmplan/maps/Parameters.hpp"
#include "swarmplan/scenario/Layout.hpp"
#include "swarmplan/scenario/RoverFailure.hpp"
#include "swarmplan/scenario/WorldParams.hpp"
#include "swarmplan/swarm/BaseCodeParams.hpp"
#include "swarmplan/swarm/BehaviourParams.hpp"

namespace swarmplan {

struct Scenario {
  std::string name = "swarmathon-prelim";
  ArenaParams arena;                 ///< used when `customField` is empty
  std::optional<Field> customField;  ///< a field read from GeoJSON/YAML instead of the arena
  std::vector<Pose2> startPoses;     ///< empty: the rules' start poses for `rovers`
  int rovers = 3;
  double minutes = 30.0;
  std::uint64_t seed = 1;
  std::string strategy = "random-walk";
  /// A cube distribution (CubeDistribution.hpp), or "layout" when `layout` places the cubes.
  std::string distribution = "power-law";
  /// Cubes and rocks read from a file (`layout:`, --layout) instead of the distribution and the
  /// arena's seeded rocks; set exactly when `distribution` is "layout".
  std::optional<Layout> layout;
  LayoutParams layoutParams;           ///< parameters layout.*
  std::string profile = "swarmathon";  ///< the world profile (WorldProfiles.hpp) applied
  WorldParams world;
  BehaviourParams behaviour;
  /// The rovers' controller (parameter `behaviour`): "swarmplan" (BehaviourController, the
  /// default) or "base-code" (BaseCodeController with `basecode`).
  std::string controller = "swarmplan";
  BaseCodeParams basecode;
  /// "name=value" assignments for the strategy's parameters ("strategy.step_length=0.6"),
  /// handed as values to the strategy's factory (StrategyEntry::parameters).
  std::vector<std::pair<std::string, std::string>> strategyParams;
  /// Rovers that stop mid-run (0-based rover index, time in s); see RoverFailure.
  std::vector<RoverFailure> failures;

  /// Binds every numeric parameter (world, behaviour, arena) into `table`.
  void describe(ParameterTable& table);
  /// The field of this scenario (the arena built from `seed`, or the custom field); with a
  /// layout, its rocks are the holes (the arena places none of its own).
  [[nodiscard]] Field buildField() const;
  /// The start poses (explicit, or the rules' for `rovers`).
  [[nodiscard]] std::vector<Pose2> resolvedStartPoses() const;
  /// The cube centres of the layout on buildField() (Layout.hpp's checks); empty without one.
  [[nodiscard]] std::vector<Vec2> layoutCubeCentres(const Field& field) const;
  /// Throws InputError for impossible values (rovers < 1, minutes <= 0, a failure of a rover
  /// that does not exist, a layout cube outside the field, ...).
  void validate() const;
};

/// The rovers' controllers a scenario may name (Scenario::controller), in the order help lists
/// them: swarmplan, base-code.
[[nodiscard]] const std::vector<std::string>& behaviourNames();
/// Throws UnknownNameError "<who> '<name>': not a behaviour (known: ...)" unless `name` is one
/// of behaviourNames().
void requireBehaviour(const std::string& name, const std::string& who);

/// What a preset or a scenario file says, before the levels are applied (resolveScenario).
struct ScenarioSource {
  /// One parameter assignment of the file, with the key that names it in errors.
  struct Assignment {
    std::string name, value, key;
  };
  std::string origin;  ///< the preset's name or the file's path
  bool isFile = false;
  /// The preset with the file's own keys: name, seed, strategy, distribution or layout, field,
  /// start_poses, failures (not its parameters, which come after the profile).
  Scenario base;
  std::string profile;                 ///< the file's `profile:` (or `noise:`); empty: the default
  std::vector<Assignment> parameters;  ///< rovers, minutes, arena.*, params: in file order
};

/// A preset by name (swarmathon-prelim, swarmathon-final, swarmathon-prelim-rocks) or a YAML
/// scenario file by path. Throws UnknownNameError / InputError naming the file and key.
[[nodiscard]] ScenarioSource readScenarioSource(const std::string& presetOrPath);
/// The text of a YAML scenario file; `file` names every error and is where relative field
/// paths are taken from. Throws InputError / UnknownNameError.
[[nodiscard]] ScenarioSource parseScenarioSource(const std::string& text, const std::string& file);

/// readScenarioSource, resolved with no command line (resolveScenario).
[[nodiscard]] Scenario loadScenario(const std::string& presetOrPath);

}  // namespace swarmplan
