#include "DriverSetup.hpp"

#include <set>
#include <sstream>

#include "TopicProfile.hpp"
#include "swarmplan/maps/Errors.hpp"

namespace swarmplan::ros1 {

DriverSettings resolveDriverSettings(const std::string& presetOrFile, ScenarioOverrides overrides,
                                     const StrategyRegistry* strategies) {
  DriverSettings settings;
  ParameterTable driverTable;
  settings.driver.describe(driverTable, "driver.");
  settings.swarmie.describe(driverTable, "swarmie.");
  overrides.routes.push_back({"driver.", &driverTable});
  overrides.routes.push_back({"swarmie.", &driverTable});
  settings.scenario = resolveScenario(readScenarioSource(presetOrFile), overrides, strategies);
  return settings;
}

std::vector<std::string> parseRoverNames(const std::string& list, const std::string& option) {
  std::vector<std::string> names;
  std::set<std::string> seen;
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    validateRoverName(name, option);
    if (!seen.insert(name).second)
      throw InputError(option + " '" + list + "': rover '" + name + "' is named twice");
    names.push_back(name);
  }
  if (names.empty() || (!list.empty() && list.back() == ','))
    throw InputError(option + " '" + list + "': expected NAME,NAME,... (at least one rover)");
  return names;
}

}  // namespace swarmplan::ros1
