#pragma once
// The grid of a sweep: what the user asks for (SweepSpec: lists of scenarios, world profiles,
// behaviours, strategies, distributions, swarm sizes and seeds, an optional round length and
// --param assignments), the
// key of one run (RunKey: a run is a pure function of it), and SweepPlan, the validated grid
// with the loaded scenarios, which builds the Scenario of any of its runs. Every name and
// parameter is checked when the plan is made, before anything runs or is written.
// A SweepPlan is immutable after create(); scenarioFor() may be called from many threads.

#include <compare>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "swarmplan/planners/strategies/StrategyRegistry.hpp"
#include "swarmplan/scenario/Scenario.hpp"

namespace swarmplan::experiment {

/// One run: everything its outcome is a function of. `profile` and `behaviour` are the ones
/// run (the --profiles / --behaviours item, else the scenario's own); `params` is the --param
/// list as given, joined by spaces ("" for none); `minutes` is the round length actually run.
struct RunKey {
  std::string scenario;
  std::string profile;    ///< world profile (WorldProfiles.hpp)
  std::string behaviour;  ///< the rovers' controller (Scenario::controller)
  std::string strategy;
  std::string distribution;
  int rovers = 0;
  double minutes = 0.0;
  std::string params;
  std::uint64_t seed = 0;

  /// The canonical order of runs.csv: by scenario, profile, behaviour, strategy, distribution,
  /// rovers, minutes, params, then seed (names by byte, numbers by value).
  auto operator<=>(const RunKey&) const = default;
  bool operator==(const RunKey&) const = default;
};

struct SweepSpec {
  std::vector<std::string> scenarios;   ///< preset names or YAML files
  std::vector<std::string> profiles;    ///< empty: each scenario's own world profile
  std::vector<std::string> behaviours;  ///< empty: each scenario's own behaviour
  std::vector<std::string> strategies;  ///< registry names
  /// uniform, clustered, power-law; a scenario with a layout file runs once with its own
  /// cubes instead (distribution "layout" in its keys)
  std::vector<std::string> distributions;
  std::vector<int> rovers;  ///< empty: each scenario's own swarm size
  std::vector<std::uint64_t> seeds;
  std::optional<double> minutes;    ///< empty: each scenario's own round length
  std::vector<std::string> params;  ///< "name=value", scenario or strategy.* parameters
};

/// "a,b,c" as a list; empty items are an error naming `option`.
[[nodiscard]] std::vector<std::string> parseNameList(const std::string& text,
                                                     const std::string& option);
/// "1-30", "1,4,9", "1-3,10" as a list of seeds (ascending ranges only, no duplicates).
[[nodiscard]] std::vector<std::uint64_t> parseSeedList(const std::string& text);
/// "3,6" as swarm sizes (each >= 1).
[[nodiscard]] std::vector<int> parseRoversList(const std::string& text);

class SweepPlan {
 public:
  /// Loads every scenario and checks every name, parameter and range of the grid; throws
  /// InputError / UnknownNameError naming the option and value.
  [[nodiscard]] static SweepPlan create(const SweepSpec& spec);

  /// Every run of the grid, in canonical (RunKey) order, without duplicates.
  [[nodiscard]] const std::vector<RunKey>& runs() const { return runs_; }
  /// The scenario of `key` (its scenario must be one of the plan's), ready for runSimulation.
  [[nodiscard]] Scenario scenarioFor(const RunKey& key) const;
  /// The strategies of the plan's runs (immutable, shared by the sweep's threads).
  [[nodiscard]] const StrategyRegistry& strategies() const { return *registry_; }
  /// One line per layout file with models the reader did not recognise (Layout.hpp).
  [[nodiscard]] const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  std::map<std::string, ScenarioSource> scenarios_;  ///< read once, by the name given
  std::vector<std::string> params_;
  std::shared_ptr<const StrategyRegistry> registry_;  ///< immutable: shared by the threads
  std::vector<RunKey> runs_;
  std::vector<std::string> warnings_;
};

}  // namespace swarmplan::experiment
