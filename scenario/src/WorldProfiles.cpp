#include "swarmplan/scenario/WorldProfiles.hpp"

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/scenario/Scenario.hpp"
#include "swarmplan/scenario/WorldParams.hpp"

namespace swarmplan {

namespace {

// The figures the noise profiles switch: every sensor noise and drift, and the grab success.
const char* const kNoiseParameters[] = {
    "sonar.noise_sigma",      "gps.noise_sigma",      "gps.drift_sigma",
    "imu.yaw_noise_sigma",    "imu.yaw_drift_rate",   "odometry.linear_noise",
    "odometry.angular_noise", "gripper.success_probability"};

/// The spec's values of the noise figures: WorldParams' defaults, as round-trip text.
std::vector<std::pair<std::string, std::string>> swarmathonNoise() {
  WorldParams defaults;
  ParameterTable table;
  defaults.describe(table);
  std::vector<std::pair<std::string, std::string>> values;
  for (const char* name : kNoiseParameters) values.emplace_back(name, table.get(name));
  return values;
}

std::vector<std::pair<std::string, std::string>> idealNoise() {
  std::vector<std::pair<std::string, std::string>> values;
  for (const std::string name : kNoiseParameters)
    values.emplace_back(name, name == "gripper.success_probability" ? "1" : "0");
  return values;
}

}  // namespace

std::vector<WorldProfile> worldProfiles() {
  return {
      {"swarmathon",
       "the competition rovers' sensor noise and drift, 85 % grab success (the defaults)",
       "../shared/spec/SWARMATHON.md", swarmathonNoise()},
      {"ideal", "no sensor noise or drift, every grab succeeds", "noise-free by definition",
       idealNoise()},
  };
}

WorldProfile worldProfile(const std::string& name) {
  std::string known;
  for (WorldProfile& p : worldProfiles()) {
    if (p.name == name) return p;
    known += (known.empty() ? "" : ", ") + p.name;
  }
  throw UnknownNameError("unknown profile '" + name + "' (known: " + known + ")");
}

void applyWorldProfile(ParameterTable& table, const std::string& name) {
  for (const auto& [parameter, value] : worldProfile(name).values) table.set(parameter, value);
}

void applyWorldProfile(Scenario& scenario, const std::string& name) {
  ParameterTable table;
  scenario.describe(table);
  applyWorldProfile(table, name);
  scenario.profile = name;
}

}  // namespace swarmplan
