#pragma once
// World profiles: named sets of world parameter values, each value with its source, applied on
// top of the swarmathon noise (applyNoiseProfile). `gazebo` is the competition's Gazebo
// simulator (BCLab-UNM SwarmBaseCode-ROS), `physical` adds what the real rovers do on top of it.
// Every value stays a parameter: a profile only changes defaults, --param and `params:` still
// override them. Sources: ../shared/spec/COMPETITION_SIM.md (C read in the source, D derived,
// U unconfirmed, F fitted by scripts/calibrate on the one anchor, docs/FIDELITY.md).

#include <string>
#include <vector>

namespace swarmplan {

struct WorldParams;

struct ProfileValue {
  std::string name;    ///< parameter name (`swarmplan scenarios --parameters`)
  std::string value;   ///< as it would be given to --param
  std::string status;  ///< C, D, U or F
  std::string source;  ///< where the value comes from
};

/// The profiles of this file, in the order listed ("gazebo", "physical").
[[nodiscard]] const std::vector<std::string>& worldProfileNames();
[[nodiscard]] bool isWorldProfile(const std::string& name);
/// The values of a profile (for "physical": gazebo's first, then its own). Throws
/// UnknownNameError for a name that is not a world profile.
[[nodiscard]] std::vector<ProfileValue> worldProfileValues(const std::string& name);
/// Sets the profile's values on `params`.
void applyWorldProfile(WorldParams& params, const std::string& name);

}  // namespace swarmplan
