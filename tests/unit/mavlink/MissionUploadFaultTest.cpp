// The mission upload over a faulty link, on a fake clock: a simulated vehicle that follows the
// MAVLink mission protocol as ArduPilot and PX4 receive a mission (one request at a time,
// re-requests when the ground station is quiet, an item it did not ask for ignored, the ACK
// sent again for a re-sent last item, the transfer cancelled after too many re-requests, the
// mission committed only when complete), and a link between it and the uploader that loses,
// duplicates and reorders datagrams both ways and interleaves garbage bytes. Over many seeds
// and fault rates the upload either succeeds with the vehicle holding exactly the items in
// order, or fails with a message; it ends within the bound MissionUploader.hpp states, and
// never sends an item the vehicle did not request or with another seq.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <deque>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "swarmplan/mavlink/MavlinkFrame.hpp"
#include "swarmplan/mavlink/MavlinkLink.hpp"
#include "swarmplan/mavlink/MavlinkMessages.hpp"
#include "swarmplan/mavlink/MissionUploader.hpp"

namespace swarmplan::mavlink {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;
using Bytes = std::vector<std::uint8_t>;

constexpr std::uint8_t kCancelled = 15;  // MAV_MISSION_OPERATION_CANCELLED

/// How the simulated vehicle times its side of the protocol.
struct VehicleTiming {
  milliseconds rerequest{500};         ///< quiet time before the item waited for is requested again
  int maxRerequests = 20;              ///< then the transfer is cancelled (MISSION_ACK 15)
  milliseconds heartbeatPeriod{1000};  ///< its own HEARTBEAT, unprompted
};

/// A mission receiver (system 1, component 1) stepped by the test on the fake clock.
class SimVehicle {
 public:
  explicit SimVehicle(VehicleTiming timing) : timing_(timing) {}

  /// Handles bytes from the ground station at `now`; returns the datagrams it answers with.
  std::vector<Bytes> receive(const Bytes& bytes, Clock::time_point now) {
    std::vector<Bytes> out;
    for (const MavlinkFrame& f : parser_.push(bytes.data(), bytes.size())) handle(f, now, out);
    return out;
  }
  /// Its timers at `now`: re-requests, cancellation, heartbeats.
  std::vector<Bytes> tick(Clock::time_point now) {
    std::vector<Bytes> out;
    if (now - lastHeartbeat_ >= timing_.heartbeatPeriod) {
      lastHeartbeat_ = now;
      out.push_back(heartbeat());
    }
    if (receiving_ && now - lastRequest_ >= timing_.rerequest) {
      if (rerequests_ >= timing_.maxRerequests) {
        receiving_ = false;
        ++cancellations_;
        out.push_back(frame(kMissionAck, MissionAck{255, 190, kCancelled, 0}.encode()));
      } else {
        ++rerequests_;
        out.push_back(request(now));
      }
    }
    return out;
  }

  [[nodiscard]] const std::vector<MissionItemInt>& mission() const { return mission_; }
  [[nodiscard]] int commits() const { return commits_; }
  [[nodiscard]] int cancellations() const { return cancellations_; }
  [[nodiscard]] bool receiving() const { return receiving_; }
  /// Every MISSION_ITEM_INT heard, and how many had a seq this vehicle never requested.
  [[nodiscard]] const std::vector<MissionItemInt>& itemsHeard() const { return heard_; }
  [[nodiscard]] int unrequestedItems() const { return unrequested_; }

