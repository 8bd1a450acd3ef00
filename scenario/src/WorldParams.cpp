#include "swarmplan/scenario/WorldParams.hpp"

#include <cmath>
#include <sstream>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/WorkLimits.hpp"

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
}

void SonarParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "side_angle", &sideAngle, "rad", "aim of the left/right sonars (+-)", 0.0, kPi);
  t.add(p + "half_cone", &halfCone, "rad", "half-angle of each sonar cone", 1e-4, kPi / 2);
  t.add(p + "min_range", &minRange, "m", "shortest range reported", 0.0, kBig);
  t.add(p + "max_range", &maxRange, "m", "longest range reported", 1e-3, kBig);
  t.add(p + "noise_sigma", &noiseSigma, "m", "Gaussian range noise", 0.0, kBig);
  t.add(p + "rate", &rate, "Hz", "readings per second", 1e-3, 1e4);
  t.add(p + "mount_offset", &mountOffset, "m", "sonars ahead of the centre", 0.0, 10.0);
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
}

void GripperParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "close_time", &closeTime, "s", "time for the fingers to close", 0.0, kBig);
  t.add(p + "lift_time", &liftTime, "s", "time after closing for the wrist to lift", 0.0, kBig);
  t.add(p + "open_time", &openTime, "s", "time to release a cube", 0.0, kBig);
  t.add(p + "success_probability", &successProbability, "",
        "probability that a grab on a cube in the grasp area succeeds", 0.0, 1.0);
}

void GpsParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "rate", &rate, "Hz", "fixes per second", 1e-3, 1e4);
  t.add(p + "noise_sigma", &noiseSigma, "m", "white noise per fix and axis", 0.0, kBig);
  t.add(p + "drift_sigma", &driftSigma, "m", "stationary std. deviation of the slow drift", 0.0,
        kBig);
  t.add(p + "drift_tau", &driftTau, "s", "correlation time of the drift", 1e-3, kBig);
}

void ImuParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "rate", &rate, "Hz", "readings per second", 1e-3, 1e4);
  t.add(p + "yaw_noise_sigma", &yawNoiseSigma, "rad", "white heading noise per reading", 0.0, kPi);
  t.add(p + "yaw_drift_rate", &yawDriftRate, "rad/s^0.5", "random-walk drift of the heading", 0.0,
        kPi);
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

void WorldParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "world.tick", &tick, "s", "control and integration period", 1e-4, 10.0);
  t.add(p + "world.push_cubes", &pushCubes, "rover bodies push loose cubes out of the way");
  t.add(p + "world.trace_interval", &traceInterval, "s",
        "time between trace rows per rover (0: every tick)", 0.0, kBig);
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

}  // namespace swarmplan
