#include "swarmplan/swarm/BehaviourParams.hpp"

namespace swarmplan {

void DriveParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "cruise_speed", &cruiseSpeed, "m/s", "speed when driving to a waypoint", 0.01, 5.0);
  t.add(p + "max_speed", &maxSpeed, "m/s", "ceiling of any forward or backward command", 0.01, 5.0);
  t.add(p + "max_turn_rate", &maxTurnRate, "rad/s", "ceiling of any turn-rate command", 0.01, 20.0);
  t.add(p + "turn_gain", &turnGain, "1/s", "turn rate commanded per rad of heading error", 0.01,
        50.0);
  t.add(p + "heading_tolerance", &headingTolerance, "rad",
        "turn in place until the heading error is under this", 1e-4, kPi);
  t.add(p + "re_turn_threshold", &reTurnThreshold, "rad",
        "while driving, stop and turn again when the heading error exceeds this", 1e-3, kPi);
  t.add(p + "waypoint_tolerance", &waypointTolerance, "m", "a waypoint within this is reached",
        1e-3, 10.0);
  t.add(p + "idle_retry_period", &idleRetryPeriod, "s",
        "how often a strategy that reported it had finished is asked again", 0.01, 3600.0);
}

void PickupParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "approach_speed", &approachSpeed, "m/s", "speed when driving at a seen cube", 0.01,
        5.0);
  t.add(p + "creep_distance", &creepDistance, "m",
        "closer than this to the gripper point: creep in blind", 0.0, 2.0);
  t.add(p + "creep_speed", &creepSpeed, "m/s", "speed of the final creep", 0.01, 5.0);
  t.add(p + "back_off_speed", &backOffSpeed, "m/s", "reverse speed after a grab", 0.0, 5.0);
  t.add(p + "back_off_time", &backOffTime, "s", "reverse time after a grab", 0.0, 60.0);
  t.add(p + "give_up_time", &giveUpTime, "s",
        "a grab (with its retries) not done by then is "
        "abandoned",
        0.1, 120.0);
  t.add(p + "max_retries", &maxRetries, "", "failed grabs retried before giving up on a cube", 0,
        100);
  t.add(p + "lost_timeout", &lostTimeout, "s",
        "time without a sighting before an approach is given up", 0.1, 60.0);
  t.add(p + "gripper_offset", &gripperOffset, "m",
        "distance ahead of the rover centre where the fingers hold a cube", 0.0, 2.0);
  t.add(p + "release_timeout", &releaseTimeout, "s",
        "longest wait for the fingers to open before carrying on", 0.0, 60.0);
}

void DropoffParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "zone_reached_distance", &zoneReachedDistance, "m",
        "within this of the estimated home without seeing the zone: start the spiral", 0.01, 10.0);
  t.add(p + "spiral_step_angle", &spiralStepAngle, "rad",
        "angle between home-search spiral "
        "waypoints",
        0.01, kPi);
  t.add(p + "spiral_growth", &spiralGrowth, "m", "radius added per spiral step", 1e-3, 10.0);
  t.add(p + "drive_in_distance", &driveInDistance, "m",
        "distance driven past the zone edge before opening the gripper", 0.0, 5.0);
  t.add(p + "back_out_speed", &backOutSpeed, "m/s", "reverse speed after a drop-off", 0.0, 5.0);
  t.add(p + "back_out_time", &backOutTime, "s", "reverse time after a drop-off", 0.0, 60.0);
  t.add(p + "zone_side", &zoneSide, "m", "side of the square collection zone", 0.05, 100.0);
  t.add(p + "reaim_max_angle", &reaimMaxAngle, "rad",
        "driving in, a later zone sighting re-aims only when it turns the aim by less than this",
        0.0, kPi);
  t.add(p + "drive_in_timeout", &driveInTimeout, "s",
        "driving in for longer than this (rovers blocking each other), release the cube there", 0.1,
        600.0);
}

void AvoidanceParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "trigger_range", &triggerRange, "m", "any sonar under this starts avoidance", 0.0,
        10.0);
  t.add(p + "turn_rate", &turnRate, "rad/s", "turn rate in place while avoiding", 0.01, 20.0);
  t.add(p + "clear_time", &clearTime, "s", "the sonars must stay clear this long", 0.0, 60.0);
  t.add(p + "escape_distance", &escapeDistance, "m", "waypoint set this far ahead once clear", 0.0,
        10.0);
  t.add(p + "crowd_turn_time", &crowdTurnTime, "s",
        "turning this long without the sonars clearing (other rovers all round), escape toward "
        "the widest sonar anyway",
        0.0, 3600.0);
  t.add(p + "crowd_range", &crowdRange, "m",
        "a crowd escape needs this much room on its widest sonar and stops short of anything "
        "nearer",
        0.0, 10.0);
  t.add(p + "cube_ignore_range", &cubeIgnoreRange, "m",
        "approaching or carrying a cube: the centre sonar under this is ignored", 0.0, 10.0);
  t.add(p + "sonar_side_angle", &sonarSideAngle, "rad",
        "aim of the left and right sonars, used to place reported obstacles", 0.0, kPi / 2);
  t.add(p + "avoid_zone", &avoidZone,
        "searching or resuming, turn away from the collection zone seen by the camera");
  t.add(p + "peer_radius", &peerRadius, "m",
        "a sonar hit this close to a rover's broadcast position is not reported as an obstacle",
        0.0, 10.0);
  t.add(p + "peer_pose_max_age", &peerPoseMaxAge, "s",
        "a rover's broadcast position is trusted this long", 0.0, 600.0);
}

void LocalisationParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "reanchor_distance", &reanchorDistance, "m",
        "re-anchor the position when odometry and averaged GPS disagree by more", 0.0, 100.0);
  t.add(p + "gps_average_count", &gpsAverageCount, "", "GPS fixes averaged per comparison", 1,
        10000);
  t.add(p + "pose_broadcast_period", &poseBroadcastPeriod, "s", "period of PoseMessage", 0.01,
        3600.0);
  t.add(p + "imu_weight", &imuWeight, "",
        "share of the IMU heading in each heading update (0: "
        "odometry only)",
        0.0, 1.0);
  t.add(p + "home_update_gain", &homeUpdateGain, "",
        "share of one zone sighting in the home estimate", 0.0, 1.0);
  t.add(p + "zone_tag_tolerance", &zoneTagTolerance, "m",
        "zone tags this close in x (or y) are taken to lie on one edge", 1e-3, 1.0);
}

void PathParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "enabled", &enabled,
        "plan paths around known rocks and mapped obstacles (off: straight lines and sonar only)");
  t.add(p + "planner", &planner, "path planner: RRTConnect, PRMstar, RRTstar, ... (docs/PATHS.md)");
  t.add(p + "clearance", &clearance, "m", "kept from known obstacles: the rover's footprint radius",
        0.0, 10.0);
  t.add(p + "margin", &margin, "m", "added to the clearance for the error of the pose estimate",
        0.0, 10.0);
  t.add(p + "work_budget", &workBudget, "",
        "validity checks, motion checks and termination polls per plan", 1, 10000000);
  t.add(p + "retry_period", &retryPeriod, "s",
        "time before planning again for a target whose plan failed", 0.0, 3600.0);
  t.add(p + "retarget_distance", &retargetDistance, "m",
        "a target may move this far before its path is planned again", 0.0, 100.0);
  t.add(p + "work_rate", &workRate, "1/s",
        "planning work a rover may spend per second (a bucket of two plans' budgets refilled at "
        "this rate)",
        1.0, 1e9);
}

void CalibrationParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "enabled", &enabled,
        "estimate the field's rotation at the start when the rovers are not told it (off: take "
        "calibration.assumed_rotation)");
  t.add(p + "duration", &duration, "s", "time on the start pose averaging the compass", 0.0,
        3600.0);
  t.add(p + "team_wait", &teamWait, "s",
        "time after that for the team's estimates before driving off", 0.0, 3600.0);
  t.add(p + "assumed_rotation", &assumedRotation, "rad",
        "the field's rotation taken when it is not told and not calibrated", -2.0 * kPi, 2.0 * kPi);
  t.add(p + "zone_gain", &zoneGain, "",
        "share of one frame's nest-tag measurement of the heading error folded into the compass "
        "offset after the start phase (0: never)",
        0.0, 1.0);
  t.add(p + "zone_max_error", &zoneMaxError, "rad",
        "nest-tag measurements further than this from the estimate are not used", 0.0, kPi / 4);
}

void BehaviourParams::describe(ParameterTable& t, const std::string& p) {
  drive.describe(t, p + "drive.");
  pickup.describe(t, p + "pickup.");
  dropoff.describe(t, p + "dropoff.");
  avoidance.describe(t, p + "avoidance.");
  localisation.describe(t, p + "localisation.");
  path.describe(t, p + "path.");
  calibration.describe(t, p + "calibration.");
}

}  // namespace swarmplan
