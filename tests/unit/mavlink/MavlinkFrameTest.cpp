// MAVLink framing: the CRC against published check values, v2 truncation of trailing zeros,
// v1 and v2 parsing from any split of the stream, and frames with a bad CRC skipped.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "swarmplan/mavlink/MavlinkFrame.hpp"
#include "swarmplan/mavlink/MavlinkMessages.hpp"

namespace swarmplan::mavlink {
namespace {

std::uint16_t crcOf(const std::string& s) {
  return crcX25(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
}

TEST(MavlinkCrc, PublishedCheckValues) {
  // CRC-16/MCRF4XX: check value of "123456789" (the CRC catalogue), and of the empty input
  // (the initial value, no final XOR).
  EXPECT_EQ(crcOf("123456789"), 0x6F91);
  EXPECT_EQ(crcOf(""), 0xFFFF);
  // The CRC is a running one: two halves give the whole.
  const std::string a = "12345";
  const std::string b = "6789";
  EXPECT_EQ(crcX25(reinterpret_cast<const std::uint8_t*>(b.data()), b.size(), crcOf(a)), 0x6F91);
}

TEST(MavlinkCrc, ExtraBytesOfTheMissionMessages) {
  EXPECT_EQ(crcExtra(kHeartbeat), 50);
  EXPECT_EQ(crcExtra(kMissionCount), 221);
  EXPECT_EQ(crcExtra(kMissionRequestInt), 196);
  EXPECT_EQ(crcExtra(kMissionItemInt), 38);
  EXPECT_EQ(crcExtra(kMissionAck), 153);
  EXPECT_FALSE(crcExtra(1).has_value());
}

TEST(MavlinkPayload, FieldsSortedBySizeWithExtensionsLast) {
  MissionItemInt item;
  item.param2 = 1.5F;
  item.x = 350844000;
  item.y = -1066504000;
  item.seq = 0x0102;
  item.command = 16;
  item.targetSystem = 7;
  item.frame = 6;
  item.autocontinue = 1;
  item.missionType = 0;
  const Payload p = item.encode();
  ASSERT_EQ(p.size(), 38u);
  float param2 = 0.0F;
  std::memcpy(&param2, p.data() + 4, 4);
  EXPECT_EQ(param2, 1.5F);
  std::int32_t x = 0;
  std::memcpy(&x, p.data() + 16, 4);
  EXPECT_EQ(x, 350844000);
  EXPECT_EQ(p[28], 0x02);  // seq, little endian, after the 4-byte fields
  EXPECT_EQ(p[29], 0x01);
  EXPECT_EQ(p[30], 16);  // command
  EXPECT_EQ(p[32], 7);   // target_system
  EXPECT_EQ(p[34], 6);   // frame
  EXPECT_EQ(p[36], 1);   // autocontinue
  EXPECT_EQ(MissionItemInt::decode(p).y, item.y);
  EXPECT_EQ((MissionCount{3, 1, 1, 0}.encode()), (Payload{3, 0, 1, 1, 0}));
  EXPECT_EQ((MissionAck{255, 190, 4, 0}.encode()), (Payload{255, 190, 4, 0}));
}

TEST(MavlinkFrameCodec, V2TruncatesTrailingZerosAndParsesBack) {
  MavlinkFrame f;
  f.sequence = 9;
  f.systemId = 255;
  f.componentId = 190;
  f.messageId = kMissionCount;
  f.payload = MissionCount{5, 1, 0, 0}.encode();  // target component 0, mission type 0
  const auto bytes = encodeFrame(f);
  ASSERT_EQ(bytes.size(), 10u + 3u + 2u);  // payload 05 00 01, two zeros truncated
  EXPECT_EQ(bytes[0], 0xFD);
  EXPECT_EQ(bytes[1], 3);
  EXPECT_EQ(bytes[7], kMissionCount);
  FrameParser parser;
  const auto frames = parser.push(bytes.data(), bytes.size());
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].payload, f.payload) << "padded back to the full length";
  EXPECT_EQ(frames[0].sequence, 9);
  EXPECT_EQ(MissionCount::decode(frames[0].payload).count, 5);
  // An all-zero payload keeps one byte.
  f.payload = MissionCount{0, 0, 0, 0}.encode();
  EXPECT_EQ(encodeFrame(f)[1], 1);
}

TEST(MavlinkFrameCodec, ParsesV1AndV2FromAnySplitAndSkipsBadCrc) {
  MavlinkFrame v1;
  v1.version = 1;
  v1.systemId = 1;
  v1.componentId = 1;
  v1.messageId = kHeartbeat;
  Heartbeat hb;
  hb.type = 10;
  hb.autopilot = 3;
  v1.payload = hb.encode();
  MavlinkFrame v2 = v1;
  v2.version = 2;
  v2.messageId = kMissionRequestInt;
  v2.payload = MissionRequestInt{4, 255, 190, 0}.encode();
  std::vector<std::uint8_t> stream = {0x00, 0x42};  // noise before the first magic
  auto corrupt = encodeFrame(v2);
  corrupt[10] ^= 0x01;  // a payload bit flipped: the CRC no longer matches
  for (const auto& part : {encodeFrame(v1), corrupt, encodeFrame(v2)})
    stream.insert(stream.end(), part.begin(), part.end());
  for (std::size_t chunk : {std::size_t{1}, std::size_t{3}, std::size_t{7}, stream.size()}) {
    FrameParser parser;
    std::vector<MavlinkFrame> frames;
    for (std::size_t at = 0; at < stream.size(); at += chunk) {
      const auto got = parser.push(stream.data() + at, std::min(chunk, stream.size() - at));
      frames.insert(frames.end(), got.begin(), got.end());
    }
    ASSERT_EQ(frames.size(), 2u) << "chunk " << chunk;
    EXPECT_EQ(frames[0].version, 1);
    EXPECT_EQ(Heartbeat::decode(frames[0].payload).type, 10);
    EXPECT_EQ(frames[1].version, 2);
    EXPECT_EQ(MissionRequestInt::decode(frames[1].payload).seq, 4);
    EXPECT_EQ(parser.crcErrors(), 1u);
  }
}

TEST(MavlinkFrameCodec, RefusesWhatItCannotEncode) {
  MavlinkFrame f;
  f.messageId = 12345;  // no CRC_EXTRA known
  EXPECT_THROW((void)encodeFrame(f), std::invalid_argument);
  f.messageId = kHeartbeat;
  f.payload.assign(256, 1);
  EXPECT_THROW((void)encodeFrame(f), std::invalid_argument);
}

TEST(MavlinkMessages, ResultNames) {
  EXPECT_EQ(missionResultName(0), "MAV_MISSION_ACCEPTED");
  EXPECT_EQ(missionResultName(4), "MAV_MISSION_NO_SPACE");
  EXPECT_EQ(missionResultName(13), "MAV_MISSION_INVALID_SEQUENCE");
  EXPECT_EQ(missionResultName(200), "MAV_MISSION_RESULT 200");
}

TEST(MavlinkFrameCodec, ADatagramsGarbageThatLooksLikeALongFrameDoesNotSwallowTheNext) {
  MavlinkFrame hb;
  hb.systemId = 1;
  hb.componentId = 1;
  hb.messageId = kHeartbeat;
  hb.payload = Heartbeat{}.encode();
  const std::vector<std::uint8_t> frame = encodeFrame(hb);
  // A magic byte and a length of 255: as a stream, the parser waits for 267 more bytes.
  std::vector<std::uint8_t> garbage = {0x13, 0xFD, 0xFF, 0x00, 0x07};
  std::vector<std::uint8_t> garbageThenFrame = garbage;
  garbageThenFrame.insert(garbageThenFrame.end(), frame.begin(), frame.end());
  FrameParser stream;
  EXPECT_TRUE(stream.push(garbage.data(), garbage.size()).empty());
  EXPECT_TRUE(stream.push(frame.data(), frame.size()).empty()) << "swallowed, as a stream";
  FrameParser datagrams;
  EXPECT_TRUE(datagrams.pushDatagram(garbage.data(), garbage.size()).empty());
  EXPECT_EQ(datagrams.pushDatagram(frame.data(), frame.size()).size(), 1u);
  EXPECT_EQ(datagrams.pushDatagram(garbageThenFrame.data(), garbageThenFrame.size()).size(), 1u)
      << "garbage and a whole frame in one datagram";
  // A frame cut short at a datagram's end is dropped with it, not completed by the next.
  EXPECT_TRUE(datagrams.pushDatagram(frame.data(), frame.size() - 3).empty());
  EXPECT_TRUE(datagrams.pushDatagram(frame.data() + frame.size() - 3, 3).empty());
}

}  // namespace
}  // namespace swarmplan::mavlink
