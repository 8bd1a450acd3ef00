#pragma once
// Parameters of the behaviour state machine, with the competition rovers' values as defaults
// (../shared/spec/SWARMATHON.md). Units: m, s, rad, m/s, rad/s.

#include <string>

#include "swarmplan/maps/Geometry.hpp"
#include "swarmplan/maps/Parameters.hpp"

namespace swarmplan {

struct DriveParams {
  double cruiseSpeed = 0.35;         ///< m/s, waypoint driving
  double maxSpeed = 0.46;            ///< m/s
  double maxTurnRate = 3.3;          ///< rad/s
  double turnGain = 2.0;             ///< 1/s, turn rate per rad of heading error
  double headingTolerance = 0.05;    ///< rad, turn in place until the error is under this
  double reTurnThreshold = kPi / 2;  ///< rad, stop and turn again when the error exceeds this
  double waypointTolerance = 0.15;   ///< m
  double idleRetryPeriod = 1.0;      ///< s, re-ask a strategy that said it had finished

  void describe(ParameterTable& t, const std::string& prefix);
};

struct PickupParams {
  double approachSpeed = 0.15;  ///< m/s, driving at a seen cube
  double creepDistance = 0.15;  ///< m, closer than this: creep in
  double creepSpeed = 0.18;     ///< m/s
  double backOffSpeed = 0.2;    ///< m/s, backing off after the wrist lifts
  double backOffTime = 0.5;     ///< s after the wrist lifts (the lift itself is at 2 s)
  double giveUpTime = 4.8;      ///< s, a grab not done by then is abandoned
  int maxRetries = 2;           ///< failed grabs retried before giving up on a cube
  double lostTimeout = 1.5;     ///< s without seeing the cube before giving up the approach
  double gripperOffset = 0.2;   ///< m ahead of the rover centre: where the fingers hold a cube
  double releaseTimeout = 1.0;  ///< s to wait for the fingers to open before carrying on

  void describe(ParameterTable& t, const std::string& prefix);
};

struct DropoffParams {
  double zoneReachedDistance = 0.2;  ///< m, "at home" when within this of the estimated home
  double spiralStepAngle = kPi / 4;  ///< rad, home-search spiral step
  double spiralGrowth = 0.0625;      ///< m per step
  double driveInDistance = 0.3;      ///< m, driven past the zone edge before opening
  double backOutSpeed = 0.3;         ///< m/s
  double backOutTime = 5.0;          ///< s (the reference: about 5 s)
  double zoneSide = 1.0;             ///< m, side of the square collection zone
  /// rad, driving in, a later sighting re-aims only if it turns the aim by less than this
  double reaimMaxAngle = kPi / 4;
  /// s, driving in for longer than this (two rovers in the zone can block each other for
  /// good), the rover opens the gripper where it is
  double driveInTimeout = 20.0;

  void describe(ParameterTable& t, const std::string& prefix);
};

struct AvoidanceParams {
  /// m, any sonar under this starts avoidance (0.8 m made crowds of 40 rovers spend 60 % of a
  /// round avoiding each other; 0.5 m leaves 0.37 m between bodies at the centre sonar)
  double triggerRange = 0.5;
  double turnRate = 1.0;        ///< rad/s, turning in place
  double clearTime = 0.5;       ///< s the sonars must stay clear
  double escapeDistance = 0.5;  ///< m, waypoint set ahead once clear
  /// s turning without the sonars clearing (a crowd: other rovers all round) before the rover
  /// escapes toward its widest sonar anyway, as long as that one reads at least crowdRange
  double crowdTurnTime = 3.0;
  /// m, a crowd escape needs this much room ahead, and stops short of anything nearer
  double crowdRange = 0.45;
  /// m, approaching or carrying a cube, ignore the centre sonar under this
  double cubeIgnoreRange = 0.3;
  double sonarSideAngle = 25.0 * kPi / 180.0;  ///< rad, aim of the left/right sonars (+-)
  /// Searching or resuming (no cube held), the collection zone in view is avoided like an
  /// obstacle, as the reference base code does, so that delivered cubes are not pushed out.
  bool avoidZone = true;
  /// m, a sonar hit this close to a rover's broadcast position is that rover, not an obstacle
  /// (only for strategies that listen to the swarm)
  double peerRadius = 0.5;
  double peerPoseMaxAge = 3.0;  ///< s, a peer's broadcast position is trusted this long

  void describe(ParameterTable& t, const std::string& prefix);
};

struct LocalisationParams {
  double reanchorDistance = 0.5;     ///< m, re-anchor odometry when it disagrees with GPS by more
  int gpsAverageCount = 10;          ///< fixes averaged before a re-anchor
  double poseBroadcastPeriod = 1.0;  ///< s, PoseMessage period
  double imuWeight = 1.0;            ///< 0..1, share of the IMU heading in each heading update
  double homeUpdateGain = 0.5;       ///< 0..1, share of a zone sighting in the home estimate
  double zoneTagTolerance = 0.1;     ///< m, zone tags this close in x (or y) lie on one edge

  void describe(ParameterTable& t, const std::string& prefix);
};

/// Paths around known obstacles (docs/PATHS.md, docs/BEHAVIOUR.md "Path following"): the rocks
/// of BehaviourEnvironment::knownField and the obstacle points of BehaviourEnvironment::map.
struct PathParams {
  /// Plan around known obstacles (off: straight lines and sonar avoidance only)
  bool enabled = true;
  std::string planner = "RRTConnect";  ///< one of PathPlanner::plannerNames()
  /// m, the rover's footprint radius: half the diagonal of its 0.26 m x 0.34 m body
  double clearance = 0.214;
  /// m added to the clearance for the error of the pose estimate: the estimate stays within
  /// about localisation.reanchor_distance (0.5 m) of the averaged GPS
  double margin = 0.5;
  int workBudget = 20000;         ///< validity checks + motion checks + polls per plan
  double retryPeriod = 5.0;       ///< s before planning again for a target that failed
  double retargetDistance = 0.3;  ///< m a target may move before its path is planned again
  /// Planning work a rover may spend per second (work units as work_budget): a bucket that
  /// holds two plans' budgets refills at this rate, and a plan starts only when it holds one
  double workRate = 4000.0;

  void describe(ParameterTable& t, const std::string& prefix);
};

/// The start-up calibration of the field's frame (FrameCalibrator, docs/BEHAVIOUR.md
/// "Calibration"): used when the rovers are not told the field's rotation (field.rotation_known).
struct CalibrationParams {
  bool enabled = true;           ///< estimate the rotation (off: take assumedRotation)
  double duration = 10.0;        ///< s standing on the start pose, averaging the compass
  double teamWait = 1.0;         ///< s after that for the team's estimates before driving off
  double assumedRotation = 0.0;  ///< rad, the rotation taken when not told and not calibrating
  /// Share of one camera frame's nest-tag measurement of the heading error folded into the
  /// compass offset after the start phase (tracks the compass's drift; 0: never)
  double zoneGain = 0.05;
  /// rad, a nest-tag measurement further from the current estimate than this is not used (the
  /// tags' axes repeat every 90 degrees)
  double zoneMaxError = 15.0 * kPi / 180.0;

  void describe(ParameterTable& t, const std::string& prefix);
};

struct BehaviourParams {
  DriveParams drive;
  PickupParams pickup;
  DropoffParams dropoff;
  AvoidanceParams avoidance;
  LocalisationParams localisation;
  PathParams path;
  CalibrationParams calibration;

  void describe(ParameterTable& t, const std::string& prefix = "");
};

}  // namespace swarmplan
