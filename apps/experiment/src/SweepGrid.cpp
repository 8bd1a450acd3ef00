#include "swarmplan/experiment/SweepGrid.hpp"

#include <algorithm>
#include <charconv>
#include <set>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Parameters.hpp"
#include "swarmplan/maps/WorkLimits.hpp"
#include "swarmplan/planners/strategies/StrategyRegistry.hpp"
#include "swarmplan/scenario/CubeDistribution.hpp"
#include "swarmplan/scenario/ScenarioResolver.hpp"
#include "swarmplan/scenario/WorldProfiles.hpp"

namespace swarmplan::experiment {

namespace {

constexpr const char* kStrategyPrefix = "strategy.";

std::uint64_t parseUnsigned(const std::string& text, const std::string& what) {
  std::uint64_t value = 0;
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), last, value);
  if (text.empty() || text.front() == '+' || text.front() == '-' || ec != std::errc() ||
      ptr != last)
    throw InputError(what + " '" + text + "': expected an integer in [0, 2^64)");
  return value;
}

bool isStrategyParameter(const std::string& name) {
  return name.rfind(kStrategyPrefix, 0) == 0;
}

std::string fullStrategyName(const std::string& name) {
  return isStrategyParameter(name) ? name : std::string(kStrategyPrefix) + name;
}

std::string joinParams(const std::vector<std::string>& params) {
  std::string out;
  for (const std::string& p : params) {
    if (!out.empty()) out += ' ';
    out += p;
  }
  return out;
}

}  // namespace

std::vector<std::string> parseNameList(const std::string& text, const std::string& option) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (item.empty()) throw InputError(option + " '" + text + "': an item of the list is empty");
    if (std::find(out.begin(), out.end(), item) == out.end()) out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::vector<std::uint64_t> parseSeedList(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  for (const std::string& item : parseNameList(text, "--seeds")) {
    const std::size_t dash = item.find('-', 1);
    if (dash == std::string::npos) {
      seeds.push_back(parseUnsigned(item, "--seeds"));
      continue;
    }
    const std::uint64_t first = parseUnsigned(item.substr(0, dash), "--seeds");
    const std::uint64_t last = parseUnsigned(item.substr(dash + 1), "--seeds");
    if (last < first)
      throw InputError("--seeds '" + item + "': a range must go up (first-last, first <= last)");
    // Before the range is expanded: the whole list must fit in one sweep.
    if (last - first >= limits::kMaxSweepRuns ||
        seeds.size() + (last - first) >= limits::kMaxSweepRuns)
      throw InputError("--seeds '" + text + "': more than " +
                       std::to_string(limits::kMaxSweepRuns) + " seeds; a sweep has at most " +
                       std::to_string(limits::kMaxSweepRuns) + " runs");
    for (std::uint64_t s = first;; ++s) {
      seeds.push_back(s);
      if (s == last) break;
    }
  }
  std::vector<std::uint64_t> sorted = seeds;
  std::sort(sorted.begin(), sorted.end());
  const auto dup = std::adjacent_find(sorted.begin(), sorted.end());
  if (dup != sorted.end())
    throw InputError("--seeds '" + text + "': seed " + std::to_string(*dup) + " appears twice");
  return seeds;
}

std::vector<int> parseRoversList(const std::string& text) {
  std::vector<int> out;
  for (const std::string& item : parseNameList(text, "--rovers")) {
    const std::uint64_t n = parseUnsigned(item, "--rovers");
    if (n < 1 || n > static_cast<std::uint64_t>(limits::kMaxRovers))
      throw InputError("--rovers '" + item + "': a swarm has 1 to " +
                       std::to_string(limits::kMaxRovers) + " rovers");
    out.push_back(static_cast<int>(n));
  }
  return out;
}

