#include "swarmplan/swarm/WaypointDriver.hpp"

#include <algorithm>
#include <cmath>

namespace swarmplan {

WaypointDriver::WaypointDriver(const DriveParams& params) : params_(params) {}

WaypointDriveResult WaypointDriver::step(const Pose2& pose, const Vec2& target, double speed,
                                         double tolerance) {
  WaypointDriveResult r;
  const Vec2 d = target - pose.position;
  r.distance = d.norm();
  if (r.distance <= tolerance) {
    r.reached = true;
    turning_ = true;
    return r;
  }
  r.headingError = wrapAngle(std::atan2(d.y(), d.x()) - pose.yaw);
  const double absError = std::abs(r.headingError);
  if (turning_ && absError < params_.headingTolerance) turning_ = false;
  if (!turning_ && absError > params_.reTurnThreshold) turning_ = true;
  const double turn =
      std::clamp(params_.turnGain * r.headingError, -params_.maxTurnRate, params_.maxTurnRate);
  r.command.angular = turn;
  if (!turning_) r.command.linear = std::clamp(speed, -params_.maxSpeed, params_.maxSpeed);
  return r;
}

}  // namespace swarmplan
