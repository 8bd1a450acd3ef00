#pragma once
// World profiles: named sets of parameter values that a scenario starts from after its preset
// (`profile:` in a scenario file, `--profile` or its older name `--noise` on the command line),
// so that one word switches the sensor noise, or a whole robot's figures, at once. Values are
// "name=value" assignments on the scenario's ParameterTable (any world or behaviour parameter),
// applied in order; whatever a file, an option or --param sets afterwards wins. The list is
// WorldProfiles.cpp: a profile is added there and nowhere else.

#include <string>
#include <utility>
#include <vector>

#include "swarmplan/maps/Parameters.hpp"

namespace swarmplan {

struct WorldProfile {
  std::string name;
  std::string description;
  std::string source;  ///< where its values come from (a spec, a measurement, a simulator)
  std::vector<std::pair<std::string, std::string>> values;  ///< parameter name, value
};

/// Every profile, in the order `swarmplan scenarios --profiles` lists them.
[[nodiscard]] std::vector<WorldProfile> worldProfiles();
/// The profile called `name`; throws UnknownNameError listing the known names.
[[nodiscard]] WorldProfile worldProfile(const std::string& name);
/// Sets the profile's values in `table` (a scenario's); throws UnknownNameError for an unknown
/// profile.
void applyWorldProfile(ParameterTable& table, const std::string& name);
/// The same on a scenario's parameters; also sets scenario.profile.
void applyWorldProfile(struct Scenario& scenario, const std::string& name);

}  // namespace swarmplan
