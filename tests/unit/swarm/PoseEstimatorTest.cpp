#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "swarmplan/maps/Random.hpp"
#include "swarmplan/swarm/PoseEstimator.hpp"

using namespace swarmplan;

namespace {
// Drives a truth pose around a 4 m circle for `seconds`; odometry drifts by `drift` m/s east;
// GPS (if sigma >= 0) is truth + N(0, sigma) at 5 Hz. Returns the worst and final error.
struct CircleRun {
  double worst = 0.0;
  double finalError = 0.0;
  double meanLate = 0.0;  ///< mean error over the last half
  int reanchors = 0;
};
CircleRun circle(const LocalisationParams& lp, double seconds, double drift, double gpsSigma,
                 std::uint64_t seed) {
  Rng rng(seed, RngCategory::Sensors, 0);
  const Pose2 start{{4.0, 0.0}, kPi / 2};
  PoseEstimator est(lp, start);
  Pose2 truth = start;
  OdometryReading odo;
  odo.pose = start;
  ImuReading imu;
  const double dt = 0.1, v = 0.35, w = v / 4.0;
  CircleRun r;
  int lateCount = 0;
  const int ticks = static_cast<int>(seconds / dt);
  for (int k = 0; k <= ticks; ++k) {
    const double t = k * dt;
    odo.stamp = imu.stamp = SimTime{t};
    imu.yaw = truth.yaw;
    std::optional<GpsFix> gps;
    if (gpsSigma >= 0.0 && k % 2 == 0)
      gps = GpsFix{truth.position + Vec2(rng.normal(0, gpsSigma), rng.normal(0, gpsSigma)),
                   SimTime{t}};
    est.update(SimTime{t}, odo, imu, gps);
    const double e = (est.pose().position - truth.position).norm();
    r.worst = std::max(r.worst, e);
    if (k > ticks / 2) {
      r.meanLate += e;
      ++lateCount;
    }
    // Advance the truth and the (drifting) odometry.
    const double mid = truth.yaw + 0.5 * w * dt;
    const Vec2 step = v * dt * Vec2(std::cos(mid), std::sin(mid));
    truth.position += step;
    truth.yaw = wrapAngle(truth.yaw + w * dt);
    odo.pose.position += step + Vec2(drift * dt, 0.0);
    odo.pose.yaw = truth.yaw;
  }
  r.finalError = (est.pose().position - truth.position).norm();
  r.meanLate /= lateCount;
  r.reanchors = est.reanchorCount();
  return r;
}
}  // namespace

TEST(PoseEstimator, ExactOdometryAndImuTrackTheTruth) {
  const CircleRun r = circle(LocalisationParams{}, 60.0, 0.0, -1.0, 1);
  EXPECT_LT(r.worst, 1e-6);
  EXPECT_EQ(r.reanchors, 0);
}

TEST(PoseEstimator, ReanchoringPullsDriftedOdometryBackToGps) {
  LocalisationParams lp;
  const double drift = 0.05;  // m/s: 6 m of drift in 120 s
  const CircleRun without = circle(lp, 120.0, drift, -1.0, 2);
  EXPECT_GT(without.finalError, 5.0);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const CircleRun with = circle(lp, 120.0, drift, 0.45, seed);
    EXPECT_GT(with.reanchors, 5) << seed;
    // Bounded by the threshold plus what drifts in one averaging window and the GPS mean noise.
    EXPECT_LT(with.meanLate, lp.reanchorDistance + 0.4) << seed;
    EXPECT_LT(with.worst, 1.6) << seed;
  }
}

TEST(PoseEstimator, NoisyGpsDoesNotDegradeGoodOdometryMuch) {
  LocalisationParams lp;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const CircleRun r = circle(lp, 120.0, 0.0, 0.45, seed);
    // The mean of 10 fixes has sigma ~0.14 m per axis: re-anchors are rare and small.
    EXPECT_LT(r.worst, 0.9) << seed;
    EXPECT_LT(r.meanLate, 0.5) << seed;
  }
}

