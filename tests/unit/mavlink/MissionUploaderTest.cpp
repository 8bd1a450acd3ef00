// The mission upload against a fake ArduPilot vehicle on loopback UDP (a thread in the test):
// the whole exchange, a dropped MISSION_COUNT, a lost item answered again, a rejection by
// MISSION_ACK, and timeouts when the vehicle is silent. Timeouts are short (tens of ms) so
// that the suite stays fast; nothing asserts on a duration.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <thread>

#include "swarmplan/mavlink/MavlinkFrame.hpp"
#include "swarmplan/mavlink/MavlinkMessages.hpp"
#include "swarmplan/mavlink/MissionItems.hpp"
#include "swarmplan/mavlink/MissionUploader.hpp"
#include "swarmplan/mavlink/UdpLink.hpp"

namespace swarmplan::mavlink {
namespace {

/// How the fake vehicle misbehaves.
struct VehicleScript {
  int dropCounts = 0;        ///< MISSION_COUNT messages ignored (as if lost) before answering
  int loseItemOnce = -1;     ///< this item is ignored once (as if lost): re-requested later
  std::uint8_t ackType = 0;  ///< MAV_MISSION_RESULT of the final ACK
  bool silent = false;       ///< never answers anything
  bool stopAfterFirstItem = false;
  std::chrono::milliseconds rerequest{250};  ///< the vehicle's own timeout before re-requesting
};

/// An ArduPilot-like mission receiver on 127.0.0.1 (system 1, component 1).
class FakeVehicle {
 public:
  explicit FakeVehicle(VehicleScript script) : script_(script) {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    socklen_t len = sizeof a;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
    thread_ = std::thread([this] { run(); });
  }
  ~FakeVehicle() {
    stop_ = true;
    thread_.join();
    ::close(fd_);
  }
  [[nodiscard]] int port() const { return port_; }
  [[nodiscard]] std::vector<MissionItemInt> mission() {
    std::lock_guard<std::mutex> lock(mutex_);
    return received_;
  }
  [[nodiscard]] int countsSeen() const { return countsSeen_; }

 private:
  void send(std::uint32_t id, const Payload& payload) {
    MavlinkFrame f;
    f.sequence = sequence_++;
    f.systemId = 1;
    f.componentId = 1;
    f.messageId = id;
    f.payload = payload;
    const auto bytes = encodeFrame(f);
    ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<sockaddr*>(&peer_), sizeof peer_);
  }
  void request(std::uint16_t seq) {
    send(kMissionRequestInt, MissionRequestInt{seq, 255, 190, 0}.encode());
    lastRequest_ = std::chrono::steady_clock::now();
    waitingFor_ = seq;
  }
  void run() {
    FrameParser parser;
    std::vector<std::uint8_t> buffer(2048);
    while (!stop_) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 10) > 0) {
        socklen_t len = sizeof peer_;
        const ssize_t n = ::recvfrom(fd_, buffer.data(), buffer.size(), 0,
                                     reinterpret_cast<sockaddr*>(&peer_), &len);
        if (n > 0 && !script_.silent)
          for (const MavlinkFrame& f : parser.push(buffer.data(), static_cast<std::size_t>(n)))
            handle(f);
      }
      // ArduPilot re-requests the item it waits for when the GCS is quiet.
      if (waitingFor_ >= 0 && !done_ &&
          std::chrono::steady_clock::now() - lastRequest_ > script_.rerequest)
        request(static_cast<std::uint16_t>(waitingFor_));
    }
  }
  void handle(const MavlinkFrame& f) {
    if (f.messageId == kHeartbeat) {
      Heartbeat hb;
      hb.type = 10;      // MAV_TYPE_GROUND_ROVER
      hb.autopilot = 3;  // MAV_AUTOPILOT_ARDUPILOTMEGA
      send(kHeartbeat, hb.encode());
    } else if (f.messageId == kMissionCount) {
      ++countsSeen_;
      if (countsSeen_ <= script_.dropCounts) return;
      const MissionCount c = MissionCount::decode(f.payload);
      EXPECT_EQ(c.targetSystem, 1);
      EXPECT_EQ(c.targetComponent, 1);
      count_ = c.count;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        received_.assign(count_, MissionItemInt{});
      }
      done_ = false;
      request(0);
    } else if (f.messageId == kMissionItemInt) {
      const MissionItemInt item = MissionItemInt::decode(f.payload);
      if (item.seq != waitingFor_) return;  // ArduPilot ignores an item it did not ask for
      if (item.seq == script_.loseItemOnce && !lostOnce_) {
        lostOnce_ = true;
        return;
      }
      {
        std::lock_guard<std::mutex> lock(mutex_);
        received_[item.seq] = item;
      }
      if (script_.stopAfterFirstItem) {
        waitingFor_ = -1;
        return;
      }
      if (item.seq + 1 < count_) {
        request(static_cast<std::uint16_t>(item.seq + 1));
      } else {
        done_ = true;
        waitingFor_ = -1;
        send(kMissionAck, MissionAck{255, 190, script_.ackType, 0}.encode());
      }
    }
  }

  VehicleScript script_;
  int fd_ = -1;
  int port_ = 0;
  sockaddr_in peer_{};
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::vector<MissionItemInt> received_;
  std::atomic<int> countsSeen_{0};
  int count_ = 0;
  int waitingFor_ = -1;
  bool lostOnce_ = false;
  bool done_ = false;
  std::uint8_t sequence_ = 0;
  std::chrono::steady_clock::time_point lastRequest_;
};

