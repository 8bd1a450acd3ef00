#include "swarmplan/swarm/PoseEstimator.hpp"

#include <cmath>

#include "swarmplan/maps/SinCos.hpp"

namespace swarmplan {

namespace {
Vec2 rotate(const Vec2& v, double yaw) {
  const auto [s, c] = sinCos(yaw);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}
}  // namespace

PoseEstimator::PoseEstimator(const LocalisationParams& params, const Pose2& start)
    : params_(params), pose_(start) {
  record(0.0);
}

void PoseEstimator::record(double t) {
  if (historySize_ > 0 && history_[historyHead_].t == t) {
    history_[historyHead_].pose = pose_;
    return;
  }
  if (historySize_ > 0 && !(t > history_[historyHead_].t)) increasing_ = false;
  historyHead_ = (historyHead_ + 1) % kHistory;
  history_[historyHead_] = {t, pose_};
  if (historySize_ < kHistory) ++historySize_;
}

void PoseEstimator::update(SimTime now, const OdometryReading& odometry, const ImuReading& imu,
                           const std::optional<GpsFix>& gps) {
  const double oldYaw = pose_.yaw;
  if (haveOdometry_) {
    // Body-frame increment of the odometry, replayed along the estimated heading.
    const double dYawOdo = wrapAngleFast(odometry.pose.yaw - lastOdometry_.yaw);
    const Vec2 body = rotate(odometry.pose.position - lastOdometry_.position,
                             -(lastOdometry_.yaw + 0.5 * dYawOdo));
    pose_.yaw = wrapAngleFast(pose_.yaw + dYawOdo);
    if (imu.stamp.seconds > lastImuStamp_) {
      lastImuStamp_ = imu.stamp.seconds;
      pose_.yaw = wrapAngleFast(pose_.yaw + params_.imuWeight * wrapAngleFast(imu.yaw - pose_.yaw));
    }
    const double midYaw = oldYaw + 0.5 * wrapAngleFast(pose_.yaw - oldYaw);
    pose_.position += rotate(body, midYaw);
  } else if (imu.stamp.seconds > lastImuStamp_) {
    lastImuStamp_ = imu.stamp.seconds;
    pose_.yaw = wrapAngleFast(pose_.yaw + params_.imuWeight * wrapAngleFast(imu.yaw - pose_.yaw));
  }
  haveOdometry_ = true;
  lastOdometry_ = odometry.pose;
  record(now.seconds);

  if (gps && gps->stamp.seconds > lastGpsStamp_) {
    lastGpsStamp_ = gps->stamp.seconds;
    offsetSum_ += gps->position - poseAt(gps->stamp).position;
    if (++offsetCount_ >= params_.gpsAverageCount) {
      const Vec2 mean = offsetSum_ / offsetCount_;
      offsetSum_.setZero();
      offsetCount_ = 0;
      if (mean.norm() > params_.reanchorDistance) {
        pose_.position += mean;
        // Keep the history consistent so that camera sightings stay in one frame.
        for (std::size_t i = 0; i < historySize_; ++i) history_[i].pose.position += mean;
        lastCorrection_ = mean;
        ++reanchors_;
      }
    }
  }
}

Pose2 PoseEstimator::poseAt(SimTime t) const {
  const double ts = t.seconds;
  const std::size_t head = historyHead_;
  if (ts >= history_[head].t) return history_[head].pose;
  // The sample k steps before the newest.
  auto back = [&](std::size_t k) -> const Sample& {
    return history_[(head + kHistory - k) % kHistory];
  };
  // The answer is the first k >= 1, scanning back from the newest, whose sample is at or
  // before ts (then interpolated towards the sample after it), or the oldest sample if none.
  std::size_t k = 1;
  if (increasing_ && historySize_ > 2) {
    // The times increase strictly, so "at or before ts" holds from the answer on and not
    // before it: start from where evenly spaced samples would put it and step to it.
    const double guess = (history_[head].t - ts) / (history_[head].t - back(1).t);
    if (guess >= 1.0 && guess < static_cast<double>(historySize_ - 1))
      k = static_cast<std::size_t>(guess);
    if (ts >= back(k).t) {
      while (k > 1 && ts >= back(k - 1).t) --k;
    } else {
      while (k < historySize_ - 1 && !(ts >= back(k).t)) ++k;
    }
  } else {
    while (k < historySize_ && !(ts >= back(k).t)) ++k;
  }
  if (k >= historySize_ || !(ts >= back(k).t)) return back(historySize_ - 1).pose;
  const Sample& a = back(k);
  const Sample& b = back(k - 1);
  const double f = (ts - a.t) / (b.t - a.t);
  Pose2 p;
  p.position = a.pose.position + f * (b.pose.position - a.pose.position);
  p.yaw = wrapAngleFast(a.pose.yaw + f * wrapAngleFast(b.pose.yaw - a.pose.yaw));
  return p;
}

}  // namespace swarmplan
