#include "BusCodec.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace swarmplan::ros1 {
namespace {

// One message of every kind, with values no default would give.
std::vector<Message> everyKind() {
  return {PoseMessage{Pose2{Vec2(1.5, -2.25), 0.75}},
          VisitedMessage{Vec2(3.0, 4.0)},
          ObstacleMessage{Vec2(-5.5, 6.0)},
          PickupMessage{Vec2(0.25, 0.5)},
          CubeSightingMessage{Vec2(7.0, -1.0), 6},
          CubeLeftMessage{Vec2(-2.0, -3.0)},
          ClaimMessage{42, Vec2(1.0, 1.0)},
          RoleChangeMessage{3},
          PartDoneMessage{5},
          CalibrationMessage{0.3}};
}

bool sameMessage(const Message& a, const Message& b) {
  if (a.index() != b.index()) return false;
  const BusRecord ra = encodeEnvelope({RoverId{0}, SimTime{0.0}, a});
  const BusRecord rb = encodeEnvelope({RoverId{0}, SimTime{0.0}, b});
  return ra.x == rb.x && ra.y == rb.y && ra.yaw == rb.yaw && ra.value == rb.value;
}

TEST(BusCodec, EveryKindRoundTrips) {
  const std::vector<Message> messages = everyKind();
  ASSERT_EQ(messages.size(), std::variant_size_v<Message>);
  for (const Message& m : messages) {
    const Envelope e{RoverId{7}, SimTime{12.5}, m};
    const BusRecord r = encodeEnvelope(e);
    EXPECT_EQ(r.kind, m.index());
    const std::optional<Envelope> back = decodeEnvelope(r);
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(back->from.value, 7);
    EXPECT_EQ(back->sent.seconds, 12.5);
    EXPECT_TRUE(sameMessage(back->message, m)) << "kind " << m.index();
  }
}

TEST(BusCodec, FieldsCarryTheMessagesValues) {
  const BusRecord pose = encodeEnvelope({RoverId{1}, SimTime{1.0}, everyKind()[0]});
  EXPECT_EQ(pose.x, 1.5);
  EXPECT_EQ(pose.y, -2.25);
  EXPECT_EQ(pose.yaw, 0.75);
  const BusRecord claim = encodeEnvelope({RoverId{1}, SimTime{1.0}, everyKind()[6]});
  EXPECT_EQ(claim.value, 42);
  EXPECT_EQ(claim.x, 1.0);
}

TEST(BusCodec, UnknownKindsAreDroppedNotMisread) {
  BusRecord r;
  r.kind = 200;
  EXPECT_FALSE(decodeEnvelope(r).has_value());
  r.kind = static_cast<std::uint8_t>(std::variant_size_v<Message>);
  EXPECT_FALSE(decodeEnvelope(r).has_value());
}

}  // namespace
}  // namespace swarmplan::ros1
