#include "swarmplan/scenario/WorldParams.hpp"

#include <cmath>
#include <sstream>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/maps/WorkLimits.hpp"
#include "swarmplan/scenario/FieldFrame.hpp"

namespace swarmplan {

namespace {
// Upper bounds that only catch typos (a 1e6 m rover), not physics.
constexpr double kBig = 1e6;
}  // namespace

void RoverBodyParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "length", &length, "m", "body length", 1e-3, 100.0);
  t.add(p + "width", &width, "m", "body width, wheels included", 1e-3, 100.0);
  t.add(p + "wheelbase", &wheelbase, "m", "track width of the skid-steer", 1e-3, 100.0);
  t.add(p + "contact_radius", &contactRadius, "m", "radius of the disc used for contacts", 1e-3,
        100.0);
  t.add(p + "max_speed", &maxSpeed, "m/s", "top linear speed", 1e-3, 100.0);
  t.add(p + "max_turn_rate", &maxTurnRate, "rad/s", "top turn rate", 1e-3, 100.0);
  t.add(p + "gripper_reach", &gripperReach, "m", "gripper point ahead of the centre", 0.0, 10.0);
  t.add(p + "grasp_radius", &graspRadius, "m",
        "radius around the gripper point a cube is grabbed in", 1e-4, 10.0);
  t.add(p + "turn_time_constant", &turnTimeConstant, "s",
        "lag of the turn rate behind its command (0: instant)", 0.0, 100.0);
  t.add(p + "pile_stuck_probability", &pileStuckProbability, "",
        "probability that a contact with a pile leaves the rover stuck on it until it reverses",
        0.0, 1.0);
  t.add(p + "pile_min_cubes", &pileMinCubes, "", "cubes under the body at once that make a pile", 2,
        1000);
  t.add(p + "relocate_after", &relocateAfter, "s",
        "stuck on a pile this long, the rover is moved back and freed (0: never)", 0.0, kBig);
  t.add(p + "relocate_distance", &relocateDistance, "m", "how far a stuck rover is moved back", 0.0,
        100.0);
}

void SonarParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "side_angle", &sideAngle, "rad", "aim of the left/right sonars (+-)", 0.0, kPi);
  t.add(p + "half_cone", &halfCone, "rad", "half-angle of each sonar cone", 1e-4, kPi / 2);
  t.add(p + "min_range", &minRange, "m", "shortest range reported", 0.0, kBig);
  t.add(p + "max_range", &maxRange, "m", "longest range reported", 1e-3, kBig);
  t.add(p + "noise_sigma", &noiseSigma, "m", "Gaussian range noise", 0.0, kBig);
  t.add(p + "rate", &rate, "Hz", "readings per second", 1e-3, 1e4);
  t.add(p + "mount_offset", &mountOffset, "m", "sonars ahead of the centre", 0.0, 10.0);
  t.add(p + "rays", &rays, "", "rays per sonar (0: the cone model)", 0, 64);
  t.add(p + "ray_spread", &raySpread, "rad", "outermost ray from a sonar's aim (rays > 1)", 0.0,
        kPi / 2);
  t.add(p + "side_offset", &sideOffset, "m", "left/right sonars this far to each side", 0.0, 10.0);
}

double CameraParams::footprintWidth() const {
  // The ground trapezoid seen by the camera, measured across at the middle of its depth.
  const double midRange = 0.5 * (nearRange + farRange);
  return 2.0 * midRange * std::tan(0.5 * horizontalFov);
}

void CameraParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "horizontal_fov", &horizontalFov, "rad", "horizontal field of view", 1e-3, kPi - 1e-3);
  t.add(p + "near_range", &nearRange, "m", "nearest ground seen, ahead of the centre", 0.0, kBig);
  t.add(p + "far_range", &farRange, "m", "farthest ground seen, ahead of the centre", 1e-3, kBig);
  t.add(p + "latency", &latency, "s", "delay from capture to delivery of detections", 0.0, kBig);
  t.add(p + "rate", &rate, "Hz", "frames captured per second", 1e-3, 1e4);
  t.add(p + "zone_tag_spacing", &zoneTagSpacing, "m", "spacing of the tags on the zone's edge",
        1e-3, kBig);
  t.add(p + "zone_tag_rows", &zoneTagRows, "",
        "rows of nest tags inside the zone's edge (0: one tag per spacing on the edge itself)", 0,
        1000);
  t.add(p + "pinhole", &pinhole,
        "pinhole camera: tags seen only whole and large enough in the image");
  t.add(p + "mount_x", &mountX, "m", "camera ahead of the rover centre (pinhole)", -10.0, 10.0);
  t.add(p + "mount_y", &mountY, "m", "camera left of the axis (pinhole)", -10.0, 10.0);
  t.add(p + "height", &height, "m", "camera above the ground (pinhole)", 1e-3, 10.0);
  t.add(p + "pitch", &pitch, "rad", "camera pitched down (pinhole)", 0.0, kPi / 2);
  t.add(p + "image_width", &imageWidth, "px", "image width (pinhole)", 1, 100000);
  t.add(p + "image_height", &imageHeight, "px", "image height (pinhole)", 1, 100000);
  t.add(p + "min_tag_pixels", &minTagPixels, "px", "shortest tag edge detected (pinhole)", 0.0,
        1e5);
  t.add(p + "cube_tag_size", &cubeTagSize, "m", "side of the tag on a cube's face (pinhole)", 1e-4,
        10.0);
  t.add(p + "zone_tag_size", &zoneTagSize, "m", "side of a nest tag (pinhole)", 1e-4, 10.0);
  t.add(p + "detection_probability", &detectionProbability, "",
        "probability that a tag in view is detected in a frame", 0.0, 1.0);
  t.add(p + "blackout_rate", &blackoutRate, "1/s",
        "hazard of a camera blackout starting (no frames during it)", 0.0, 100.0);
  t.add(p + "blackout_duration", &blackoutDuration, "s", "length of a camera blackout", 0.0, kBig);
}

void GripperParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "close_time", &closeTime, "s", "time for the fingers to close", 0.0, kBig);
  t.add(p + "lift_time", &liftTime, "s", "time after closing for the wrist to lift", 0.0, kBig);
  t.add(p + "open_time", &openTime, "s", "time to release a cube", 0.0, kBig);
  t.add(p + "success_probability", &successProbability, "",
        "probability that a grab on a cube in the grasp area succeeds", 0.0, 1.0);
  t.add(p + "slip_hazard", &slipHazard, "1/s", "hazard of a held cube slipping out", 0.0, kBig);
}

void GpsParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "rate", &rate, "Hz", "fixes per second", 1e-3, 1e4);
  t.add(p + "noise_sigma", &noiseSigma, "m", "white noise per fix and axis", 0.0, kBig);
  t.add(p + "noise_sigma_y", &noiseSigmaY, "m",
        "white noise of y when >= 0 (negative: noise_sigma for both axes)", -1.0, kBig);
  t.add(p + "outage_rate", &outageRate, "1/s", "hazard of a GPS outage starting", 0.0, 100.0);
  t.add(p + "outage_duration", &outageDuration, "s", "length of a GPS outage", 0.0, kBig);
  t.add(p + "drift_sigma", &driftSigma, "m", "stationary std. deviation of the slow drift", 0.0,
        kBig);
  t.add(p + "drift_tau", &driftTau, "s", "correlation time of the drift", 1e-3, kBig);
}

void ImuParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "rate", &rate, "Hz", "readings per second", 1e-3, 1e4);
  t.add(p + "yaw_noise_sigma", &yawNoiseSigma, "rad", "white heading noise per reading", 0.0, kPi);
  t.add(p + "yaw_drift_rate", &yawDriftRate, "rad/s^0.5", "random-walk drift of the heading", 0.0,
        kPi);
  t.add(p + "yaw_rate_noise_sigma", &yawRateNoiseSigma, "rad/s",
        "white noise of the yaw rate per reading", 0.0, kPi);
  t.add(p + "yaw_rate_bias_rate", &yawRateBiasRate, "rad/s^1.5", "random-walk bias of the yaw rate",
        0.0, kPi);
  t.add(p + "yaw_offset_sigma", &yawOffsetSigma, "rad",
        "std. deviation of a constant heading offset per rover (calibration error)", 0.0, kPi);
}

void OdometryParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "linear_noise", &linearNoise, "", "wheel slip std. deviation, fraction of distance",
        0.0, 1.0);
  t.add(p + "angular_noise", &angularNoise, "", "turn std. deviation, fraction of the turn", 0.0,
        1.0);
}

void CubeLayoutParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "count", &count, "", "cubes placed (power-law always places 256)", 0,
        limits::kMaxCubes);
  t.add(p + "size", &size, "m", "side of a cube", 1e-3, 10.0);
  t.add(p + "placement_margin", &placementMargin, "m",
        "cube centres drawn at least this far inside the field's bounding box", 0.0, kBig);
  t.add(p + "cube_clearance", &cubeClearance, "m", "clearance radius of a cube when placing", 0.0,
        kBig);
  t.add(p + "rover_clearance", &roverClearance, "m", "clearance radius of a start pose", 0.0, kBig);
  t.add(p + "zone_clearance", &zoneClearance, "m", "clearance radius around the zone centre", 0.0,
        kBig);
  t.add(p + "wall_exclusion", &wallExclusion, "m", "no cube within this of a wall or rock", 0.0,
        kBig);
  t.add(p + "clusters", &clusters, "", "piles of the clustered layout", 1, 10000);
  t.add(p + "pile_pitch", &pilePitch, "m", "grid pitch inside a pile", 1e-3, 10.0);
}

void BusParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "latency", &latency, "s", "delivery delay of a message", 0.0, kBig);
  t.add(p + "loss_probability", &lossProbability, "", "probability a message is lost", 0.0, 1.0);
}

void MapParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "resolution", &resolution, "m", "side of a cell of the shared visited/obstacle map",
        0.01, 10.0);
  writer.describe(t, p);
}

void CoverageParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "resolution", &resolution, "m", "side of a cell of the camera coverage grid", 0.01,
        10.0);
}

void FieldFrameParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "rotation", &rotation, "deg", "the field's heading in the rovers' GPS/compass frame",
        -360.0, 360.0);
  t.add(p + "rotation_random", &rotationRandom,
        "draw the field's rotation per seed, uniform in [0, 360), instead of field.rotation");
  t.add(p + "rotation_known", &rotationKnown,
        "rovers are told the field's rotation (off: the behaviour's calibration estimates it)");
}

void WorldParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "world.tick", &tick, "s", "control and integration period", 1e-4, 10.0);
  t.add(p + "world.push_cubes", &pushCubes, "rover bodies push loose cubes out of the way");
  t.add(p + "world.trace_interval", &traceInterval, "s",
        "time between trace rows per rover (0: every tick)", 0.0, kBig);
  t.add(p + "world.start_delay", &startDelay, "s", "time before the wheels follow any command", 0.0,
        kBig);
  t.add(p + "world.obstacles_known", &obstaclesKnown,
        "strategies are told where the rocks are (off: only the walls and the zone)");
  body.describe(t, p + "body.");
  sonar.describe(t, p + "sonar.");
  camera.describe(t, p + "camera.");
  gripper.describe(t, p + "gripper.");
  gps.describe(t, p + "gps.");
  imu.describe(t, p + "imu.");
  odometry.describe(t, p + "odometry.");
  cubes.describe(t, p + "cubes.");
  bus.describe(t, p + "bus.");
  map.describe(t, p + "map.");
  coverage.describe(t, p + "coverage.");
  field.describe(t, p + "field.");
}

void WorldParams::validate() const {
  WorldParams copy = *this;  // describe() binds fields by pointer, so a copy keeps this const
  ParameterTable table;
  copy.describe(table);
  table.requireInRange();
  auto text = [](double v) {
    std::ostringstream os;
    os << v;
    return os.str();
  };
  if (sonar.minRange > sonar.maxRange)
    throw InputError("sonar.min_range: must not exceed sonar.max_range (" + text(sonar.minRange) +
                     " > " + text(sonar.maxRange) + ")");
  // The cone geometry needs a half-angle below 90 degrees (the table's bound is inclusive).
  if (!(sonar.halfCone < 0.5 * kPi))
    throw InputError("sonar.half_cone: must be below pi/2, got " + text(sonar.halfCone));
  if (camera.farRange < camera.nearRange)
    throw InputError("camera.far_range: must not be below camera.near_range, got " +
                     text(camera.farRange));
}

double fieldRotation(const FieldFrameParams& frame, std::uint64_t seed) {
  if (!frame.rotationRandom) return frame.rotation * kPi / 180.0;
  // The hazard stream of an index no rover has (rovers are 0 .. kMaxRovers - 1).
  constexpr std::uint64_t kFieldRotationStream = std::uint64_t{1} << 40;
  return Rng(seed, RngCategory::Hazards, kFieldRotationStream).uniform(0.0, 2.0 * kPi);
}

std::optional<double> toldFieldRotation(const FieldFrameParams& frame, std::uint64_t seed) {
  if (!frame.rotationKnown) return std::nullopt;
  return fieldRotation(frame, seed);
}

}  // namespace swarmplan
