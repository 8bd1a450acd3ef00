#include "swarmplan/scenario/WorldProfiles.hpp"

#include <algorithm>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/scenario/Scenario.hpp"
#include "swarmplan/scenario/WorldParams.hpp"

namespace swarmplan {

namespace {

// The figures the noise profiles switch: every sensor noise and drift, and the grab success.
// (`gazebo` and `physical` start from the swarmathon values of these, then set their own.)
const char* const kNoiseParameters[] = {"sonar.noise_sigma",      "gps.noise_sigma",
                                        "gps.drift_sigma",        "imu.yaw_noise_sigma",
                                        "imu.yaw_drift_rate",     "odometry.linear_noise",
                                        "odometry.angular_noise", "gripper.success_probability"};

/// The spec's values of the noise figures: WorldParams' defaults, as round-trip text.
std::vector<ProfileValue> swarmathonNoise() {
  WorldParams defaults;
  ParameterTable table;
  defaults.describe(table);
  std::vector<ProfileValue> values;
  for (const char* name : kNoiseParameters)
    values.push_back({name, table.get(name), "C", "../shared/spec/SWARMATHON.md"});
  return values;
}

std::vector<ProfileValue> idealNoise() {
  std::vector<ProfileValue> values;
  for (const std::string name : kNoiseParameters)
    values.push_back(
        {name, name == "gripper.success_probability" ? "1" : "0", "D", "noise-free by definition"});
  return values;
}

/// `base` with `extra` laid over it: a value of `extra` replaces the one of the same name in
/// place, the others are appended in order.
std::vector<ProfileValue> overlay(std::vector<ProfileValue> base,
                                  const std::vector<ProfileValue>& extra) {
  for (const ProfileValue& v : extra) {
    auto it = std::find_if(base.begin(), base.end(),
                           [&](const ProfileValue& b) { return b.name == v.name; });
    if (it != base.end())
      *it = v;
    else
      base.push_back(v);
  }
  return base;
}

// SBC = BCLab-UNM/SwarmBaseCode-ROS master 013bc3d; spec = ../shared/spec/COMPETITION_SIM.md.
// F values are the fit of scripts/calibrate (docs/FIDELITY.md): change them only by running it.
const std::vector<ProfileValue>& gazeboValues() {
  static const std::vector<ProfileValue> values = {
      {"world.start_delay", "15", "D",
       "SBC ROSAdapter: 30 s of wall clock at a real-time factor of about 0.5"},
      {"camera.pinhole", "true", "C", "SBC swarmie model.sdf: a camera, not a footprint"},
      {"camera.mount_x", "0.145", "C",
       "SBC model.sdf camera pose (0.145, -0.016, 0.088) on the base"},
      {"camera.mount_y", "-0.016", "C", "SBC model.sdf camera pose"},
      {"camera.height", "0.176", "D", "spec: 0.088 m on a base whose centre is 0.088 m up"},
      {"camera.pitch", "0.628319", "C", "SBC model.sdf: 36 deg down"},
      {"camera.horizontal_fov", "1.012291", "C", "SBC model.sdf: 58 deg"},
      {"camera.image_width", "320", "C", "SBC model.sdf"},
      {"camera.image_height", "240", "C", "SBC model.sdf"},
      {"camera.rate", "6", "C", "SBC model.sdf: 6 Hz"},
      {"camera.latency", "0.6", "C",
       "SBC PickUpController: a tag unseen for 0.61 s is lost; frames about 0.6 s late"},
      {"camera.min_tag_pixels", "6", "C", "spec: the AprilTag detector needs >= 6 px edges"},
      {"camera.cube_tag_size", "0.038", "C", "SBC cube model: 0.038 m tag on each face"},
      {"camera.zone_tag_size", "0.04", "D",
       "SBC collection_disk texture: a tag in each 0.0484 m cell"},
      {"camera.zone_tag_spacing", "0.0484", "D", "SBC collection_disk: 21 cells across 1.016 m"},
      {"camera.zone_tag_rows", "3", "C", "SBC collection_disk texture: three rows along each edge"},
      {"camera.detection_probability", "1", "F", "not published: fitted (scripts/calibrate)"},
      {"sonar.rays", "3", "C", "SBC model.sdf: three ray sensors of three rays each"},
      {"sonar.ray_spread", "0.478", "C", "SBC model.sdf: rays over +-0.478 rad"},
      {"sonar.side_angle", "0.436", "C", "SBC model.sdf: side sonars at yaw +-0.436 rad"},
      {"sonar.side_offset", "0.07", "C", "SBC model.sdf: side sonars at y +-0.07 m"},
      {"sonar.mount_offset", "0.15", "C", "SBC model.sdf: sonars at x 0.15 m"},
      {"sonar.min_range", "0.01", "C", "SBC model.sdf"},
      {"sonar.max_range", "3", "C", "SBC model.sdf"},
      {"sonar.noise_sigma", "0.005", "C", "SBC model.sdf"},
      {"sonar.rate", "5", "C", "SBC model.sdf"},
      {"gps.rate", "5", "C", "SBC model.sdf"},
      {"gps.noise_sigma", "0.4", "C", "SBC model.sdf: GPS noise x 0.4 m"},
      {"gps.noise_sigma_y", "0.5", "C", "SBC model.sdf: GPS noise y 0.5 m"},
      {"gps.drift_sigma", "0", "D", "SBC model.sdf: drift frequency 0, so no drift"},
      {"imu.yaw_noise_sigma", "0.01", "C", "SBC model.sdf: IMU heading noise 0.01 rad"},
      {"imu.yaw_drift_rate", "0", "D", "Gazebo's IMU orientation is the truth plus white noise"},
      {"imu.yaw_rate_noise_sigma", "0.015", "C", "SBC model.sdf: yaw-rate noise 0.015 rad/s"},
      {"imu.yaw_rate_bias_rate", "0.000707", "D",
       "spec: bias walk about 0.03 rad/s after 30 min (0.03 / sqrt(1800))"},
      {"odometry.linear_noise", "0", "C",
       "SBC odometry plugin: ground-truth velocities (\"TODO create some non-perfect odometry\")"},
      {"odometry.angular_noise", "0", "C", "SBC odometry plugin: ground-truth velocities"},
      {"gripper.close_time", "0.5", "D",
       "SBC PickUpController: fingers close at 1.5 s, wrist up at 2.0 s"},
      {"gripper.lift_time", "0.5", "D",
       "SBC PickUpController: the wrist lifts 0.5 s after closing"},
      {"gripper.success_probability", "1", "C",
       "SBC gripper plugin: attached when both finger contacts touch (geometry decides)"},
      {"gripper.slip_hazard", "0", "F",
       "not published (SBC issue #57: the cube is dropped at some point): fitted"},
      {"body.pile_stuck_probability", "0", "F",
       "not published (SBC model: rovers get stuck on piles): fitted"},
  };
  return values;
}

const std::vector<ProfileValue>& physicalValues() {
  static const std::vector<ProfileValue> values = {
      {"world.start_delay", "30", "C", "SBC ROSAdapter: 30 s start delay, real time on the rovers"},
      {"camera.horizontal_fov", "0.802851", "D",
       "SBC camera calibration fx 376.7 px at 320 px: 46 deg"},
      {"body.max_speed", "0.3", "U",
       "SBC arduino: motors capped at 120 of 255 PWM; speed at the cap not published"},
      {"odometry.linear_noise", "0.05", "U",
       "wheel odometry slips on the real rovers; size not published"},
      {"odometry.angular_noise", "0.05", "U", "wheel odometry slips; size not published"},
      {"imu.yaw_noise_sigma", "0.05", "U", "magnetometer heading; noise not published"},
      {"imu.yaw_drift_rate", "0.002", "U",
       "magnetometer calibration error per arena; modelled as a slow walk"},
      {"gps.noise_sigma", "0.5", "U", "u-blox GPS; figure not published"},
      {"gps.noise_sigma_y", "-1", "U", "u-blox GPS: both axes alike"},
      {"gps.drift_sigma", "1.0", "U", "a slowly varying GPS bias; size not published"},
      {"gps.drift_tau", "120", "U", "a slowly varying GPS bias; time not published"},
      {"gps.outage_rate", "0.002", "U",
       "the rules cite the GPS node crashing; rate not published (one per ~8 min)"},
      {"gps.outage_duration", "30", "U",
       "outages of tens of seconds (the issue); length not published"},
      {"imu.yaw_offset_sigma", "0.1", "U",
       "magnetometer calibrated per arena; its error not published"},
      {"gripper.success_probability", "0.7", "U",
       "gripper faults on the real rovers; rate not published"},
      {"body.relocate_after", "30", "C",
       "rules 2018-2019: a rover stuck on cubes over 30 s is moved"},
      {"body.relocate_distance", "1", "C", "rules: moved about 1 m"},
      {"field.rotation_random", "1", "U",
       "the report (I-III) calibrates the walls' orientation: the arena's heading in the "
       "GPS/compass frame is not known; drawn uniform per seed"},
      {"field.rotation_known", "0", "D",
       "the report: rovers calibrate the wall orientation and home location themselves"},
  };
  return values;
}

/// The profiles, built once (every run looks its profile up; building them all costs about a
/// million instructions, a percent of a 3-rover round).
const std::vector<WorldProfile>& builtProfiles() {
  static const std::vector<WorldProfile> profiles = {
      {"swarmathon",
       "the competition rovers' sensor noise and drift, 85 % grab success (the defaults)",
       "../shared/spec/SWARMATHON.md", swarmathonNoise()},
      {"ideal", "no sensor noise or drift, every grab succeeds", "noise-free by definition",
       idealNoise()},
      {"gazebo",
       "the competition's Gazebo simulator: pinhole camera and nest tags, ray sonars, its GPS, "
       "IMU and drive, pile and slip hazards",
       "BCLab-UNM/SwarmBaseCode-ROS, ../shared/spec/COMPETITION_SIM.md",
       overlay(swarmathonNoise(), gazeboValues())},
      {"physical",
       "the real rovers: gazebo's world with slower motors, slipping wheels, magnetometer "
       "heading, biased GPS with outages, a narrower camera, gripper faults, the rules' "
       "relocation",
       "the rules and the base code's rover firmware; most sizes unpublished (status U)",
       overlay(overlay(swarmathonNoise(), gazeboValues()), physicalValues())},
  };
  return profiles;
}

}  // namespace

std::vector<WorldProfile> worldProfiles() {
  return builtProfiles();
}

namespace {
const WorldProfile& profileNamed(const std::string& name) {
  std::string known;
  for (const WorldProfile& p : builtProfiles()) {
    if (p.name == name) return p;
    known += (known.empty() ? "" : ", ") + p.name;
  }
  throw UnknownNameError("unknown profile '" + name + "' (known: " + known + ")");
}
}  // namespace

WorldProfile worldProfile(const std::string& name) {
  return profileNamed(name);
}

void applyWorldProfile(ParameterTable& table, const std::string& name) {
  for (const ProfileValue& v : profileNamed(name).values) table.set(v.name, v.value);
}

void applyWorldProfile(WorldParams& world, const std::string& name) {
  ParameterTable table;
  world.describe(table);
  applyWorldProfile(table, name);
}

void applyWorldProfile(Scenario& scenario, const std::string& name) {
  ParameterTable table;
  scenario.describe(table);
  applyWorldProfile(table, name);
  scenario.profile = name;
}

}  // namespace swarmplan
