#pragma once
// World profiles: named sets of parameter values that a scenario starts from after its preset
// (`profile:` in a scenario file, `--profile` or its older name `--noise` on the command line),
// so that one word switches the sensor noise, or a whole robot's figures, at once. Values are
// "name=value" assignments on the scenario's ParameterTable (any world or behaviour parameter),
// applied in order; whatever a file, an option or --param sets afterwards wins. The list is
// WorldProfiles.cpp: a profile is added there and nowhere else. `gazebo` is the competition's
// Gazebo simulator (BCLab-UNM SwarmBaseCode-ROS), `physical` adds what the real rovers do on
// top of it; both start from the swarmathon noise.

#include <string>
#include <utility>
#include <vector>

#include "swarmplan/maps/Parameters.hpp"

namespace swarmplan {

/// One value of a profile with where it comes from. Status as in
/// ../shared/spec/COMPETITION_SIM.md: C read in the source, D derived, U unconfirmed, F fitted
/// by scripts/calibrate on the one anchor (docs/FIDELITY.md; change an F value only by running
/// it).
struct ProfileValue {
  std::string name;    ///< parameter name (`swarmplan scenarios --parameters`)
  std::string value;   ///< as it would be given to --param
  std::string status;  ///< C, D, U or F
  std::string source;  ///< where the value comes from
};

struct WorldProfile {
  std::string name;
  std::string description;
  std::string source;  ///< where its values come from (a spec, a measurement, a simulator)
  std::vector<ProfileValue> values;  ///< in the order they are set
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
/// The same on world parameters alone (every profile here sets only world parameters).
void applyWorldProfile(struct WorldParams& world, const std::string& name);

}  // namespace swarmplan