TEST(PoseEstimator, HistoryAnswersWhereTheRoverWasAndFollowsReanchors) {
  LocalisationParams lp;
  lp.gpsAverageCount = 1;
  PoseEstimator est(lp, Pose2{{0.0, 0.0}, 0.0});
  OdometryReading odo;
  ImuReading imu;
  for (int k = 0; k <= 10; ++k) {
    odo.pose.position = {0.1 * k, 0.0};
    odo.stamp = imu.stamp = SimTime{0.1 * k};
    est.update(SimTime{0.1 * k}, odo, imu, std::nullopt);
  }
  EXPECT_NEAR(est.pose().position.x(), 1.0, 1e-12);
  EXPECT_NEAR(est.poseAt(SimTime{0.45}).position.x(), 0.45, 1e-12);
  EXPECT_NEAR(est.poseAt(SimTime{-5.0}).position.x(), 0.0, 1e-12);  // clamped to the oldest
  // One fix 2 m north re-anchors the estimate and its history alike.
  est.update(SimTime{1.1}, odo, imu, GpsFix{{1.0, 2.0}, SimTime{1.1}});
  EXPECT_EQ(est.reanchorCount(), 1);
  EXPECT_NEAR(est.pose().position.y(), 2.0, 1e-12);
  EXPECT_NEAR(est.poseAt(SimTime{0.5}).position.y(), 2.0, 1e-12);
  EXPECT_NEAR(est.poseAt(SimTime{0.5}).position.x(), 0.5, 1e-12);
}

TEST(PoseEstimator, PoseAtInterpolatesItsLast64SamplesWhateverTheirSpacing) {
  // Irregular update times (repeats included) over more updates than the history holds; the
  // pose after each update is the sample for its time. poseAt() must give the linear
  // interpolation between the two samples around the asked time, clamped to the oldest kept.
  PoseEstimator est(LocalisationParams{}, Pose2{{0.0, 0.0}, 0.0});
  OdometryReading odo;
  ImuReading imu;
  struct Sample {
    double t;
    Pose2 pose;
  };
  std::vector<Sample> samples{{0.0, est.pose()}};
  const double steps[] = {0.1, 0.1, 0.05, 0.3, 0.0, 0.1, 0.2, 0.02, 0.1};
  double t = 0.0;
  for (int k = 0; k < 150; ++k) {
    t += steps[k % 9];
    // A turning path with changing speed, so that neighbouring samples are not on one line.
    odo.pose.position += Vec2(0.05 * std::cos(0.3 * k), 0.05 * std::sin(0.3 * k)) * (1 + k % 4);
    odo.pose.yaw = wrapAngle(odo.pose.yaw + 0.4);
    odo.stamp = imu.stamp = SimTime{t};
    imu.yaw = odo.pose.yaw;
    est.update(SimTime{t}, odo, imu, std::nullopt);
    if (samples.back().t == t)
      samples.back().pose = est.pose();
    else
      samples.push_back({t, est.pose()});
  }
  const std::size_t keep = PoseEstimator::kHistory;
  const std::vector<Sample> kept(samples.end() - static_cast<std::ptrdiff_t>(keep), samples.end());
  auto expected = [&](double q) {
    if (q >= kept.back().t) return kept.back().pose;
    for (std::size_t k = kept.size() - 1; k-- > 0;) {
      if (q < kept[k].t) continue;
      const double f = (q - kept[k].t) / (kept[k + 1].t - kept[k].t);
      Pose2 p;
      p.position = kept[k].pose.position + f * (kept[k + 1].pose.position - kept[k].pose.position);
      p.yaw = wrapAngle(kept[k].pose.yaw + f * wrapAngle(kept[k + 1].pose.yaw - kept[k].pose.yaw));
      return p;
    }
    return kept.front().pose;
  };
  int checked = 0;
  for (double q = kept.front().t - 0.5; q <= t + 0.5; q += 0.013) {
    const Pose2 got = est.poseAt(SimTime{q});
    const Pose2 want = expected(q);
    ASSERT_NEAR(got.position.x(), want.position.x(), 1e-12) << "at t = " << q;
    ASSERT_NEAR(got.position.y(), want.position.y(), 1e-12) << "at t = " << q;
    ASSERT_NEAR(got.yaw, want.yaw, 1e-12) << "at t = " << q;
    ++checked;
  }
  EXPECT_GT(checked, 500);
}