SweepPlan SweepPlan::create(const SweepSpec& spec) {
  if (spec.scenarios.empty()) throw InputError("--scenarios: give at least one scenario");
  if (spec.strategies.empty()) throw InputError("--strategies: give at least one strategy");
  if (spec.distributions.empty())
    throw InputError("--distributions: give at least one distribution");
  if (spec.seeds.empty()) throw InputError("--seeds: give at least one seed");
  if (spec.minutes && !(*spec.minutes > 0.0 && *spec.minutes <= limits::kMaxMinutes))
    throw InputError("--minutes " + formatNumber(*spec.minutes) + ": must be in (0, " +
                     formatNumber(limits::kMaxMinutes) + "]");
  // The grid's size before any of its cells is checked or listed (every axis is at least 1).
  {
    const double runs = static_cast<double>(spec.scenarios.size()) *
                        static_cast<double>(spec.strategies.size()) *
                        static_cast<double>(spec.distributions.size()) *
                        static_cast<double>(std::max<std::size_t>(1, spec.rovers.size())) *
                        static_cast<double>(spec.seeds.size());
    if (runs > static_cast<double>(limits::kMaxSweepRuns))
      throw InputError("the sweep's grid has " + formatNumber(runs) +
                       " runs (scenarios x strategies x distributions x rovers x seeds); a "
                       "sweep has at most " +
                       std::to_string(limits::kMaxSweepRuns));
  }

  SweepPlan plan;
  plan.params_ = spec.params;
  plan.registry_ = std::make_shared<const StrategyRegistry>(builtinStrategies());
  const StrategyRegistry& registry = *plan.registry_;
  for (const std::string& name : spec.strategies) (void)registry.get(name);
  for (const std::string& name : spec.distributions) (void)parseDistribution(name);
  for (const std::string& name : spec.profiles) {
    try {
      (void)worldProfile(name);
    } catch (const UnknownNameError& e) {
      throw UnknownNameError(std::string("--profiles: ") + e.what());
    }
  }
  for (const std::string& name : spec.behaviours) requireBehaviour(name, "--behaviours");

  // Strategy parameters (--param's and the scenario files') must belong to at least one of the
  // swept strategies; each run then takes those of its own strategy (resolveScenario).
  std::set<std::string> sweptNames;
  for (const std::string& s : spec.strategies)
    for (const std::string& name : registry.get(s).parameterNames()) sweptNames.insert(name);
  // --param: the grid's own axes are options, not parameters.
  for (const std::string& assignment : spec.params) {
    std::pair<std::string, std::string> split;
    try {
      split = splitAssignment(assignment);
    } catch (const InputError& e) {
      throw InputError(std::string("--param: ") + e.what());
    }
    if (split.first == "rovers" || split.first == "minutes")
      throw InputError("--param '" + assignment + "': use --" + split.first + " in a sweep");
    if (split.first == "behaviour")
      throw InputError("--param '" + assignment + "': use --behaviours in a sweep");
    if (assignment.find(' ') != std::string::npos)
      throw InputError("--param '" + assignment + "': spaces are not allowed in a sweep");
    if (isStrategyParameter(split.first) && sweptNames.count(split.first) == 0)
      throw UnknownNameError("--param '" + assignment +
                             "': none of the swept strategies has this parameter");
  }

  for (const std::string& name : spec.scenarios) {
    ScenarioSource source;
    try {
      source = readScenarioSource(name);
      (void)resolveScenario(source, ScenarioOverrides{});  // the file on its own is whole
    } catch (const InputError& e) {
      throw InputError(std::string("--scenarios: ") + e.what());
    }
    for (const auto& [param, value] : source.base.strategyParams)
      if (sweptNames.count(fullStrategyName(param)) == 0)
        throw UnknownNameError("--scenarios: " + name + ": strategy parameter '" + param +
                               "': none of the swept strategies has this parameter");
    plan.scenarios_.emplace(name, std::move(source));
  }

  std::set<RunKey> keys;
  for (const std::string& scenarioName : spec.scenarios) {
    const Scenario base = resolveScenario(plan.scenarios_.at(scenarioName), ScenarioOverrides{});
    const std::vector<int> sizes =
        spec.rovers.empty() ? std::vector<int>{base.rovers} : spec.rovers;
    const std::vector<std::string> profiles =
        spec.profiles.empty() ? std::vector<std::string>{base.profile} : spec.profiles;
    const std::vector<std::string> behaviours =
        spec.behaviours.empty() ? std::vector<std::string>{base.controller} : spec.behaviours;
    const double minutes = spec.minutes.value_or(base.minutes);
    // A scenario with a layout file places its own cubes: one cell, distribution "layout",
    // instead of one per swept distribution.
    const std::vector<std::string> distributions =
        base.layout ? std::vector<std::string>{base.distribution} : spec.distributions;
    if (base.layout) {
      const std::string warning = unrecognisedWarning(*base.layout);
      if (!warning.empty()) plan.warnings_.push_back(warning);
    }
    const std::string params = joinParams(spec.params);
    for (const std::string& profile : profiles)
      for (const std::string& behaviour : behaviours)
        for (const std::string& strategy : spec.strategies)
          for (const std::string& distribution : distributions)
            for (int rovers : sizes) {
              RunKey key{.scenario = scenarioName,
                         .profile = profile,
                         .behaviour = behaviour,
                         .strategy = strategy,
                         .distribution = distribution,
                         .rovers = rovers,
                         .minutes = minutes,
                         .params = params,
                         .seed = spec.seeds.front()};
              // Checks the parameters and the combination once per cell of the grid; a seed
              // changes nothing that validate() looks at.
              try {
                (void)plan.scenarioFor(key);
              } catch (const UnknownNameError&) {
                throw;
              } catch (const InputError& e) {
                throw InputError("scenario '" + scenarioName + "' (" + profile + ", " + behaviour +
                                 ") with " + std::to_string(rovers) + " rovers: " + e.what());
              }
              for (std::uint64_t seed : spec.seeds) {
                key.seed = seed;
                keys.insert(key);
              }
            }
  }
  plan.runs_.assign(keys.begin(), keys.end());
  return plan;
}

Scenario SweepPlan::scenarioFor(const RunKey& key) const {
  const auto found = scenarios_.find(key.scenario);
  if (found == scenarios_.end())
    throw UnknownNameError("scenario '" + key.scenario + "' is not in this sweep");
  ScenarioOverrides overrides;
  overrides.profile = key.profile;
  overrides.behaviour = key.behaviour;
  overrides.strategy = key.strategy;
  // A layout's runs keep the scenario's cubes (their key's distribution is "layout").
  if (!found->second.base.layout) overrides.distribution = key.distribution;
  overrides.rovers = key.rovers;
  overrides.minutes = key.minutes;
  overrides.seed = key.seed;
  overrides.params = params_;
  overrides.skipOtherStrategiesParams = true;  // a sweep over several strategies sets each one's
  return resolveScenario(found->second, overrides, registry_.get());
}

}  // namespace swarmplan::experiment
