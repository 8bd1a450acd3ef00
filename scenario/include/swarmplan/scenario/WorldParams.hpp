#pragma once
// Every number of the simulated competition world, with the spec's values as defaults
// (../shared/spec/SWARMATHON.md). Units: m, s, rad, Hz. Named sets of values (the `ideal` and
// `swarmathon` noise, ...) are world profiles (WorldProfiles.hpp).

#include <string>

#include "swarmplan/maps/Geometry.hpp"
#include "swarmplan/maps/Parameters.hpp"
#include "swarmplan/swarm/MapWriter.hpp"

namespace swarmplan {

struct RoverBodyParams {
  double length = 0.26;        ///< m
  double width = 0.34;         ///< m, wheels included
  double wheelbase = 0.278;    ///< m, track width of the skid-steer
  double contactRadius = 0.2;  ///< m, the disc used for contacts
  double maxSpeed = 0.46;      ///< m/s
  double maxTurnRate = 3.3;    ///< rad/s
  double gripperReach = 0.2;   ///< m ahead of the centre: where a held cube sits
  double graspRadius = 0.08;   ///< m around the gripper point in which a cube can be grabbed
  /// s, first-order lag of the turn rate behind its command (0: instant)
  double turnTimeConstant = 0.0;
  /// Probability that a contact with a pile (pileMinCubes or more cubes under the body at once,
  /// after fewer) lifts the rover onto it: stuck (no forward motion, no turn) until it reverses.
  double pileStuckProbability = 0.0;
  int pileMinCubes = 2;  ///< cubes under the body that make a pile
  /// s stuck on a pile after which the rover is moved relocateDistance back and freed (the
  /// rules' intervention on the physical rovers; 0: never)
  double relocateAfter = 0.0;
  double relocateDistance = 1.0;  ///< m

  void describe(ParameterTable& t, const std::string& prefix);
};

struct SonarParams {
  double sideAngle = 25.0 * kPi / 180.0;  ///< rad, left/right sonar aim (+-)
  double halfCone = 27.0 * kPi / 180.0;   ///< rad, half-angle of each cone
  double minRange = 0.01;                 ///< m
  double maxRange = 3.0;                  ///< m
  double noiseSigma = 0.005;              ///< m
  double rate = 5.0;                      ///< Hz
  double mountOffset = 0.13;              ///< m ahead of the centre
  /// Rays per sonar: 0 = the cone model; n > 0 = n rays spread evenly over +-raySpread around
  /// each sonar's aim, the range being the nearest hit of any ray (Gazebo's ray sensor).
  int rays = 0;
  double raySpread = 0.478;  ///< rad, outermost ray from the aim (rays > 1)
  double sideOffset = 0.0;   ///< m, left/right sonars this far to each side of the axis

  void describe(ParameterTable& t, const std::string& prefix);
};

struct CameraParams {
  double horizontalFov = 58.0 * kPi / 180.0;  ///< rad
  double nearRange = 0.11;                    ///< m ahead of the centre: nearest ground seen
  double farRange = 0.74;                     ///< m: farthest ground seen
  double latency = 0.6;                       ///< s from capture to delivery
  double rate = 10.0;                         ///< Hz, frames captured
  double zoneTagSpacing = 0.25;               ///< m between the zone's edge tags
  /// 0: one tag every zoneTagSpacing on the zone's edge, from each corner; n > 0: n rows of
  /// tags on a zoneTagSpacing grid just inside the edge (the competition's nest mat)
  int zoneTagRows = 0;
  /// The pinhole model (pinhole = true): a tag is seen only when all four corners project
  /// into the image and every edge is at least minTagPixels long; near/far_range are unused
  /// and the footprint follows from the geometry (sim/src/PinholeCamera.hpp).
  bool pinhole = false;
  double mountX = 0.145;              ///< m, camera ahead of the rover centre
  double mountY = -0.016;             ///< m, camera left of the axis
  double height = 0.176;              ///< m, camera above the ground
  double pitch = 36.0 * kPi / 180.0;  ///< rad, pitched down
  int imageWidth = 320;               ///< px
  int imageHeight = 240;              ///< px
  double minTagPixels = 6.0;          ///< px, shortest tag edge the detector finds
  double cubeTagSize = 0.038;         ///< m, side of the tag on a cube's face
  double zoneTagSize = 0.038;         ///< m, side of a nest tag (flat on the ground)
  /// Probability that a tag in view is detected in a frame (both camera models)
  double detectionProbability = 1.0;
  /// 1/s, hazard of a camera blackout starting (no frames delivered during it: a crashed or
  /// unplugged camera node)
  double blackoutRate = 0.0;
  double blackoutDuration = 10.0;  ///< s, length of a blackout
  /// Width of the ground footprint at mid-range: the default lawnmower swath.
  [[nodiscard]] double footprintWidth() const;

  void describe(ParameterTable& t, const std::string& prefix);
};

struct GripperParams {
  double closeTime = 1.5;            ///< s for the fingers to close
  double liftTime = 0.5;             ///< s after closing for the wrist to lift (2 s in all)
  double openTime = 0.3;             ///< s to release
  double successProbability = 0.85;  ///< of a grab on a cube inside the grasp area
  /// 1/s, hazard of a held cube slipping out (dropped at the gripper point; state Empty)
  double slipHazard = 0.0;