 private:
  Bytes frame(std::uint32_t id, const Payload& payload) {
    MavlinkFrame f;
    f.sequence = sequence_++;
    f.systemId = 1;
    f.componentId = 1;
    f.messageId = id;
    f.payload = payload;
    return encodeFrame(f);
  }
  Bytes heartbeat() {
    Heartbeat hb;
    hb.type = 10;      // MAV_TYPE_GROUND_ROVER
    hb.autopilot = 3;  // MAV_AUTOPILOT_ARDUPILOTMEGA
    return frame(kHeartbeat, hb.encode());
  }
  Bytes request(Clock::time_point now) {
    lastRequest_ = now;
    everAsked_.insert(expected_);
    return frame(kMissionRequestInt, MissionRequestInt{expected_, 255, 190, 0}.encode());
  }
  void handle(const MavlinkFrame& f, Clock::time_point now, std::vector<Bytes>& out) {
    if (f.systemId != 255) return;
    if (f.messageId == kHeartbeat) {
      out.push_back(heartbeat());
    } else if (f.messageId == kMissionCount) {
      const MissionCount c = MissionCount::decode(f.payload);
      if (c.targetSystem != 1 || c.count == 0) return;
      // A new count starts the transfer again (a ground station that lost our request).
      receiving_ = true;
      pending_.assign(c.count, MissionItemInt{});
      expected_ = 0;
      rerequests_ = 0;
      out.push_back(request(now));
    } else if (f.messageId == kMissionItemInt) {
      const MissionItemInt item = MissionItemInt::decode(f.payload);
      if (item.targetSystem != 1) return;
      heard_.push_back(item);
      if (everAsked_.count(item.seq) == 0) ++unrequested_;
      if (!receiving_) {
        // The ground station lost our ACK and sent the last item again: ACK again.
        if (!mission_.empty() && item.seq + 1U == mission_.size())
          out.push_back(frame(kMissionAck, MissionAck{255, 190, 0, 0}.encode()));
        return;
      }
      if (item.seq != expected_) return;  // not the one asked for: ignored
      pending_[expected_] = item;
      rerequests_ = 0;
      if (expected_ + 1U < pending_.size()) {
        ++expected_;
        out.push_back(request(now));
      } else {
        receiving_ = false;
        mission_ = pending_;
        ++commits_;
        out.push_back(frame(kMissionAck, MissionAck{255, 190, 0, 0}.encode()));
      }
    }
  }

  VehicleTiming timing_;
  FrameParser parser_;
  std::uint8_t sequence_ = 0;
  bool receiving_ = false;
  std::vector<MissionItemInt> pending_;
  std::vector<MissionItemInt> mission_;
  std::uint16_t expected_ = 0;
  int rerequests_ = 0;
  std::set<std::uint16_t> everAsked_;  ///< in any transfer: a stale request is still a request
  Clock::time_point lastRequest_{};
  Clock::time_point lastHeartbeat_{};
  int commits_ = 0;
  int cancellations_ = 0;
  std::vector<MissionItemInt> heard_;
  int unrequested_ = 0;
};

/// Per datagram, each way.
struct LinkFaults {
  double loss = 0.0;       ///< dropped
  double duplicate = 0.0;  ///< delivered twice
  double reorder = 0.0;    ///< delivered after the next one (or a few)
  double garbage = 0.0;    ///< random bytes before it, or a datagram of them
  int dropItems = 0;       ///< the first this many MISSION_ITEM_INTs to the vehicle are lost
  int dropAcks = 0;        ///< the first this many MISSION_ACKs to the ground station are lost
};

/// The message id of a datagram holding one whole frame, or nullopt.
std::optional<std::uint32_t> messageIdOf(const Bytes& bytes) {
  FrameParser parser;
  const std::vector<MavlinkFrame> frames = parser.push(bytes.data(), bytes.size());
  if (frames.size() != 1) return std::nullopt;
  return frames.front().messageId;
}

/// The uploader's MavlinkLink: datagrams to and from a SimVehicle through the faults, on a fake
/// clock that moves 1 ms per datagram received and, when nothing is there, in steps of the
/// vehicle's timers up to the receive's timeout.
class FaultyLink final : public MavlinkLink {
 public:
  FaultyLink(SimVehicle& vehicle, LinkFaults faults, std::uint32_t seed)
      : vehicle_(vehicle), faults_(faults), rng_(seed) {}

