#pragma once
// PoseEstimator: the rover's own pose in the field frame, as the competition rovers keep it.
// It starts from the known start pose, propagates with odometry deltas (body-frame increments,
// so an odometry frame that has drifted away does not matter), takes the heading from the IMU
// (weighted by LocalisationParams::imuWeight), and re-anchors the position on GPS: the offsets
// (GPS fix - estimate at the fix's stamp) of `gpsAverageCount` fixes are averaged, and when the
// mean offset is longer than `reanchorDistance` the whole estimate (and its history) is shifted
// by it. A short history (kHistory ticks, 6.4 s at 10 Hz) answers "where was I when this camera
// frame was captured". Units: m, rad, s. No heap allocation after construction. Not thread-safe.

#include <array>
#include <cstddef>
#include <optional>

#include "swarmplan/maps/Geometry.hpp"
#include "swarmplan/maps/SimTime.hpp"
#include "swarmplan/swarm/BehaviourParams.hpp"
#include "swarmplan/swarm/RoverIO.hpp"

namespace swarmplan {

class PoseEstimator {
 public:
  static constexpr std::size_t kHistory = 64;

  PoseEstimator(const LocalisationParams& params, const Pose2& start);

  /// Folds in this tick's readings; call once per tick with non-decreasing `now`.
  void update(SimTime now, const OdometryReading& odometry, const ImuReading& imu,
              const std::optional<GpsFix>& gps);

  [[nodiscard]] const Pose2& pose() const { return pose_; }
  /// The estimate at time `t`, interpolated in the history; clamped to its ends.
  [[nodiscard]] Pose2 poseAt(SimTime t) const;
  /// Number of re-anchors so far and the last shift applied (m).
  [[nodiscard]] int reanchorCount() const { return reanchors_; }
  [[nodiscard]] const Vec2& lastCorrection() const { return lastCorrection_; }

 private:
  struct Sample {
    double t = 0.0;
    Pose2 pose;
  };
  void record(double t);

  LocalisationParams params_;
  Pose2 pose_;
  bool haveOdometry_ = false;
  Pose2 lastOdometry_;
  double lastImuStamp_ = -1e300;
  double lastGpsStamp_ = -1e300;
  Vec2 offsetSum_{0.0, 0.0};
  int offsetCount_ = 0;
  int reanchors_ = 0;
  Vec2 lastCorrection_{0.0, 0.0};
  std::array<Sample, kHistory> history_{};
  std::size_t historySize_ = 0;
  std::size_t historyHead_ = 0;  ///< index of the newest sample
  bool increasing_ = true;       ///< every sample's time above the one before (lets poseAt jump)
};

}  // namespace swarmplan
