#pragma once
// Parameters of BaseCodeController (`--behaviour base-code`): the competition's base code
// (BCLab-UNM SwarmBaseCode-ROS, src/behaviours, master 013bc3d) with its constants as defaults
// (../shared/spec/COMPETITION_SIM.md). Units: m, s, rad, m/s, rad/s. Names: `basecode.*`.

#include <string>

#include "swarmplan/maps/Geometry.hpp"
#include "swarmplan/maps/Parameters.hpp"

namespace swarmplan {

struct BaseCodeParams {
  // DriveController (waypoints: turn in place, then drive while steering).
  double cruiseSpeed = 0.35;         ///< m/s
  double maxSpeed = 0.46;            ///< m/s
  double maxTurnRate = 3.3;          ///< rad/s
  double turnGain = 1.1;             ///< 1/s, omega per rad of heading error (the fast PID)
  double precisionTurnGain = 1.1;    ///< 1/s, the same for precision driving
  double headingTolerance = 0.05;    ///< rad
  double reTurnThreshold = kPi / 2;  ///< rad
  double waypointTolerance = 0.15;   ///< m
  // SearchController.
  double firstLeg = 0.5;  ///< m, the first waypoint: straight back from the start
  // PickUpController.
  double lockDistance = 0.15;          ///< m, `blockDistance` at which the target locks
  double assumedCameraHeight = 0.195;  ///< m, subtracted from the tag range (the code's constant)
  double cameraX = 0.145;              ///< m, camera ahead of the centre (to range a tag)
  double cameraY = -0.016;             ///< m, camera left of the axis
  double cameraHeight = 0.176;         ///< m
  double tagHeight = 0.05;             ///< m, a cube tag above the ground
  double cameraOffsetCorrection = 0.023;  ///< m, added to a tag's x in the camera frame
  double approachGain = 0.2;              ///< 1/s, approach speed per m of blockDistance
  double approachMinSpeed = 0.1;          ///< m/s
  double approachMaxSpeed = 0.2;          ///< m/s
  double lockSpeed = 0.18;                ///< m/s, blind after the lock
  double graspTime = 1.5;                 ///< s after the lock: stop and close the fingers
  double raiseTime = 2.0;                 ///< s: raise the wrist and reverse
  double pickupReverseSpeed = 0.15;       ///< m/s
  double lowerTime = 4.0;                 ///< s: not confirmed, open and reverse
  double reacquireTime = 4.2;             ///< s: look for the target again
  double pickupTimeLimit = 4.8;           ///< s: give up
  double confirmRange = 0.14;             ///< m, a tag this near the camera confirms the pickup
  double confirmBefore = 3.9;             ///< s, ... before this time after the lock
  double targetTimeout = 0.61;            ///< s unseen before a tag counts as lost
  // DropOffController.
  double nestDistance = 1.3;        ///< m, the nest estimate ahead of the start pose
  double visualDistance = 0.2;      ///< m, at the estimate: search for tags
  double spiralPeriod = 2.0;        ///< s per spiral waypoint
  double spiralInitial = 0.05;      ///< m
  double spiralIncrement = 0.0625;  ///< m per waypoint (0.5 / 8)
  double spiralStep = kPi / 4;      ///< rad per waypoint
  double centreSpeed = 0.15;        ///< m/s, tags on both halves of the image
  double centringTurn = 0.15;       ///< rad, heading error commanded with tags on one side
  double centringBackSpeed = 0.1;   ///< m/s, backing while centring
  double dropCameraOffset = 0.020;  ///< m, tag x correction when splitting left/right
  int enterTagCount = 8;            ///< more nest tags than this in one frame: inside
  double dropDelay = 0.5;           ///< s without tags (once inside) before the drop
  double lostNestTime = 4.0;        ///< s without tags before driving to the estimate again
  double releaseDelay = 0.1;        ///< s after the drop decision: open and reverse
  double backOutSpeed = 0.3;        ///< m/s
  double backOutTime = 5.0;         ///< s
  // ObstacleController.
  double triggerRange = 0.8;    ///< m
  double avoidTurnRate = 1.0;   ///< rad/s, turning in place
  double clearTime = 0.5;       ///< s every trigger must be clear
  double escapeDistance = 0.5;  ///< m, the waypoint ahead once clear
  // Localisation (ROSAdapter): the nest estimate follows the GPS.
  double driftTolerance = 0.5;  ///< m, odometry and GPS nests differing by more...
  double nestShift = 1.0;       ///< m, ... move the odometry nest this far toward GPS's
  int gpsAverageCount = 10;     ///< GPS fixes averaged for the map frame (the EKF, U)

  void describe(ParameterTable& t, const std::string& prefix);
};

}  // namespace swarmplan
