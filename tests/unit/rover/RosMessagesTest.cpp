// The ROS layer's message conversions and the generated message headers, without a master:
// values survive RosWire -> ROS message -> roscpp's wire bytes -> ROS message -> RosWire.
// Built as C++17 (test_rover_messages), as the ROS layer is.
#include "RosMessages.hpp"

#include <swarmplan_msgs/GripperCommand.h>

#include <gtest/gtest.h>
#include <ros/serialization.h>

#include <cmath>
#include <vector>

namespace swarmplan::ros1 {
namespace {

template <class M>
M throughTheWire(const M& message) {
  const std::uint32_t size = ros::serialization::serializationLength(message);
  std::vector<std::uint8_t> buffer(size);
  ros::serialization::OStream out(buffer.data(), size);
  ros::serialization::serialize(out, message);
  M back;
  ros::serialization::IStream in(buffer.data(), size);
  ros::serialization::deserialize(in, back);
  return back;
}

double angleBetween(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * M_PI));
}

TEST(RosMessages, OdometryRoundTripsAtEveryHeading) {
  for (double yaw : {0.0, 1.0, -1.0, 3.1, -3.1, M_PI}) {
    const WireOdometry w{42.5, 2.5, -1.25, yaw, 0.3, -0.7};
    const nav_msgs::Odometry m = throughTheWire(toMsg(w));
    EXPECT_EQ(m.header.frame_id, "map");
    EXPECT_NEAR(std::hypot(m.pose.pose.orientation.w, m.pose.pose.orientation.z), 1.0, 1e-12);
    const WireOdometry back = fromOdometryMsg(m);
    EXPECT_NEAR(back.x, 2.5, 1e-12);
    EXPECT_NEAR(back.y, -1.25, 1e-12);
    EXPECT_NEAR(angleBetween(back.yaw, yaw), 0.0, 1e-9) << yaw;
    EXPECT_NEAR(back.linear, 0.3, 1e-12);
    EXPECT_NEAR(back.angular, -0.7, 1e-12);
    EXPECT_NEAR(back.stamp, 42.5, 1e-9);
  }
}

TEST(RosMessages, GpsImuAndSonarRoundTrip) {
  const WirePosition fix = fromPositionMsg(throughTheWire(toMsg(WirePosition{7.2, -3.0, 4.5})));
  EXPECT_NEAR(fix.x, -3.0, 1e-12);
  EXPECT_NEAR(fix.y, 4.5, 1e-12);
  EXPECT_NEAR(fix.stamp, 7.2, 1e-9);
  const WireImu imu = fromMsg(throughTheWire(toMsg(WireImu{3.0, -2.0, 0.4})));
  EXPECT_NEAR(imu.yaw, -2.0, 1e-9);
  EXPECT_NEAR(imu.yawRate, 0.4, 1e-12);
  const sensor_msgs::Range range = throughTheWire(toMsg(WireRange{1.0, 0.75, 0.47, 0.01, 3.0}));
  EXPECT_EQ(range.radiation_type, sensor_msgs::Range::ULTRASOUND);
  const WireRange r = fromMsg(range);
  EXPECT_NEAR(r.range, 0.75, 1e-6);  // float32 on the wire
  EXPECT_NEAR(r.maxRange, 3.0, 1e-6);
  EXPECT_NEAR(r.halfCone, 0.47, 1e-6);
}

TEST(RosMessages, TagsGripperAndCommandsRoundTrip) {
  WireTags tags;
  tags.captured = 5.5;
  tags.ids = {0, 256, 1};
  tags.x = {0.3, 0.5, 0.6};
  tags.y = {0.05, -0.1, 0.0};
  const WireTags t = fromMsg(throughTheWire(toMsg(tags)));
  EXPECT_EQ(t.ids, tags.ids);
  EXPECT_EQ(t.x, tags.x);
  EXPECT_EQ(t.y, tags.y);
  EXPECT_NEAR(t.captured, 5.5, 1e-9);
  for (std::uint8_t s = WireGripper::Open; s <= WireGripper::Opening; ++s)
    EXPECT_EQ(fromMsg(throughTheWire(toMsg(WireGripper{1.0, s}))).state, s);
  const WireVelocity v = fromMsg(throughTheWire(toMsg(WireVelocity{0.2, -0.8})));
  EXPECT_EQ(v.linear, 0.2);
  EXPECT_EQ(v.angular, -0.8);
  const WireSkid k = fromMsg(throughTheWire(toMsg(WireSkid{-60.0, 120.0})));
  EXPECT_EQ(k.left, -60.0);
  EXPECT_EQ(k.right, 120.0);
  const WireWaypoint w =
      fromMsg(throughTheWire(toMsg(WireWaypoint{WireWaypoint::Reached, 7, 1.5, -2.5})));
  EXPECT_EQ(w.action, swarmie_msgs::Waypoint::ACTION_REACHED);
  EXPECT_EQ(w.id, 7u);
  EXPECT_EQ(w.x, 1.5);
}

TEST(RosMessages, BusAndScoreRoundTrip) {
  const WireBus b = fromMsg(throughTheWire(toMsg(WireBus{2, 9.25, 4, 1.0, 2.0, 0.0, 6})));
  EXPECT_EQ(b.sender, 2);
  EXPECT_NEAR(b.sent, 9.25, 1e-9);
  EXPECT_EQ(b.kind, swarmplan_msgs::BusMessage::CUBE_SIGHTING);
  EXPECT_EQ(b.value, 6);
  EXPECT_EQ(b.y, 2.0);
  const WireScore s = fromMsg(throughTheWire(toMsg(WireScore{60.0, 256, 3, 1, 252})));
  EXPECT_EQ(s.collected + s.carried + s.inField, s.total);
  EXPECT_EQ(s.collected, 3);
}

TEST(RosMessages, TheWireConstantsMatchTheMessageDefinitions) {
  EXPECT_EQ(WireGripper::Holding, swarmplan_msgs::GripperState::HOLDING);
  EXPECT_EQ(WireGripper::Opening, swarmplan_msgs::GripperState::OPENING);
  EXPECT_EQ(static_cast<int>(WireGrip::Close), swarmplan_msgs::GripperCommand::CLOSE);
  EXPECT_EQ(WireWaypoint::Remove, swarmie_msgs::Waypoint::ACTION_REMOVE);
  EXPECT_EQ(swarmplan_msgs::BusMessage::PART_DONE, 8);
  EXPECT_EQ(swarmplan_msgs::BusMessage::CALIBRATION, 9);
}

TEST(RosMessages, NegativeStampsBecomeTimeZero) {
  EXPECT_TRUE(toRosTime(-1.0).isZero());
  EXPECT_TRUE(toRosTime(std::nan("")).isZero());
  EXPECT_NEAR(toRosTime(1.5).toSec(), 1.5, 1e-9);
}

}  // namespace
}  // namespace swarmplan::ros1
