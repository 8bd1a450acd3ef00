// FrameCalibrator: the field's heading in the compass and GPS frames, from the start pose's
// compass readings and the team's estimates; readings turned into the field frame.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "swarmplan/swarm/FrameCalibrator.hpp"

namespace swarmplan {
namespace {

constexpr double kDeg = kPi / 180.0;

CalibrationParams phase(double duration = 10.0, double teamWait = 1.0) {
  CalibrationParams p;
  p.duration = duration;
  p.teamWait = teamWait;
  return p;
}

ImuReading compass(double yaw, double t) {
  ImuReading r;
  r.yaw = yaw;
  r.stamp = SimTime{t};
  return r;
}

TEST(FrameCalibrator, AToldRotationNeedsNoPhaseAndTurnsGpsBack) {
  const FrameCalibrator c(phase(), Pose2{{1.0, 0.0}, kPi}, 30.0 * kDeg);
  EXPECT_FALSE(c.estimated());
  EXPECT_FALSE(c.calibrating(SimTime{0.0}));
  EXPECT_NEAR(c.compassOffset(), 30.0 * kDeg, 1e-12);
  EXPECT_NEAR(c.gpsRotation(), 30.0 * kDeg, 1e-12);
  // A fix of the field point (2, 0) in a GPS frame turned by 30 degrees reads back as (2, 0).
  const Vec2 sensed(2.0 * std::cos(30.0 * kDeg), 2.0 * std::sin(30.0 * kDeg));
  const std::optional<GpsFix> back = c.toField(GpsFix{sensed, SimTime{1.0}});
  ASSERT_TRUE(back.has_value());
  EXPECT_NEAR(back->position.x(), 2.0, 1e-12);
  EXPECT_NEAR(back->position.y(), 0.0, 1e-12);
  EXPECT_NEAR(c.toField(compass(kPi / 2, 1.0)).yaw, kPi / 2 - 30.0 * kDeg, 1e-12);
}

TEST(FrameCalibrator, ZeroRotationLeavesReadingsBitwiseAsTheyAre) {
  const FrameCalibrator c(phase(), Pose2{}, 0.0);
  const ImuReading imu = compass(0.123456789, 2.0);
  EXPECT_EQ(c.toField(imu).yaw, imu.yaw);
  const GpsFix fix{Vec2(0.1, -7.3), SimTime{2.0}};
  EXPECT_EQ(c.toField(fix)->position, fix.position);
  OdometryReading odo;
  odo.pose = Pose2{{3.3, 1.1}, -2.5};
  EXPECT_EQ(c.toField(odo).pose.position, odo.pose.position);
  EXPECT_EQ(c.toField(odo).pose.yaw, odo.pose.yaw);
}

TEST(FrameCalibrator, TheStartPhaseAveragesCompassMinusStartHeading) {
  // Start facing -x (yaw pi); the compass reads pi + 40 deg with noise around it: the offset is
  // 40 deg whatever the wrap-around at +-pi does to single readings.
  const Pose2 start{{1.0, 0.0}, kPi};
  FrameCalibrator c(phase(), start, std::nullopt);
  EXPECT_TRUE(c.estimated());
  EXPECT_TRUE(c.calibrating(SimTime{0.0}));
  for (int k = 0; k < 100; ++k) {
    const double t = 0.1 * k;
    const double noise = (k % 2 == 0 ? 3.0 : -3.0) * kDeg;
    c.observe(SimTime{t}, compass(wrapAngle(kPi + 40.0 * kDeg + noise), t));
  }
  EXPECT_FALSE(c.takeAnnouncement(SimTime{9.9}, RoverId{0}).has_value());  // not yet
  const std::optional<double> offset = c.takeAnnouncement(SimTime{10.0}, RoverId{0});
  ASSERT_TRUE(offset.has_value());
  EXPECT_NEAR(*offset, 40.0 * kDeg, 1e-9);
  EXPECT_FALSE(c.takeAnnouncement(SimTime{10.1}, RoverId{0}).has_value());  // once
  EXPECT_TRUE(c.calibrating(SimTime{10.5}));                                // the team wait
  EXPECT_FALSE(c.calibrating(SimTime{11.0}));
  EXPECT_NEAR(c.compassOffset(), 40.0 * kDeg, 1e-9);
  EXPECT_NEAR(c.gpsRotation(), 40.0 * kDeg, 1e-9);  // alone, its own offset
}

TEST(FrameCalibrator, ThePhaseRunsFromTheFirstStepWhateverTheClock) {
  // A driver on ROS time steps its first at, say, 1.7e9 s (wall time) or 12 s (a simulator's
  // /clock): the phase still lasts `duration` from there, and the offset is averaged.
  for (const double t0 : {1.7e9, 12.0}) {
    FrameCalibrator c(phase(), Pose2{{0.0, 1.0}, -kPi / 2}, std::nullopt);
    c.begin(SimTime{t0});
    c.begin(SimTime{t0 + 5.0});  // once begun, a later call changes nothing
    for (int k = 0; k < 100; ++k) {
      const double t = t0 + 0.1 * k;
      EXPECT_TRUE(c.calibrating(SimTime{t}));
      c.observe(SimTime{t}, compass(wrapAngle(-kPi / 2 + 25.0 * kDeg), t));
    }
    EXPECT_FALSE(c.takeAnnouncement(SimTime{t0 + 9.9}, RoverId{1}).has_value());
    const std::optional<double> offset = c.takeAnnouncement(SimTime{t0 + 10.0}, RoverId{1});
    ASSERT_TRUE(offset.has_value()) << "t0 " << t0;
    EXPECT_NEAR(*offset, 25.0 * kDeg, 1e-6) << "t0 " << t0;
    EXPECT_TRUE(c.calibrating(SimTime{t0 + 10.5}));
    EXPECT_FALSE(c.calibrating(SimTime{t0 + 11.0}));
  }
}

TEST(FrameCalibrator, TheGpsRotationIsTheTeamsCircularMean) {
  FrameCalibrator c(phase(1.0, 1.0), Pose2{}, std::nullopt);
  for (int k = 0; k < 10; ++k) c.observe(SimTime{0.1 * k}, compass(178.0 * kDeg, 0.1 * k));
  c.hear(RoverId{1}, -176.0 * kDeg);  // heard before its own estimate: kept for later
  EXPECT_EQ(c.gpsRotation(), 0.0);
  ASSERT_TRUE(c.takeAnnouncement(SimTime{1.0}, RoverId{0}).has_value());
  // 178 and -176 average to 181 = -179 deg (not 1 deg, as a plain mean would say).
  EXPECT_NEAR(wrapAngle(c.gpsRotation() - (-179.0 * kDeg)), 0.0, 1e-9);
  // Three unequal values: the circular mean is within a hair of the plain mean of the unwrapped
  // angles (178, 184, 184 -> 182 = -178 deg).
  c.hear(RoverId{2}, -176.0 * kDeg);
  EXPECT_NEAR(wrapAngle(c.gpsRotation() - (-178.0 * kDeg)), 0.0, 1e-4);
  c.hear(RoverId{2}, 178.0 * kDeg);  // a rover heard again counts once, its latest value
  EXPECT_EQ(c.teamHeard(), 3);
  EXPECT_NEAR(wrapAngle(c.gpsRotation() - (-180.0 * kDeg)), 0.0, 1e-4);
  // The compass offset stays this rover's own.
  EXPECT_NEAR(c.compassOffset(), 178.0 * kDeg, 1e-9);
}

TEST(FrameCalibrator, OffTheRotationIsAssumed) {
  CalibrationParams p = phase();
  p.enabled = false;
  p.assumedRotation = 0.0;
  const FrameCalibrator c(p, Pose2{}, std::nullopt);
  EXPECT_FALSE(c.estimated());
  EXPECT_FALSE(c.calibrating(SimTime{0.0}));
  EXPECT_EQ(c.compassOffset(), 0.0);
  EXPECT_EQ(c.gpsRotation(), 0.0);
}

TEST(FrameCalibrator, NoCompassReadingLeavesTheAssumedRotation) {
  CalibrationParams p = phase(2.0, 0.0);
  p.assumedRotation = 0.25;
  FrameCalibrator c(p, Pose2{}, std::nullopt);
  c.begin(SimTime{0.0});  // the first step; no compass reading in the phase
  EXPECT_FALSE(c.takeAnnouncement(SimTime{2.0}, RoverId{0}).has_value());
  EXPECT_NEAR(c.compassOffset(), 0.25, 1e-12);
  EXPECT_NEAR(c.gpsRotation(), 0.25, 1e-12);
  c.hear(RoverId{1}, 0.5);  // a team mate's estimate still gives the GPS rotation
  EXPECT_NEAR(c.gpsRotation(), 0.5, 1e-12);
}

// A calibrated rover (compass offset 10 deg) whose heading estimate is `errorDeg` too large.
FrameCalibrator calibrated(double gain) {
  CalibrationParams p = phase(1.0, 0.0);
  p.zoneGain = gain;
  FrameCalibrator c(p, Pose2{}, std::nullopt);
  for (int k = 0; k < 10; ++k) c.observe(SimTime{0.1 * k}, compass(10.0 * kDeg, 0.1 * k));
  EXPECT_TRUE(c.takeAnnouncement(SimTime{1.0}, RoverId{0}).has_value());
  return c;
}

// Nest tags on the field's axes (a row along x and a column along y from a corner), seen in the
// rover frame of a rover whose true heading is `yaw`.
std::vector<TagDetection> cornerTags(double yaw, double spacing) {
  std::vector<TagDetection> tags{{TagKind::Cube, Vec2(0.3, 0.01)}};
  const Vec2 corner(0.6, -0.2);
  for (int k = 0; k < 4; ++k)
    for (const Vec2& d : {Vec2(k * spacing, 0.0), Vec2(0.0, (k + 1) * spacing)}) {
      const Vec2 field = corner + d;
      const double c = std::cos(-yaw), s = std::sin(-yaw);
      tags.push_back(
          {TagKind::Zone, Vec2(c * field.x() - s * field.y(), s * field.x() + c * field.y())});
    }
  return tags;
}

TEST(FrameCalibrator, NestTagsPullTheCompassOffsetTowardTheHeadingError) {
  for (const double spacing : {0.25, 0.0484}) {
    FrameCalibrator c = calibrated(0.5);
    const double trueYaw = 0.7;
    const double errorDeg = 4.0;  // the estimate reads 4 degrees more than the truth
    ASSERT_TRUE(c.observeZone(trueYaw + errorDeg * kDeg, cornerTags(trueYaw, spacing)));
    EXPECT_NEAR(c.compassOffset(), (10.0 + 0.5 * errorDeg) * kDeg, 1e-9) << spacing;
    EXPECT_EQ(c.zoneUpdates(), 1);
    // The GPS frame is not the compass's: it stays.
    EXPECT_NEAR(c.gpsRotation(), 10.0 * kDeg, 1e-9);
    // An axis is an axis whichever way the rover faces it: 90 degrees on, the same error.
    FrameCalibrator d = calibrated(0.5);
    ASSERT_TRUE(
        d.observeZone(trueYaw + kPi / 2 - errorDeg * kDeg, cornerTags(trueYaw + kPi / 2, spacing)));
    EXPECT_NEAR(d.compassOffset(), (10.0 - 0.5 * errorDeg) * kDeg, 1e-9);
  }
}

TEST(FrameCalibrator, NestTagsAreIgnoredWhenTooFarOffOrDuringThePhaseOrWhenTold) {
  FrameCalibrator c = calibrated(0.5);
  EXPECT_FALSE(c.observeZone(0.7 + 30.0 * kDeg, cornerTags(0.7, 0.25)));  // past zone_max_error
  EXPECT_FALSE(c.observeZone(0.7, {cornerTags(0.7, 0.25).data(), 2}));    // one zone tag
  EXPECT_NEAR(c.compassOffset(), 10.0 * kDeg, 1e-9);
  FrameCalibrator during(phase(), Pose2{}, std::nullopt);
  EXPECT_FALSE(during.observeZone(0.7, cornerTags(0.7, 0.25)));
  FrameCalibrator told(phase(), Pose2{}, 0.2);
  EXPECT_FALSE(told.observeZone(0.7, cornerTags(0.7, 0.25)));
  EXPECT_FALSE(calibrated(0.0).observeZone(0.75, cornerTags(0.7, 0.25)));  // gain 0: off
}

}  // namespace
}  // namespace swarmplan
