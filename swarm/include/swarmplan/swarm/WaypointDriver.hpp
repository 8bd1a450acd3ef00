#pragma once
// WaypointDriver: drives to a point the way the competition rovers do. It turns in place until
// the heading error is under DriveParams::headingTolerance, then drives at the given speed with
// proportional steering (turnGain x error), and stops to turn in place again when the error
// exceeds reTurnThreshold. A target within the tolerance is reached (command zero). Commands are
// clamped to maxSpeed and maxTurnRate. Field frame, m, rad, m/s, rad/s. Allocation-free; not
// thread-safe.

#include "swarmplan/maps/Geometry.hpp"
#include "swarmplan/swarm/BehaviourParams.hpp"
#include "swarmplan/swarm/RoverIO.hpp"

namespace swarmplan {

struct WaypointDriveResult {
  VelocityCommand command;
  bool reached = false;
  double distance = 0.0;      ///< m to the target
  double headingError = 0.0;  ///< rad, bearing of the target minus the heading
};

class WaypointDriver {
 public:
  explicit WaypointDriver(const DriveParams& params);

  /// Forgets the phase: the next step starts by turning in place.
  void reset() { turning_ = true; }
  [[nodiscard]] bool turning() const { return turning_; }

  /// One control tick toward `target` at `speed`, reached within `tolerance`.
  WaypointDriveResult step(const Pose2& pose, const Vec2& target, double speed, double tolerance);
  /// As above, at cruiseSpeed and within waypointTolerance.
  WaypointDriveResult step(const Pose2& pose, const Vec2& target) {
    return step(pose, target, params_.cruiseSpeed, params_.waypointTolerance);
  }

 private:
  DriveParams params_;
  bool turning_ = true;
};

}  // namespace swarmplan