  void describe(ParameterTable& t, const std::string& prefix);
};

struct GpsParams {
  double rate = 5.0;             ///< Hz
  double noiseSigma = 0.45;      ///< m, white noise per fix and axis (x, and y unless noiseSigmaY)
  double noiseSigmaY = -1.0;     ///< m, white noise of y when >= 0 (else noiseSigma)
  double outageRate = 0.0;       ///< 1/s, hazard of an outage starting (no fixes during it)
  double outageDuration = 30.0;  ///< s
  double driftSigma = 0.3;       ///< m, stationary std. deviation of the slow drift per axis
  double driftTau = 60.0;        ///< s, correlation time of the drift

  void describe(ParameterTable& t, const std::string& prefix);
};

struct ImuParams {
  double rate = 10.0;              ///< Hz
  double yawNoiseSigma = 0.01;     ///< rad, white noise per reading
  double yawDriftRate = 0.0002;    ///< rad/s^(1/2), random-walk drift of the heading
  double yawRateNoiseSigma = 0.0;  ///< rad/s, white noise of the yaw rate per reading
  double yawRateBiasRate = 0.0;    ///< rad/s^(3/2), random-walk bias of the yaw rate
  /// rad, std. deviation of a constant heading offset drawn per rover at the start (a
  /// magnetometer's calibration error)
  double yawOffsetSigma = 0.0;

  void describe(ParameterTable& t, const std::string& prefix);
};

struct OdometryParams {
  double linearNoise = 0.02;   ///< fraction of distance, per-tick wheel slip std. deviation
  double angularNoise = 0.02;  ///< fraction of turn, per-tick std. deviation

  void describe(ParameterTable& t, const std::string& prefix);
};

struct CubeLayoutParams {
  int count = 256;               ///< cubes (power-law always places 256)
  double size = 0.05;            ///< m, side of a cube
  double placementMargin = 0.6;  ///< m, cube centres in [-(L/2 - margin), L/2 - margin]
  double cubeClearance = 0.1;    ///< m, clearance radius of a cube when placing
  double roverClearance = 0.4;   ///< m, clearance radius of a start pose
  double zoneClearance = 0.5;    ///< m, clearance radius around the zone
  double wallExclusion = 0.5;    ///< m, no cube within this of a wall (or rock)
  int clusters = 4;              ///< clustered layout: number of piles
  double pilePitch = 0.1;        ///< m, grid pitch inside a pile

  void describe(ParameterTable& t, const std::string& prefix);
};

struct BusParams {
  double latency = 0.0;  ///< s
  double lossProbability = 0.0;

  void describe(ParameterTable& t, const std::string& prefix);
};

/// The field's frame as the rovers' GPS and compass see it. In Gazebo the two frames are one;
/// on the real arena the walls' heading in the compass frame is unknown, and the behaviour
/// estimates it (docs/BEHAVIOUR.md, calibration).
struct FieldFrameParams {
  double rotation = 0.0;        ///< deg, the field's heading in the rovers' GPS/compass frame
  bool rotationRandom = false;  ///< draw the rotation per seed, uniform in [0, 360), instead
  bool rotationKnown = true;    ///< rovers are told the rotation (else they estimate it)

  void describe(ParameterTable& t, const std::string& prefix);
};

/// The swarm's shared visited/obstacle map (maps/SharedMap.hpp, docs/MAPS.md).
struct MapParams {
  double resolution = 0.1;  ///< m, side of a map cell
  MapWriterParams writer;   ///< what the map records of what it hears (swarm/MapWriter.hpp)

  void describe(ParameterTable& t, const std::string& prefix);
};

/// The grid that counts what the cameras saw (maps/CoverageGrid.hpp, docs/MAPS.md).
struct CoverageParams {
  double resolution = 0.1;  ///< m, side of a coverage cell

  void describe(ParameterTable& t, const std::string& prefix);
};

struct WorldParams {
  double tick = 0.1;           ///< s, control and integration period (10 Hz)
  bool pushCubes = true;       ///< rover bodies push loose cubes out of the way
  double traceInterval = 1.0;  ///< s between trace rows per rover (0: every tick)
  double startDelay = 0.0;     ///< s before the wheels follow any command
  /// Whether strategies are told the field's holes (rocks); off, as in the competition, they
  /// know only the walls and the zone and meet rocks through their sonars.
  bool obstaclesKnown = false;
  RoverBodyParams body;
  SonarParams sonar;
  CameraParams camera;
  GripperParams gripper;
  GpsParams gps;
  ImuParams imu;
  OdometryParams odometry;
  CubeLayoutParams cubes;
  BusParams bus;
  MapParams map;
  CoverageParams coverage;
  FieldFrameParams field;

  void describe(ParameterTable& t, const std::string& prefix = "");
  /// Throws InputError naming the first parameter outside its range in the ParameterTable
  /// (describe()), or the first of two that contradict each other (sonar.min_range above
  /// sonar.max_range, camera.far_range below camera.near_range). The World calls it; the
  /// ranges live only in describe().
  void validate() const;
};

}  // namespace swarmplan