  void send(const Bytes& bytes) override {
    if (faults_.dropItems > 0 && messageIdOf(bytes) == kMissionItemInt) {
      --faults_.dropItems;
      return;
    }
    std::vector<Bytes> copies = pass(bytes);
    if (heldOutbound_ && !copies.empty()) {
      copies.push_back(std::move(*heldOutbound_));  // the one held back arrives after this
      heldOutbound_.reset();
    } else if (!heldOutbound_ && copies.size() == 1 && chance(faults_.reorder)) {
      heldOutbound_ = std::move(copies.front());
      copies.clear();
    }
    for (const Bytes& c : copies) toGcs(vehicle_.receive(c, now_));
  }

  std::optional<Bytes> receive(milliseconds timeout) override {
    ++receives_;
    const Clock::time_point until = now_ + timeout;
    while (inbound_.empty()) {
      if (now_ >= until) return std::nullopt;
      if (heldOutbound_) {  // delayed, not lost
        const Bytes b = std::move(*heldOutbound_);
        heldOutbound_.reset();
        toGcs(vehicle_.receive(b, now_));
        continue;
      }
      now_ = std::min(until, now_ + milliseconds(10));
      toGcs(vehicle_.tick(now_));
    }
    now_ += milliseconds(1);
    Bytes d = std::move(inbound_.front());
    inbound_.pop_front();
    return d;
  }

  /// Runs the vehicle's timers (and whatever is in flight) for `span` after the upload.
  void drain(milliseconds span) {
    const Clock::time_point until = now_ + span;
    while (now_ < until) {
      if (heldOutbound_) {
        const Bytes b = std::move(*heldOutbound_);
        heldOutbound_.reset();
        (void)vehicle_.receive(b, now_);
      }
      now_ += milliseconds(10);
      (void)vehicle_.tick(now_);
    }
  }

  [[nodiscard]] Clock::time_point now() const { return now_; }
  [[nodiscard]] long receives() const { return receives_; }

 private:
  bool chance(double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p; }
  Bytes garbage() {
    Bytes g(std::uniform_int_distribution<std::size_t>(1, 40)(rng_));
    for (std::uint8_t& b : g) b = static_cast<std::uint8_t>(rng_());
    return g;
  }
  /// The copies of one datagram that get through (0, 1 or 2), garbage-prefixed at random.
  std::vector<Bytes> pass(const Bytes& bytes) {
    std::vector<Bytes> copies;
    if (chance(faults_.loss)) return copies;
    copies.push_back(bytes);
    if (chance(faults_.duplicate)) copies.push_back(bytes);
    for (Bytes& c : copies)
      if (chance(faults_.garbage)) {
        Bytes g = garbage();
        g.insert(g.end(), c.begin(), c.end());
        c = std::move(g);
      }
    return copies;
  }
  void toGcs(const std::vector<Bytes>& datagrams) {
    for (const Bytes& d : datagrams) {
      if (faults_.dropAcks > 0 && messageIdOf(d) == kMissionAck) {
        --faults_.dropAcks;
        continue;
      }
      if (chance(faults_.garbage)) inbound_.push_back(garbage());
      for (Bytes& c : pass(d)) {
        if (!inbound_.empty() && chance(faults_.reorder)) {
          // Overtaken by up to 3 datagrams that were sent after it.
          const std::size_t back = std::min<std::size_t>(
              inbound_.size(), std::uniform_int_distribution<std::size_t>(1, 3)(rng_));
          inbound_.insert(inbound_.end() - static_cast<std::ptrdiff_t>(back), std::move(c));
        } else {
          inbound_.push_back(std::move(c));
        }
      }
    }
  }

  SimVehicle& vehicle_;
  LinkFaults faults_;
  std::mt19937 rng_;
  Clock::time_point now_{};
  std::deque<Bytes> inbound_;
  std::optional<Bytes> heldOutbound_;
  long receives_ = 0;
};

std::vector<MissionItemInt> missionOf(int n) {
  std::vector<MissionItemInt> items(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    items[static_cast<std::size_t>(i)].x = 350844000 + 1000 * i;
    items[static_cast<std::size_t>(i)].y = -1066504000 - 700 * i;
    items[static_cast<std::size_t>(i)].command = i == 1 ? 178 : 16;
    items[static_cast<std::size_t>(i)].param2 = static_cast<float>(i);
  }
  return items;
}

/// The items as the vehicle must hold them: seq = index, the vehicle's ids as targets.
std::vector<MissionItemInt> asSent(std::vector<MissionItemInt> items) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    items[i].seq = static_cast<std::uint16_t>(i);
    items[i].targetSystem = 1;
    items[i].targetComponent = 1;
  }
  return items;
}

