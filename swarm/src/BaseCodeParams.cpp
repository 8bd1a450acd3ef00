#include "swarmplan/swarm/BaseCodeParams.hpp"

namespace swarmplan {

void BaseCodeParams::describe(ParameterTable& t, const std::string& p) {
  constexpr double kBig = 1e6;
  auto speed = [&](const char* name, double* v, const char* help) {
    t.add(p + name, v, "m/s", help, 0.0, 100.0);
  };
  auto seconds = [&](const char* name, double* v, const char* help) {
    t.add(p + name, v, "s", help, 0.0, kBig);
  };
  auto metres = [&](const char* name, double* v, const char* help) {
    t.add(p + name, v, "m", help, 0.0, kBig);
  };
  speed("cruise_speed", &cruiseSpeed, "waypoint driving speed");
  speed("max_speed", &maxSpeed, "top speed commanded");
  t.add(p + "max_turn_rate", &maxTurnRate, "rad/s", "top turn rate commanded", 0.0, 100.0);
  t.add(p + "turn_gain", &turnGain, "1/s", "turn rate per rad of heading error (waypoints)", 0.0,
        100.0);
  t.add(p + "precision_turn_gain", &precisionTurnGain, "1/s",
        "turn rate per rad of heading error (precision driving)", 0.0, 100.0);
  t.add(p + "heading_tolerance", &headingTolerance, "rad", "turn in place until under this", 0.0,
        kPi);
  t.add(p + "re_turn_threshold", &reTurnThreshold, "rad", "stop and turn again above this", 0.0,
        kPi);
  metres("waypoint_tolerance", &waypointTolerance, "waypoint reached within this");
  metres("first_leg", &firstLeg, "first waypoint, straight back from the start");
  metres("lock_distance", &lockDistance, "blockDistance at which a cube locks");
  metres("assumed_camera_height", &assumedCameraHeight, "subtracted from a tag's range");
  t.add(p + "camera_x", &cameraX, "m", "camera ahead of the centre", -10.0, 10.0);
  t.add(p + "camera_y", &cameraY, "m", "camera left of the axis", -10.0, 10.0);
  metres("camera_height", &cameraHeight, "camera above the ground");
  metres("tag_height", &tagHeight, "cube tag above the ground");
  t.add(p + "camera_offset_correction", &cameraOffsetCorrection, "m",
        "added to a cube tag's camera x", -1.0, 1.0);
  t.add(p + "approach_gain", &approachGain, "1/s", "approach speed per m of blockDistance", 0.0,
        100.0);
  speed("approach_min_speed", &approachMinSpeed, "slowest approach");
  speed("approach_max_speed", &approachMaxSpeed, "fastest approach");
  speed("lock_speed", &lockSpeed, "blind speed after the lock");
  seconds("grasp_time", &graspTime, "after the lock: stop and close the fingers");
  seconds("raise_time", &raiseTime, "after the lock: raise the wrist and reverse");
  speed("pickup_reverse_speed", &pickupReverseSpeed, "reversing in the pickup");
  seconds("lower_time", &lowerTime, "after the lock, not confirmed: open and reverse");
  seconds("reacquire_time", &reacquireTime, "after the lock: look for the target again");
  seconds("pickup_time_limit", &pickupTimeLimit, "after the lock: give up");
  metres("confirm_range", &confirmRange, "a tag this near the camera confirms a pickup");
  seconds("confirm_before", &confirmBefore, "... before this time after the lock");
  seconds("target_timeout", &targetTimeout, "unseen this long, a tag is lost");
  metres("nest_distance", &nestDistance, "nest estimate ahead of the start pose");
  metres("visual_distance", &visualDistance, "at the nest estimate within this: search for tags");
  seconds("spiral_period", &spiralPeriod, "per spiral waypoint");
  metres("spiral_initial", &spiralInitial, "first spiral radius");
  metres("spiral_increment", &spiralIncrement, "spiral radius growth per waypoint");
  t.add(p + "spiral_step", &spiralStep, "rad", "spiral angle per waypoint", 0.0, kPi);
  speed("centre_speed", &centreSpeed, "driving in with tags on both halves");
  t.add(p + "centring_turn", &centringTurn, "rad", "heading error with tags on one side", 0.0, kPi);
  speed("centring_back_speed", &centringBackSpeed, "backing while centring");
  t.add(p + "drop_camera_offset", &dropCameraOffset, "m", "tag x correction, left/right split",
        -1.0, 1.0);
  t.add(p + "enter_tag_count", &enterTagCount, "", "more nest tags than this in a frame: inside", 0,
        100000);
  seconds("drop_delay", &dropDelay, "without tags once inside before the drop");
  seconds("lost_nest_time", &lostNestTime, "without tags before driving to the estimate again");
  seconds("release_delay", &releaseDelay, "after the drop decision: open and reverse");
  speed("back_out_speed", &backOutSpeed, "reversing after the drop");
  seconds("back_out_time", &backOutTime, "reversing after the drop");
  metres("trigger_range", &triggerRange, "any sonar under this: avoid");
  t.add(p + "avoid_turn_rate", &avoidTurnRate, "rad/s", "turning in place to avoid", 0.0, 100.0);
  seconds("clear_time", &clearTime, "every trigger clear this long: escape");
  metres("escape_distance", &escapeDistance, "escape waypoint ahead");
  metres("drift_tolerance", &driftTolerance, "odometry and GPS nests differing by more...");
  metres("nest_shift", &nestShift, "... shift the odometry nest this far");
  t.add(p + "gps_average_count", &gpsAverageCount, "", "GPS fixes averaged for the map frame", 1,
        100000);
}

}  // namespace swarmplan
