#include "swarmplan/swarm/FrameCalibrator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarmplan {

namespace {
Vec2 rotate(const Vec2& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}
}  // namespace

FrameCalibrator::FrameCalibrator(const CalibrationParams& params, const Pose2& start,
                                 std::optional<double> knownRotation)
    : params_(params), start_(start) {
  if (knownRotation) {
    compassOffset_ = gpsRotation_ = wrapAngle(*knownRotation);
  } else if (params_.enabled) {
    estimating_ = true;
  } else {
    compassOffset_ = gpsRotation_ = wrapAngle(params_.assumedRotation);
  }
}

void FrameCalibrator::begin(SimTime now) {
  if (!std::isfinite(phaseStart_)) phaseStart_ = now.seconds;
}

double FrameCalibrator::elapsed(SimTime now) const {
  return std::isfinite(phaseStart_) ? now.seconds - phaseStart_ : 0.0;
}

bool FrameCalibrator::calibrating(SimTime now) const {
  return estimating_ && elapsed(now) < params_.duration + params_.teamWait;
}

void FrameCalibrator::observe(SimTime now, const ImuReading& imu) {
  begin(now);
  if (!estimating_ || announced_ || elapsed(now) >= params_.duration) return;
  if (!(imu.stamp.seconds > lastImuStamp_)) return;  // a reading is counted once
  lastImuStamp_ = imu.stamp.seconds;
  const double offset = imu.yaw - start_.yaw;
  sumCos_ += std::cos(offset);
  sumSin_ += std::sin(offset);
  ++samples_;
}

std::optional<double> FrameCalibrator::takeAnnouncement(SimTime now, RoverId self) {
  begin(now);
  if (!estimating_ || announced_ || elapsed(now) < params_.duration) return std::nullopt;
  announced_ = true;
  // No reading at all (a dead compass): nothing to publish; the team's offsets (if any) give
  // the GPS rotation, the assumed rotation stands for the rest.
  if (samples_ == 0) {
    compassOffset_ = gpsRotation_ = wrapAngle(params_.assumedRotation);
    recomputeRotation();
    return std::nullopt;
  }
  compassOffset_ = std::atan2(sumSin_, sumCos_);
  hear(self, compassOffset_);
  return compassOffset_;
}

void FrameCalibrator::hear(RoverId from, double compassOffset) {
  if (!estimating_ || !std::isfinite(compassOffset)) return;
  auto it =
      std::find_if(team_.begin(), team_.end(), [&](const Heard& h) { return h.from == from; });
  if (it == team_.end())
    team_.push_back(Heard{from, compassOffset});
  else
    it->offset = compassOffset;
  // Until this rover has its own offset, what it heard only waits to be averaged with it.
  if (announced_) recomputeRotation();
}

void FrameCalibrator::recomputeRotation() {
  double c = 0.0, s = 0.0;
  for (const Heard& h : team_) {
    c += std::cos(h.offset);
    s += std::sin(h.offset);
  }
  if (c != 0.0 || s != 0.0) gpsRotation_ = std::atan2(s, c);
}

bool FrameCalibrator::observeZone(double viewerYaw, std::span<const TagDetection> tags) {
  if (!estimating_ || !announced_ || !(params_.zoneGain > 0.0)) return false;
  // The closest pair of nest tags sets the neighbour distance.
  double closest2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < tags.size(); ++i) {
    if (tags[i].kind != TagKind::Zone) continue;
    for (std::size_t j = i + 1; j < tags.size(); ++j)
      if (tags[j].kind == TagKind::Zone)
        closest2 = std::min(closest2, (tags[j].relative - tags[i].relative).squaredNorm());
  }
  if (!(closest2 > 1e-6) || !std::isfinite(closest2)) return false;
  // Each neighbour pair's direction in the field, four-fold (an axis is one of four headings),
  // averaged on the circle of 4 x angle; weighted alike.
  const double reach2 = 1.69 * closest2;
  double c = 0.0, s = 0.0;
  for (std::size_t i = 0; i < tags.size(); ++i) {
    if (tags[i].kind != TagKind::Zone) continue;
    for (std::size_t j = i + 1; j < tags.size(); ++j) {
      if (tags[j].kind != TagKind::Zone) continue;
      const Vec2 d = tags[j].relative - tags[i].relative;
      if (d.squaredNorm() > reach2) continue;
      const double a = 4.0 * (viewerYaw + std::atan2(d.y(), d.x()));
      c += std::cos(a);
      s += std::sin(a);
    }
  }
  if (c == 0.0 && s == 0.0) return false;
  // The estimated heading is this much more than the true one.
  const double error = 0.25 * std::atan2(s, c);
  if (std::abs(error) > params_.zoneMaxError) return false;
  // Heading = compass - offset: an estimate too large by `error` needs an offset that much more.
  compassOffset_ = wrapAngle(compassOffset_ + params_.zoneGain * error);
  ++zoneUpdates_;
  return true;
}

OdometryReading FrameCalibrator::toField(const OdometryReading& r) const {
  if (gpsRotation_ == 0.0) return r;
  OdometryReading out = r;
  out.pose.position = rotate(r.pose.position, -gpsRotation_);
  out.pose.yaw = wrapAngle(r.pose.yaw - gpsRotation_);
  return out;
}

ImuReading FrameCalibrator::toField(const ImuReading& r) const {
  if (compassOffset_ == 0.0) return r;
  ImuReading out = r;
  out.yaw = wrapAngle(r.yaw - compassOffset_);
  return out;
}

std::optional<GpsFix> FrameCalibrator::toField(const std::optional<GpsFix>& r) const {
  if (!r || gpsRotation_ == 0.0) return r;
  GpsFix out = *r;
  out.position = rotate(r->position, -gpsRotation_);
  return out;
}

}  // namespace swarmplan