bool sameItems(const std::vector<MissionItemInt>& a, const std::vector<MissionItemInt>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].encode() != b[i].encode()) return false;
  return true;
}

/// The bound MissionUploader.hpp states for the time an upload may take.
Clock::duration uploadBound(const UploadOptions& o, std::size_t items) {
  return o.heartbeatTries * o.heartbeatTimeout +
         static_cast<int>(items + 2) * (o.retries + 1) * o.requestTimeout + milliseconds(100);
}

struct Outcome {
  UploadResult result;
  std::vector<MissionItemInt> held;  ///< the vehicle's mission after the upload, and later
  std::vector<MissionItemInt> heldLater;
  Clock::duration took{};
  long receives = 0;
  int unrequestedItems = 0;
  bool itemsMatchTheirSeq = true;
  int cancellations = 0;
};

Outcome runUpload(const LinkFaults& faults, std::uint32_t seed, int n, VehicleTiming timing = {},
                  UploadOptions options = {}) {
  SimVehicle vehicle(timing);
  FaultyLink link(vehicle, faults, seed);
  options.clock = [&link] { return link.now(); };
  const std::vector<MissionItemInt> items = missionOf(n);
  const std::vector<MissionItemInt> expected = asSent(items);
  Outcome o;
  o.result = MissionUploader(link, options).upload(items);
  o.took = link.now() - Clock::time_point{};
  o.receives = link.receives();
  o.held = vehicle.mission();
  link.drain(
      std::min<milliseconds>(timing.rerequest * (timing.maxRerequests + 2), milliseconds(60000)));
  o.heldLater = vehicle.mission();
  o.unrequestedItems = vehicle.unrequestedItems();
  for (const MissionItemInt& heard : vehicle.itemsHeard())
    if (heard.seq >= expected.size() || heard.encode() != expected[heard.seq].encode())
      o.itemsMatchTheirSeq = false;
  o.cancellations = vehicle.cancellations();
  return o;
}

TEST(MissionUploadFaults, ACleanLinkUploadsOnceWithNoRetries) {
  const Outcome o = runUpload({}, 1, 7);
  ASSERT_TRUE(o.result.ok()) << o.result.message;
  EXPECT_EQ(o.result.countsSent, 1);
  EXPECT_EQ(o.result.itemsSent, 7);
  EXPECT_TRUE(sameItems(o.held, asSent(missionOf(7))));
  EXPECT_LT(o.took, milliseconds(100));  // fake time: 1 ms a datagram
}

