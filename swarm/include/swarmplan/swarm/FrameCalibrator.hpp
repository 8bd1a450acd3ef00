#pragma once
// FrameCalibrator: the field's frame as this rover's sensors see it (docs/BEHAVIOUR.md,
// "Calibration"). On the real arena the GPS and the compass report in a frame turned by an
// unknown angle from the field's (its walls, the zone's edges); every strategy that lays routes
// on the field needs that angle. Two estimates are kept, in radians:
//   - the compass offset: the field's heading in this rover's compass frame (the field's
//     rotation plus this compass's own error). At the start the rover stands on its known start
//     pose (the rules place each rover on its slot, facing the centre) for `duration` seconds,
//     counted from its first step (the simulator starts at t = 0, a driver on ROS time at any
//     t), and averages compass minus start heading;
//   - the GPS rotation: the field's heading in the GPS frame, which all rovers share. Each
//     rover publishes its compass offset to the team; their circular mean is the estimate
//     (the compasses' own errors average out over the team).
// After the phase the compass offset follows the compass's drift through the nest tags the
// camera sees (observeZone): the zone's edges lie along the field's axes.
// Known rotation (the Gazebo world, or a rotation the rovers are told): both are that angle and
// there is no phase. Calibration off and the rotation not known: both are `assumedRotation`.
// Readings are turned into the field frame by toField(); with both estimates zero they are
// returned unchanged (bitwise). Allocation-free after the team is heard; not thread-safe.

#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "swarmplan/maps/Geometry.hpp"
#include "swarmplan/maps/RoverId.hpp"
#include "swarmplan/maps/SimTime.hpp"
#include "swarmplan/swarm/BehaviourParams.hpp"
#include "swarmplan/swarm/RoverIO.hpp"

namespace swarmplan {

class FrameCalibrator {
 public:
  /// `start`: the rover's known start pose, field frame. `knownRotation`: rad, when told.
  FrameCalibrator(const CalibrationParams& params, const Pose2& start,
                  std::optional<double> knownRotation);

  /// Starts the phase's clock at `now` unless it runs already (observe() and
  /// takeAnnouncement() start it too): the phase lasts from the first step.
  void begin(SimTime now);
  /// True while the start phase runs (and before it has begun): the rover stands still and
  /// only observe()s.
  [[nodiscard]] bool calibrating(SimTime now) const;
  /// Folds in the raw (sensor-frame) IMU heading while calibrating; ignored after.
  void observe(SimTime now, const ImuReading& imu);
  /// The compass offset to publish, once, when the averaging ends (nullopt before and after);
  /// `self` is this rover, whose offset then joins the team's.
  [[nodiscard]] std::optional<double> takeAnnouncement(SimTime now, RoverId self);
  /// A team mate's published compass offset (a rover is counted once; its latest wins).
  void hear(RoverId from, double compassOffset);
  /// After the start phase, when estimating: the nest tags of one camera frame (rover frame)
  /// seen from an estimated field heading `viewerYaw`. Neighbouring tags (pairs no further
  /// apart than 1.3 times the closest pair) lie along the zone's axes, which are the field's,
  /// so their directions say how wrong the heading is (modulo 90 degrees); `zone_gain` of it
  /// goes into the compass offset. Returns whether the frame was used.
  bool observeZone(double viewerYaw, std::span<const TagDetection> tags);
  /// Nest-tag frames folded in so far.
  [[nodiscard]] int zoneUpdates() const { return zoneUpdates_; }

  [[nodiscard]] double compassOffset() const { return compassOffset_; }
  [[nodiscard]] double gpsRotation() const { return gpsRotation_; }
  /// Rovers whose offsets make the GPS rotation (this one included once it has its own).
  [[nodiscard]] int teamHeard() const { return static_cast<int>(team_.size()); }
  /// Whether the estimates come from this rover's own calibration (not told, not assumed).
  [[nodiscard]] bool estimated() const { return estimating_; }

  [[nodiscard]] OdometryReading toField(const OdometryReading& r) const;
  [[nodiscard]] ImuReading toField(const ImuReading& r) const;
  [[nodiscard]] std::optional<GpsFix> toField(const std::optional<GpsFix>& r) const;

 private:
  struct Heard {
    RoverId from;
    double offset = 0.0;
  };
  void recomputeRotation();
  /// Seconds since the phase began (0 before).
  [[nodiscard]] double elapsed(SimTime now) const;

  CalibrationParams params_;
  Pose2 start_;
  bool estimating_ = false;
  bool announced_ = false;
  double sumCos_ = 0.0, sumSin_ = 0.0;  ///< of compass minus start heading
  int samples_ = 0;
  double phaseStart_ = std::numeric_limits<double>::quiet_NaN();  ///< s, the first step's time
  double lastImuStamp_ = -1e300;
  double compassOffset_ = 0.0;
  double gpsRotation_ = 0.0;
  int zoneUpdates_ = 0;
  std::vector<Heard> team_;
};

}  // namespace swarmplan