UploadOptions fastOptions() {
  UploadOptions o;
  o.heartbeatTimeout = std::chrono::milliseconds(100);
  o.heartbeatTries = 3;
  o.requestTimeout = std::chrono::milliseconds(400);
  o.retries = 4;
  return o;
}

std::vector<MissionItemInt> sampleMission() {
  const LocalTangentPlane plane(Datum{35.0844, -106.6504, 1587.0});
  return missionItems({{1.0, 2.0}, {5.0, 2.0}, {5.0, 6.5}, {1.0, 6.5}}, plane, 0.5);
}

TEST(MissionUpload, WholeUploadWithADroppedCountAndALostItem) {
  VehicleScript script;
  script.dropCounts = 1;    // the first MISSION_COUNT gets no request: it is sent again
  script.loseItemOnce = 3;  // the vehicle asks for item 3 again: it is answered again
  FakeVehicle vehicle(script);
  UdpLink link({"127.0.0.1", vehicle.port()});
  MissionUploader uploader(link, fastOptions());
  const std::vector<MissionItemInt> items = sampleMission();
  const UploadResult result = uploader.upload(items);
  ASSERT_TRUE(result.ok()) << result.message;
  // At least: a slow machine may make either side time out once more, which the protocol
  // absorbs in the same way.
  EXPECT_GE(result.countsSent, 2);
  EXPECT_GE(result.itemsSent, static_cast<int>(items.size()) + 1);
  EXPECT_EQ(result.targetSystem, 1);
  const std::vector<MissionItemInt> got = vehicle.mission();
  ASSERT_EQ(got.size(), items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    EXPECT_EQ(got[i].seq, i);
    EXPECT_EQ(got[i].x, items[i].x);
    EXPECT_EQ(got[i].y, items[i].y);
    EXPECT_EQ(got[i].command, items[i].command);
    EXPECT_EQ(got[i].frame, 6);
    EXPECT_EQ(got[i].targetSystem, 1);
  }
  EXPECT_EQ(got[1].command, 178);
  EXPECT_EQ(got[1].param2, 0.5F);
}

