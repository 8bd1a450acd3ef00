#include "swarmplan/scenario/ScenarioResolver.hpp"

#include <sstream>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/planners/strategies/StrategyRegistry.hpp"
#include "swarmplan/scenario/CubeDistribution.hpp"
#include "swarmplan/scenario/WorldProfiles.hpp"

namespace swarmplan {

namespace {

constexpr const char* kStrategyPrefix = "strategy.";

bool startsWith(const std::string& text, const std::string& prefix) {
  return text.rfind(prefix, 0) == 0;
}

/// Runs f, prefixing its errors with the file and key, as a scenario file's errors read.
template <class F>
void inFile(const ScenarioSource& source, const std::string& key, F&& f) {
  try {
    f();
  } catch (const UnknownNameError& e) {
    throw UnknownNameError(source.origin + ": " + key + ": " + e.what());
  } catch (const InputError& e) {
    throw InputError(source.origin + ": " + key + ": " + e.what());
  }
}

/// --rovers and --minutes are the parameters "rovers" and "minutes": the same range applies as
/// to --param rovers=N (without it, --minutes 1e300 would run for ever).
void requireInRange(const ParameterTable& table, const std::string& name, double value,
                    const std::string& option) {
  for (const ParameterTable::Entry& e : table.entries()) {
    if (e.name != name) continue;
    if (!(value >= e.min && value <= e.max))
      throw InputError(option + " " + formatNumber(value) + ": out of range [" +
                       formatNumber(e.min) + ", " + formatNumber(e.max) + "]");
  }
}

/// A field.rotation given at a level is used as given: it turns a profile's
/// field.rotation_random off, unless the same level sets that too.
struct RotationGiven {
  bool rotation = false, random = false;
  void note(const std::string& name) {
    rotation = rotation || name == "field.rotation";
    random = random || name == "field.rotation_random";
  }
  void apply(ParameterTable& table) const {
    if (rotation && !random) table.set("field.rotation_random", "0");
  }
};

}  // namespace

Scenario resolveScenario(const ScenarioSource& source, const ScenarioOverrides& o,
                         const StrategyRegistry* strategies) {
  // 1. The preset, with the file's own keys.
  Scenario s = source.base;
  ParameterTable table;
  s.describe(table);

  // 2. The profile.
  s.profile = o.profile ? *o.profile : !source.profile.empty() ? source.profile : s.profile;
  if (o.profile) {
    applyWorldProfile(table, s.profile);
  } else {
    inFile(source, "profile", [&] { applyWorldProfile(table, s.profile); });
  }

  // 3. The file's parameters, then the file on its own must make sense.
  RotationGiven fileRotation;
  for (const ScenarioSource::Assignment& a : source.parameters) {
    if (!table.has(a.name)) throw UnknownNameError(source.origin + ": unknown key '" + a.key + "'");
    inFile(source, a.key, [&] { table.set(a.name, a.value); });
    fileRotation.note(a.name);
  }
  fileRotation.apply(table);
  if (source.isFile) inFile(source, "scenario", [&] { s.validate(); });

  // 4. The command line's named options.
  if (o.strategy) s.strategy = *o.strategy;
  if (o.distribution && o.layout)
    throw InputError("give --layout FILE or --distribution NAME, not both");
  if (o.distribution) {
    if (*o.distribution == "layout")
      throw UnknownNameError("--distribution 'layout': give the layout's file with --layout FILE");
    s.distribution = *o.distribution;
    s.layout.reset();
  }
  if (o.layout) {
    try {
      s.layout = readLayout(*o.layout);
    } catch (const InputError& e) {
      throw InputError(std::string("--layout: ") + e.what());
    }
    s.distribution = "layout";
  }
  if (o.behaviour) {
    requireBehaviour(*o.behaviour, "--behaviour");
    s.controller = *o.behaviour;
  }
  if (o.rovers) {
    if (*o.rovers < 1)
      throw InputError("--rovers " + std::to_string(*o.rovers) + ": at least 1 rover is needed");
    requireInRange(table, "rovers", *o.rovers, "--rovers");
    s.rovers = *o.rovers;
  }
  if (o.minutes) {
    if (!(*o.minutes > 0.0))
      throw InputError("--minutes " + formatNumber(*o.minutes) + ": must be more than 0");
    requireInRange(table, "minutes", *o.minutes, "--minutes");
    s.minutes = *o.minutes;
  }
  if (o.seed) s.seed = *o.seed;
  s.failures.insert(s.failures.end(), o.failures.begin(), o.failures.end());
  // Names are checked here, before anything runs, so that errors name what was given.
  const StrategyEntry* entry = strategies != nullptr ? &strategies->get(s.strategy) : nullptr;
  if (!s.layout) (void)parseDistribution(s.distribution);

  // 5. --param, routed by prefix.
  std::vector<std::string> entryNames;
  if (entry != nullptr) entryNames = entry->parameterNames();
  auto hasParameter = [&](const std::string& name) {
    for (const std::string& n : entryNames)
      if (n == name) return true;
    return false;
  };
  RotationGiven cliRotation;
  for (const std::string& assignment : o.params) {
    std::pair<std::string, std::string> split;
    try {
      split = splitAssignment(assignment);
    } catch (const InputError& e) {
      throw InputError(std::string("--param: ") + e.what());
    }
    const auto& [name, value] = split;
    try {
      if (startsWith(name, kStrategyPrefix)) {
        if (entry == nullptr) throw InputError("strategy parameters need a strategy (--strategy)");
        if (o.skipOtherStrategiesParams && !hasParameter(name)) continue;
        (void)entry->parameters({{name, value}});  // names this option if it is wrong
        s.strategyParams.emplace_back(name, value);
        continue;
      }
      ParameterTable* target = &table;
      for (const ParameterRoute& route : o.routes)
        if (startsWith(name, route.prefix)) target = route.table;
      target->set(name, value);
      if (target == &table) cliRotation.note(name);
    } catch (const InputError& e) {
      throw InputError("--param '" + assignment + "': " + e.what());
    }
  }
  cliRotation.apply(table);

  // The strategy's parameters (the file's, then --param's) as the factory will get them: every
  // name must be the strategy's and every value in range.
  if (entry != nullptr) {
    if (o.skipOtherStrategiesParams) {
      std::vector<std::pair<std::string, std::string>> own;
      for (const auto& [name, value] : s.strategyParams)
        if (hasParameter(startsWith(name, kStrategyPrefix) ? name : kStrategyPrefix + name))
          own.emplace_back(name, value);
      s.strategyParams = std::move(own);
    }
    const std::string origin = source.isFile ? source.origin + ": " : std::string();
    try {
      (void)entry->parameters(s.strategyParams);
    } catch (const UnknownNameError& e) {
      throw UnknownNameError(origin + e.what());
    } catch (const InputError& e) {
      throw InputError(origin + e.what());
    }
  }
  s.validate();
  return s;
}

}  // namespace swarmplan