TEST(MissionUploadFaults, SucceedsWithTheExactMissionOrFailsWithAMessageOverManySeeds) {
  int succeeded = 0;
  int runs = 0;
  std::map<std::string, int> failures;  // by message, numbers taken out
  int lowFaultRuns = 0;
  int lowFaultSucceeded = 0;
  for (std::uint32_t seed = 0; seed < 600; ++seed) {
    std::mt19937 pick(seed * 7919U + 17U);
    auto rate = [&pick](double top) {
      return std::uniform_real_distribution<double>(0, top)(pick);
    };
    LinkFaults f;
    const double scale = seed % 3 == 0 ? 0.1 : (seed % 3 == 1 ? 0.3 : 0.6);
    f.loss = rate(scale);
    f.duplicate = rate(scale);
    f.reorder = rate(scale);
    f.garbage = rate(scale);
    const int n = 1 + static_cast<int>(seed % 12);
    const Outcome o = runUpload(f, seed, n);
    ++runs;
    const std::string where = "seed " + std::to_string(seed) + ", loss " + std::to_string(f.loss) +
                              ", dup " + std::to_string(f.duplicate) + ", reorder " +
                              std::to_string(f.reorder) + ", garbage " + std::to_string(f.garbage) +
                              ": " + o.result.message;
    // Never hangs: within the stated bound, and a bounded number of receives.
    ASSERT_LE(o.took, uploadBound(UploadOptions{}, static_cast<std::size_t>(n))) << where;
    ASSERT_LT(o.receives, 100000) << where;
    // Never an item the vehicle did not ask for, nor one whose content is not its seq's.
    EXPECT_EQ(o.unrequestedItems, 0) << where;
    EXPECT_TRUE(o.itemsMatchTheirSeq) << where;
    if (o.result.ok()) {
      ++succeeded;
      // Never accepts a mission the vehicle does not hold, then or later.
      EXPECT_TRUE(sameItems(o.held, asSent(missionOf(n)))) << where;
      EXPECT_TRUE(sameItems(o.heldLater, asSent(missionOf(n)))) << where;
    } else {
      std::string kind;
      for (char c : o.result.message) kind += std::isdigit(static_cast<unsigned char>(c)) ? '#' : c;
      ++failures[kind];
      EXPECT_FALSE(o.result.message.empty()) << where;
      EXPECT_EQ(o.result.message.find('\n'), std::string::npos) << where;
      if (o.result.status == UploadResult::Status::Rejected)
        EXPECT_GT(o.cancellations, 0) << "rejected though the vehicle never cancelled; " << where;
      else
        EXPECT_TRUE(o.result.status == UploadResult::Status::Timeout ||
                    o.result.status == UploadResult::Status::ProtocolError)
            << where;
    }
    if (scale <= 0.1) {
      ++lowFaultRuns;
      if (o.result.ok()) ++lowFaultSucceeded;
      EXPECT_TRUE(o.result.ok()) << "at low fault rates: " << where;
    }
  }
  // The retries are there to absorb faults: at up to 10 % of each, every upload gets through;
  // over all rates, most do.
  std::cout << succeeded << " of " << runs << " uploads accepted\n";
  for (const auto& [kind, n] : failures) std::cout << "  " << n << " x " << kind << "\n";
  EXPECT_EQ(lowFaultSucceeded, lowFaultRuns);
  EXPECT_GT(succeeded, runs * 8 / 10) << succeeded << " of " << runs;
}

TEST(MissionUploadFaults, ALostAckIsRecoveredByResendingTheLastItem) {
  // The vehicle completes and commits, and its ACK is lost (once, then twice): ArduPilot and
  // PX4 ACK a re-sent last item again, so the uploader re-sends it rather than give up on a
  // mission the vehicle holds.
  for (int lostAcks : {1, 2}) {
    LinkFaults f;
    f.dropAcks = lostAcks;
    const Outcome o = runUpload(f, 11, 4);
    ASSERT_TRUE(o.result.ok()) << lostAcks << " lost: " << o.result.message;
    EXPECT_TRUE(sameItems(o.held, asSent(missionOf(4))));
    EXPECT_EQ(o.result.itemsSent, 4 + lostAcks);
  }
}

TEST(MissionUploadFaults, AVehicleThatReRequestsForeverWhileItemsAreLostTimesOut) {
  // Requests get through, items never do, and the vehicle never cancels: the uploader must
  // end by its own bound instead of answering re-requests for ever.
  LinkFaults f;
  f.dropItems = 1000000;
  VehicleTiming patient;
  patient.maxRerequests = 1000000;
  patient.rerequest = milliseconds(100);
  const Outcome o = runUpload(f, 5, 5, patient);
  EXPECT_EQ(o.result.status, UploadResult::Status::Timeout) << o.result.message;
  EXPECT_NE(o.result.message.find("kept requesting item 0"), std::string::npos) << o.result.message;
  EXPECT_LE(o.took, uploadBound(UploadOptions{}, 5));
  EXPECT_TRUE(o.held.empty());
}

}  // namespace
}  // namespace swarmplan::mavlink