TEST(MissionUpload, RejectionByAckIsReportedWithItsName) {
  VehicleScript script;
  script.ackType = 4;  // MAV_MISSION_NO_SPACE
  FakeVehicle vehicle(script);
  UdpLink link({"127.0.0.1", vehicle.port()});
  const UploadResult result = MissionUploader(link, fastOptions()).upload(sampleMission());
  EXPECT_EQ(result.status, UploadResult::Status::Rejected);
  EXPECT_EQ(result.ackType, 4);
  EXPECT_NE(result.message.find("MAV_MISSION_NO_SPACE"), std::string::npos) << result.message;
}

TEST(MissionUpload, SilentVehicleTimesOut) {
  VehicleScript script;
  script.silent = true;
  FakeVehicle vehicle(script);
  UdpLink link({"127.0.0.1", vehicle.port()});
  UploadOptions o = fastOptions();
  o.heartbeatTimeout = std::chrono::milliseconds(30);
  const UploadResult noHeartbeat = MissionUploader(link, o).upload(sampleMission());
  EXPECT_EQ(noHeartbeat.status, UploadResult::Status::Timeout);
  EXPECT_NE(noHeartbeat.message.find("HEARTBEAT"), std::string::npos);
  // With the target given, the uploader sends MISSION_COUNT 1 + retries times, then gives up.
  o.targetSystem = 1;
  o.targetComponent = 1;
  o.requestTimeout = std::chrono::milliseconds(30);
  o.retries = 2;
  const UploadResult noRequest = MissionUploader(link, o).upload(sampleMission());
  EXPECT_EQ(noRequest.status, UploadResult::Status::Timeout);
  EXPECT_EQ(noRequest.countsSent, 3);
  EXPECT_NE(noRequest.message.find("MISSION_REQUEST_INT"), std::string::npos);
}

TEST(MissionUpload, VehicleThatStopsRequestingTimesOut) {
  VehicleScript script;
  script.stopAfterFirstItem = true;
  FakeVehicle vehicle(script);
  UdpLink link({"127.0.0.1", vehicle.port()});
  UploadOptions o = fastOptions();
  o.requestTimeout = std::chrono::milliseconds(40);
  o.retries = 2;
  const UploadResult result = MissionUploader(link, o).upload(sampleMission());
  EXPECT_EQ(result.status, UploadResult::Status::Timeout);
  EXPECT_NE(result.message.find("stopped requesting"), std::string::npos) << result.message;
  EXPECT_EQ(vehicle.countsSeen(), 1);
}

TEST(MissionItemsTest, HomeSpeedThenWaypointsInFrameSix) {
  const Datum d{35.0844, -106.6504, 1587.0};
  const LocalTangentPlane plane(d);
  const auto items = missionItems({{0.0, 0.0}, {0.0, 11.1}}, plane, std::nullopt);
  ASSERT_EQ(items.size(), 3u);
  EXPECT_EQ(items[0].x, 350844000);
  EXPECT_EQ(items[0].y, -1066504000);
  for (std::size_t i = 0; i < items.size(); ++i) {
    EXPECT_EQ(items[i].seq, i);
    EXPECT_EQ(items[i].frame, 6);
    EXPECT_EQ(items[i].command, 16);
  }
  // 11.1 m north is about 1e-4 degrees of latitude: 1000 units of 1e-7.
  EXPECT_NEAR(items[2].x - items[1].x, 1000, 2);
  EXPECT_EQ(items[2].y, items[1].y);
  EXPECT_THROW((void)missionItems({}, plane, std::nullopt), std::exception);
}

TEST(UdpEndpointTest, ParsesAndRefuses) {
  const UdpEndpoint e = parseUdpEndpoint("udp:127.0.0.1:14550");
  EXPECT_EQ(e.host, "127.0.0.1");
  EXPECT_EQ(e.port, 14550);
  for (const char* bad :
       {"tcp:1.2.3.4:5", "udp:1.2.3.4", "udp::5", "udp:h:0", "udp:h:70000", "udp:h:12x"})
    EXPECT_THROW((void)parseUdpEndpoint(bad), std::exception) << bad;
}

}  // namespace
}  // namespace swarmplan::mavlink
